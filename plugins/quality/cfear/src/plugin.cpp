// quality.cfear: CFEAR registration-cost measures C_f, C_o, C_a of surface points at a given pose.
#include <rslam/sdk.hpp>

#include "rslam/quality/cfear_quality.hpp"

RSLAM_PLUGIN(rslam::quality::CfearQuality, "quality.cfear", "1.0.0",
             "CFEAR alignment quality: P2L Huber cost, correspondences, mean surface-point count (C_f, C_o, C_a)")
