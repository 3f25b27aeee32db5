# Run safety end to end (issue #13, data loss): the real rslam binary interrupted by signals, on a
# full disk (a small tmpfs, when running as root), into reused run folders, and rslam sim interrupted.
rslam_add_test(test_run_safety SOURCES test_run_safety.cpp LINK yaml-cpp Boost::filesystem)
add_dependencies(test_run_safety rslam)
# The crash-record tests load test.thrower from the runtime tests' plugin folder.
add_dependencies(test_run_safety rslam_test_plugins)
target_compile_definitions(test_run_safety PRIVATE RSLAM_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins")
