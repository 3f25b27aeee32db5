// Test library: a shared library that is not an rslam plugin (no RSLAM_PLUGIN line).
extern "C" __attribute__((visibility("default"))) int rslam_test_not_a_plugin() { return 42; }
