# The plugins' own tests, one folder per plugin at the plugin's path under plugins/
# (plugins/odometry/cfear -> tests/plugins/odometry/cfear). New folders are picked up without
# editing this file, as in plugins/CMakeLists.txt. A test of two plugins sits with the one it is
# mainly about; whole pipelines are in tests/integration. The binary folder, build/tests/plugins,
# is also where tests/framework puts its test plugins: plugin discovery reads only the .so files
# directly in it, not these subfolders. The test binaries go to build/tests as before.
file(GLOB RSLAM_PLUGIN_TEST_DIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
list(SORT RSLAM_PLUGIN_TEST_DIRS)
foreach(dir ${RSLAM_PLUGIN_TEST_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
