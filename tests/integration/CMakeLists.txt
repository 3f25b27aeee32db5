# Whole pipelines through the real runtime and the real plugins of this build.
rslam_add_test(test_integration SOURCES test_real_bag.cpp LINK rslam_framework yaml-cpp Boost::filesystem)
add_dependencies(test_integration rslam source_rosbag odometry_doppler_imu)
