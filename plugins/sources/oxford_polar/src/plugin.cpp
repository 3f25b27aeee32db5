// Registration of source.oxford_polar; the class lives in rslam_oxford_polar_source so tests can use it.
#include <rslam/plugin.hpp>

#include "rslam/oxford/oxford_polar_source.hpp"

RSLAM_PLUGIN(
    rslam::oxford::OxfordPolarSource, "source.oxford_polar", "1.0.0",
    "Oxford Radar RobotCar polar PNG folder (radar/<stamp_us>.png): polar scans + ground truth, in stamp order.")
