# Whole pipelines through the real runtime and the real plugins of this build.
rslam_add_test(test_integration SOURCES test_real_bag.cpp test_loop_closure.cpp test_mine_loops.cpp test_sim_bag.cpp test_training.cpp LINK rslam_framework yaml-cpp Boost::filesystem)
add_dependencies(test_integration rslam source_rosbag source_sim odometry_doppler_imu loop_tbv optimizer_ceres_pose_graph
  registration_cfear quality_cfear classifier_logistic_regression sink_rosbag_writer train_alignment quality_coral)
