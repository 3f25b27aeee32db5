# The bad-input catalogue (issue #13): every case in cases.yaml runs the real `rslam` binary on a
# bad input and checks its exit code and message; each case is its own ctest test.
rslam_add_test(test_bad_input_catalogue SOURCES test_catalogue.cpp LINK yaml-cpp)
add_dependencies(test_bad_input_catalogue rslam)
# ctest's case list is discovered from the binary after linking: relink when cases.yaml changes.
set_target_properties(test_bad_input_catalogue PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases.yaml)

# make_bad_input writes the `tool:` inputs (bad data inside valid bags and Oxford folders) with
# the readers' own writers; a kind whose library this build lacks exits 77 and its case skips.
add_executable(make_bad_input make_bad_input.cpp)
target_link_libraries(make_bad_input PRIVATE rslam_sdk)
if(TARGET rslam_rosbag_io)
  target_link_libraries(make_bad_input PRIVATE rslam_rosbag_io)
  target_compile_definitions(make_bad_input PRIVATE RSLAM_BAD_INPUT_HAVE_ROSBAG=1)
endif()
if(TARGET rslam_polar_png)
  target_link_libraries(make_bad_input PRIVATE rslam_polar_png)
  target_compile_definitions(make_bad_input PRIVATE RSLAM_BAD_INPUT_HAVE_OXFORD=1)
endif()
rslam_warnings(make_bad_input)
set_target_properties(make_bad_input PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(test_bad_input_catalogue make_bad_input)

target_compile_definitions(test_bad_input_catalogue PRIVATE
  RSLAM_CLI="$<TARGET_FILE:rslam>"
  RSLAM_MAKE_BAD_INPUT="$<TARGET_FILE:make_bad_input>"
  RSLAM_CATALOGUE="${CMAKE_CURRENT_SOURCE_DIR}/cases.yaml")
