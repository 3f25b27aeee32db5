find_package(GTest REQUIRED)
include(GoogleTest)

# Resolved at configure time so tests can find the real data beside the repository (../shared);
# tests that need it skip with a message when it is absent (e.g. in a foreign clone).
get_filename_component(RSLAM_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

# rslam_add_test(<name> SOURCES <src>... [LINK <lib>...])
function(rslam_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE rslam_sdk GTest::gtest GTest::gtest_main ${ARG_LINK})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    RSLAM_SHARED_DIR="${RSLAM_SHARED_DIR}"
    RSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RSLAM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    RSLAM_PLUGIN_DIR="${RSLAM_PLUGIN_OUTPUT_DIR}")
  rslam_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB RSLAM_TEST_DIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT RSLAM_TEST_DIRS)
foreach(dir ${RSLAM_TEST_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
