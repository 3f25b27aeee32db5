# The bad-input catalogue (issue #13): every case in cases.yaml runs the real `rslam` binary on a
# bad input and checks its exit code and message; each case is its own ctest test.
rslam_add_test(test_bad_input_catalogue SOURCES test_catalogue.cpp LINK yaml-cpp)
add_dependencies(test_bad_input_catalogue rslam)
target_compile_definitions(test_bad_input_catalogue PRIVATE
  RSLAM_CLI="$<TARGET_FILE:rslam>"
  RSLAM_CATALOGUE="${CMAKE_CURRENT_SOURCE_DIR}/cases.yaml")
