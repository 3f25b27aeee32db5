# Inputs the fuzzers (fuzz/, make fuzz) found to crash a decoder, replayed as unit tests so the
# fixes stay fixed in the normal build and, under ASan + UBSan, in make test-sanitize (label
# `sanitize`). Each test names the fuzz target that found it.
if(NOT TARGET rslam_rosbag_io OR NOT TARGET rslam_polar_png)
  return()
endif()
rslam_add_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp LINK rslam_rosbag_io rslam_polar_png)
