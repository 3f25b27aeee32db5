if(TARGET rslam_rosbag_io AND TARGET rslam_rosbag_source)
  rslam_add_test(test_rosbag
    SOURCES test_real_bag.cpp test_write_read.cpp test_bad_input.cpp test_source_plugin.cpp
    LINK rslam_rosbag_io rslam_rosbag_source)
endif()
if(TARGET test_rosbag AND TARGET rslam_eval)
  target_compile_definitions(test_rosbag PRIVATE RSLAM_ROSBAG_HAVE_EVAL=1)
endif()
