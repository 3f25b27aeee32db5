# loop.tbv's judging step on constructed data: the static library and the SDK, no runtime.
if(TARGET rslam_loop_tbv)
  rslam_add_test(test_tbv_judging SOURCES test_tbv_judging.cpp LINK rslam_loop_tbv)
endif()
