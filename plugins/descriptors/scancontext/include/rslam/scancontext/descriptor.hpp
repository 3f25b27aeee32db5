// ScanContext family of place descriptors (Kim & Kim 2018; TBV, Adolfsson et al. 2023; Intensity
// ScanContext, Zhang 2023) in one implementation: every published variant is a DescriptorConfig
// value, so experiments switch variants through parameters instead of code paths.
//
// Frames. A descriptor is built in the newest keyframe's base frame, levelled with that keyframe's
// roll/pitch (`Keyframe::levelling`) so rings are horizontal; yaw stays robot-fixed, which is what
// makes the column shift measure the heading difference between two visits.
//
// Grid. Ring i covers planar range [i, i+1)·max_range_m/rings. Sector j covers azimuth
// [j, j+1)·span/sectors measured counter-clockwise from the base x axis, starting at 0 rad
// (full 360°) or at −fov/2 (fov_only, span = fov).
//
// Yaw convention of compare(): yaw_rad is the rotation that maps the query onto the candidate,
// i.e. the yaw of T_candidate_query: a point p seen in the query frame appears at Rz(yaw_rad)·p in
// the candidate frame. Hence T_query_candidate = Rz(−yaw_rad). Internally the best shift k pairs
// query column (j − k) with candidate column j, and yaw_rad = k·span/sectors.
#pragma once
#include <rslam/types.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rslam::scancontext {

enum class Encoding {
  SumIntensity,  // Σ intensity / intensity_divider (TBV)
  ZMax,          // max height + sensor_height_m (original ScanContext)
  PMax,          // max intensity (Intensity ScanContext, Zhang 2023)
};
Encoding encodingFromString(const std::string& name);  // "sum_intensity" | "z_max" | "p_max"
const char* toString(Encoding e);

struct DescriptorConfig {
  int rings = 40;     // TBV (original: 20)
  int sectors = 120;  // TBV (original: 60)
  double max_range_m = 80.0;
  Encoding encoding = Encoding::SumIntensity;
  double intensity_divider = 1000.0;  // TBV's occupancy/information balancing weight
  double sensor_height_m = 0.0;       // added to z for ZMax so heights are positive
  // Value of a cell no point fell into: −1 as the TBV paper states, 0 as TBV's code ran.
  float empty_value = -1.0f;
  // false: the full 360° is encoded (TBV for 4D radar: prevents aliasing through the map
  // accumulated behind the sensor); true: only the azimuth FoV, so sectors are narrower and
  // column shifts do not wrap around.
  bool fov_only = false;
  double fov_deg = 113.0;  // ±56.5° (4DRadarSLAM)
  // Shift search: the sector-key alignment, refined ±search_radius_sectors (TBV 6; the original
  // search ratio 0.1 of 60 sectors is ±3), or every shift when exhaustive.
  int search_radius_sectors = 6;
  bool exhaustive = false;
  // Per-point value used as intensity: "power_db" or the name of a RadarCloud::extra field.
  std::string intensity_field = "power_db";
  // Origin augmentation (spinning radar, TBV): lateral origin offsets of extra query descriptors,
  // e.g. {0, -2, 2, -4, 4}. Empty = off (only the unshifted descriptor).
  std::vector<double> augmentation_offsets_m;

  // Throws std::invalid_argument naming the offending field.
  void validate() const;
  double spanRad() const;
  double sectorWidthRad() const { return spanRad() / sectors; }
  bool circular() const { return !fov_only; }
};

// Points of a submap in the levelled frame of its newest keyframe, with their intensity.
struct LevelledPoints {
  std::vector<Eigen::Vector3f> xyz_m;
  std::vector<float> intensity;
  std::int64_t keyframe_id = 0;  // the newest keyframe
  StampNs stamp_ns = 0;
};

// Transforms every keyframe's cloud into the newest keyframe's base frame with the odometry poses
// (T_world_base), then levels it with the newest keyframe's `levelling`. Null clouds are skipped.
// Throws std::invalid_argument for an empty submap or a missing intensity field.
LevelledPoints accumulateSubmap(const std::vector<std::shared_ptr<const Keyframe>>& submap,
                                const std::string& intensity_field = "power_db");

// A descriptor with the quantities compare() needs precomputed once per keyframe, so a retrieval
// query does not recompute them for every candidate.
struct ScanContext {
  std::int64_t keyframe_id = 0;
  StampNs stamp_ns = 0;
  Eigen::MatrixXf cells;                      // rings × sectors (column-major: a sector column is contiguous)
  Eigen::VectorXf ring_key;                   // row mean: rotation invariant, the retrieval key
  Eigen::VectorXf sector_key;                 // column mean: finds the coarse shift
  Eigen::VectorXf column_norm;                // L2 norm of each column (cosine similarity)
  std::vector<std::uint8_t> column_occupied;  // 1 if some point fell into the column
  double lateral_offset_m = 0.0;              // origin augmentation offset this descriptor was built with

  PlaceDescriptor toPlaceDescriptor() const;
  // Bytes held by one descriptor (cells, keys, norms, occupancy), for memory budgets.
  std::size_t memoryBytes() const;
};

struct Match {
  double distance = 1.0;  // in [0, 1]; 1 when no column is occupied in both
  double yaw_rad = 0.0;   // see the yaw convention at the top of this file
  int shift = 0;          // the column shift k behind yaw_rad
};

class ScanContextDescriptor {
 public:
  explicit ScanContextDescriptor(DescriptorConfig config = {});
  const DescriptorConfig& config() const { return config_; }

  // Descriptor of 1 or N keyframes (newest last), see accumulateSubmap().
  ScanContext compute(const std::vector<std::shared_ptr<const Keyframe>>& submap) const;
  // One descriptor per augmentation offset (just the unshifted one when the list is empty).
  // The origin moves to (0, offset) in the levelled frame: positive = to the robot's left.
  std::vector<ScanContext> computeAugmented(const std::vector<std::shared_ptr<const Keyframe>>& submap) const;
  // The descriptor of already levelled points, origin moved laterally by lateral_offset_m.
  ScanContext fromPoints(const LevelledPoints& points, double lateral_offset_m = 0.0) const;
  // Rebuilds the derived quantities from a PlaceDescriptor made by this configuration.
  ScanContext fromPlaceDescriptor(const PlaceDescriptor& d) const;

  // Best column shift (sector-key alignment refined ±search_radius_sectors, or exhaustive).
  Match compare(const ScanContext& query, const ScanContext& candidate) const;
  // 1 − mean cosine similarity over columns occupied in both at shift k, clamped to [0, 1]
  // (1 when none overlaps). Query column (j − k) is paired with candidate column j; with
  // fov_only the shift does not wrap and columns pushed out of the FoV do not count.
  double distanceAtShift(const ScanContext& query, const ScanContext& candidate, int shift) const;
  double yawOfShift(int shift) const;

 private:
  int coarseShift(const ScanContext& query, const ScanContext& candidate) const;
  void finish(ScanContext& d) const;
  DescriptorConfig config_;
};

}  // namespace rslam::scancontext
