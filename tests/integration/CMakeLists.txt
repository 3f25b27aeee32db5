# Whole pipelines through the real runtime and the real plugins of this build.
rslam_add_test(test_integration SOURCES test_real_bag.cpp test_loop_closure.cpp test_mine_loops.cpp test_sim_bag.cpp test_training.cpp test_heading_invariance.cpp test_calibration.cpp LINK rslam_framework yaml-cpp Boost::filesystem)
add_dependencies(test_integration rslam source_rosbag source_sim odometry_doppler_imu loop_tbv optimizer_ceres_pose_graph
  registration_cfear quality_cfear classifier_logistic_regression sink_rosbag_writer train_alignment quality_coral)

# `rslam sim small --spinning` writes an Oxford Radar RobotCar folder, and configs/spinning/oxford.yaml
# runs on it. `rslam sim` always writes the bag too, so the test needs the rosbag writer.
if(TARGET source_oxford_polar AND TARGET sink_oxford_polar_writer AND TARGET sink_rosbag_writer AND TARGET source_sim)
  rslam_add_test(test_oxford_sim SOURCES test_sim_oxford.cpp LINK rslam_io rslam_polar_png yaml-cpp)
  add_dependencies(test_oxford_sim rslam source_sim sink_rosbag_writer sink_oxford_polar_writer source_oxford_polar
    odometry_cfear loop_tbv optimizer_ceres_pose_graph registration_cfear quality_cfear classifier_logistic_regression descriptor_scancontext)
endif()

# `rslam inspect` through the command line: the inspectors source.rosbag and source.oxford_polar
# export, found by the runtime's plugin loader (the test writes its Oxford folder with rslam_polar_png).
if(TARGET source_rosbag AND TARGET source_oxford_polar)
  rslam_add_test(test_inspect SOURCES test_inspect.cpp LINK rslam_polar_png yaml-cpp)
  add_dependencies(test_inspect rslam source_rosbag source_oxford_polar)
endif()

# The real TI recording rewritten as PointCloud (v1) and as PointCloud2 gives the same odometry.
if(TARGET rslam_rosbag_io AND TARGET source_rosbag)
  rslam_add_test(test_pointcloud_v1_pipeline SOURCES test_pointcloud_v1_pipeline.cpp LINK rslam_framework rslam_rosbag_io
    Boost::filesystem)
  add_dependencies(test_pointcloud_v1_pipeline rslam source_rosbag odometry_doppler_imu)
endif()

# ROS 2 bags (MCAP, rosbag2 SQLite3) through source.ros2bag: the TI recording in every container, and
# `rslam sim --format bag|mcap|db3`, give the same odometry as the ROS1 bag.
if(TARGET rslam_ros2bag_io AND TARGET source_ros2bag AND TARGET sink_ros2bag_writer)
  rslam_add_test(test_ros2bag_pipeline SOURCES test_ros2bag_pipeline.cpp LINK rslam_framework rslam_ros2bag_io
    rslam_rosbag_io Boost::filesystem)
  add_dependencies(test_ros2bag_pipeline rslam source_rosbag source_ros2bag sink_rosbag_writer sink_ros2bag_writer
    source_sim odometry_doppler_imu)
endif()

# The real TI bag's loop pipeline on its simulated twin with the TI-indoor models (issue #20 item 4):
# a held-out indoor seed, no false or dangerous loop, the models' training data the TI profile's.
rslam_add_test(test_ti_indoor_loops SOURCES test_ti_indoor_loops.cpp LINK rslam_framework yaml-cpp Boost::filesystem)
add_dependencies(test_ti_indoor_loops source_sim odometry_doppler_imu loop_tbv optimizer_ceres_pose_graph
  registration_cfear quality_cfear classifier_logistic_regression descriptor_scancontext)
