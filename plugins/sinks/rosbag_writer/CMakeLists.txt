# sink.rosbag_writer: writes radar + IMU streams into a ROS1 bag (Mine-and-Forest layout by
# default) and ground truth into the dataset's CSV; `rslam sim` is a pipeline ending here.
rslam_add_plugin(sink_rosbag_writer SOURCES src/plugin.cpp LINK rslam_rosbag_io)
