// descriptor.scancontext: the ScanContext family (original, TBV, Intensity ScanContext) as a
// Descriptor component; every variant is a parameter, the algorithm lives in rslam_scancontext.
#include <rslam/sdk.hpp>

#include "rslam/scancontext/place_descriptor.hpp"

namespace {
using ScanContextPlugin = rslam::scancontext::ScanContextPlace;
}  // namespace

RSLAM_PLUGIN(ScanContextPlugin, "descriptor.scancontext", "1.1.0",
             "ScanContext place descriptor (original, TBV, intensity variants), submap-accumulated and levelled.")
