// Registration of source.rosbag; the class lives in rslam_rosbag_source so tests can use it.
#include <rslam/plugin.hpp>

#include "rslam/bagio/rosbag_source.hpp"

RSLAM_PLUGIN(rslam::bagio::RosbagSource, "source.rosbag", "1.0.0",
             "ROS1 bag (Mine-and-Forest layout by default): radar PointCloud2 + IMU + ground truth, in stamp order.")
