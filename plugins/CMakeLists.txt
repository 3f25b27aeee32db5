# One folder per plugin family, one subfolder (with its own CMakeLists.txt) per plugin. New
# plugins are picked up without editing this file.
file(GLOB RSLAM_PLUGIN_DIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
list(SORT RSLAM_PLUGIN_DIRS)
foreach(dir ${RSLAM_PLUGIN_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
