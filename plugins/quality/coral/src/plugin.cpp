// quality.coral: CorAl entropy measures H_j, H_s, H_o of two raw clouds at a given alignment.
#include <rslam/sdk.hpp>

#include "rslam/quality/coral.hpp"

RSLAM_PLUGIN(rslam::quality::CoralQuality, "quality.coral", "1.0.0",
             "CorAl alignment quality: joint/separate differential entropy and overlap (H_j, H_s, H_o)")
