// Registration only: the odometry lives in rslam_cfear_odometry so tests can drive it.
#include "rslam/cfear/cfear_odometry.hpp"
#include "rslam/plugin.hpp"

RSLAM_PLUGIN(
    rslam::cfear::CfearOdometry, "odometry.cfear", "1.0.0",
    "CFEAR spinning-radar odometry: k-strongest, motion compensation, surface points, scan-to-keyframes registration")
