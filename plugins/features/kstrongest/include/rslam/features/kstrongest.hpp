// CFEAR's k-strongest filter on a spinning-radar polar image: per azimuth row keep the k
// strongest range bins with power ≥ z_min, ignoring bins closer than min_distance_m (the
// near-field ringing of the antenna). Bearing is the row's own azimuth_rad (the PolarScan already
// carries per-row angles, so the sensor's rotation direction was settled by the source).
#pragma once
#include "rslam/types.hpp"

namespace rslam::features {

struct KStrongestOptions {
  int k = 12;           // CFEAR-3: 40
  double z_min = 60.0;  // power threshold in the image's unit
  double min_distance_m = 2.5;
  double max_distance_m = 0.0;  // 0: no upper bound
};

// Throws std::invalid_argument naming the first option out of range.
void validate(const KStrongestOptions& options);

// The filtered points in the sensor frame (z = 0), ordered by row then bin: position
// range·(cos a, sin a) with range = res·(bin + ½). power_db holds the bin power, doppler_mps is 0.
// Per-point extra fields (for motion compensation downstream):
//   "time_offset_s": the row's capture time minus scan.stamp_ns (0 when rows carry no stamps),
//   "azimuth_index": the row.
// Ties in power are broken by the nearer bin, so the result is deterministic.
// Throws std::invalid_argument when the image size disagrees with rows × bins.
RadarCloud kStrongest(const PolarScan& scan, const KStrongestOptions& options, const std::string& frame_id = "");

}  // namespace rslam::features
