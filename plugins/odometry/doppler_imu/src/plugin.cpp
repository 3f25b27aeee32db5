// Registration only: the odometry lives in rslam_doppler_imu_odometry so tests can drive it.
#include "rslam/doppler/doppler_imu_odometry.hpp"
#include "rslam/plugin.hpp"

RSLAM_PLUGIN(rslam::doppler::DopplerImuOdometry, "odometry.doppler_imu", "1.0.0",
             "Doppler+IMU odometry: RANSAC radar ego-velocity rotated by the IMU orientation and integrated.")
