if(TARGET rslam_rosbag_io AND TARGET rslam_rosbag_source)
  rslam_add_test(test_rosbag
    SOURCES test_real_bag.cpp test_write_read.cpp test_bad_input.cpp test_source_plugin.cpp
    LINK rslam_rosbag_io rslam_rosbag_source)
endif()
