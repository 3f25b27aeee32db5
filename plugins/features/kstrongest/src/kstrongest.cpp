#include "rslam/features/kstrongest.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rslam::features {

void validate(const KStrongestOptions& o) {
  if (o.k < 1) throw std::invalid_argument("k-strongest: k must be >= 1, got " + std::to_string(o.k));
  if (!(o.min_distance_m >= 0.0)) throw std::invalid_argument("k-strongest: min_distance_m must be >= 0");
  if (!(o.max_distance_m >= 0.0)) throw std::invalid_argument("k-strongest: max_distance_m must be >= 0");
  if (!std::isfinite(o.z_min)) throw std::invalid_argument("k-strongest: z_min must be finite");
}

RadarCloud kStrongest(const PolarScan& scan, const KStrongestOptions& o, const std::string& frame_id) {
  validate(o);
  const int rows = scan.rows();
  const std::size_t expected = static_cast<std::size_t>(rows) * static_cast<std::size_t>(std::max(scan.bins, 0));
  if (scan.bins < 0 || scan.power.size() != expected)
    throw std::invalid_argument("k-strongest: polar image has " + std::to_string(scan.power.size()) +
                                " values, expected rows × bins = " + std::to_string(rows) + " × " +
                                std::to_string(scan.bins));
  if (!scan.azimuth_stamp_ns.empty() && static_cast<int>(scan.azimuth_stamp_ns.size()) != rows)
    throw std::invalid_argument("k-strongest: azimuth_stamp_ns has " + std::to_string(scan.azimuth_stamp_ns.size()) +
                                " entries for " + std::to_string(rows) + " rows");
  if (!(scan.range_resolution_m > 0.0)) throw std::invalid_argument("k-strongest: range_resolution_m must be > 0");

  // Bin window from the distance limits, tested on the same range formula as the output points.
  int first_bin = 0;
  while (first_bin < scan.bins && scan.binRange_m(first_bin) < o.min_distance_m) ++first_bin;
  int end_bin = scan.bins;
  if (o.max_distance_m > 0.0)
    while (end_bin > first_bin && scan.binRange_m(end_bin - 1) > o.max_distance_m) --end_bin;

  RadarCloud cloud;
  cloud.stamp_ns = scan.stamp_ns;
  cloud.frame_id = frame_id;
  const std::size_t capacity = static_cast<std::size_t>(rows) * static_cast<std::size_t>(o.k);
  cloud.reserve(capacity);
  auto& time_offset = cloud.extra["time_offset_s"];
  auto& azimuth_index = cloud.extra["azimuth_index"];
  time_offset.reserve(capacity);
  azimuth_index.reserve(capacity);

  std::vector<std::pair<float, int>> candidates;  // (power, bin)
  candidates.reserve(static_cast<std::size_t>(std::max(scan.bins, 0)));
  for (int row = 0; row < rows; ++row) {
    candidates.clear();
    for (int bin = first_bin; bin < end_bin; ++bin) {
      const float z = scan.at(row, bin);
      if (z >= o.z_min) candidates.emplace_back(z, bin);
    }
    const std::size_t keep = std::min(candidates.size(), static_cast<std::size_t>(o.k));
    // Strongest first; equal power: nearer bin first (a total order, so the selection is unique).
    auto stronger = [](const std::pair<float, int>& a, const std::pair<float, int>& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    };
    std::nth_element(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep), candidates.end(),
                     stronger);
    candidates.resize(keep);
    std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.second < b.second; });

    const double a = scan.azimuth_rad[static_cast<std::size_t>(row)];
    const double c = std::cos(a), s = std::sin(a);
    const float dt =
        scan.azimuth_stamp_ns.empty()
            ? 0.0f
            : static_cast<float>(nsToSeconds(scan.azimuth_stamp_ns[static_cast<std::size_t>(row)] - scan.stamp_ns));
    for (const auto& [z, bin] : candidates) {
      const double r = scan.binRange_m(bin);
      cloud.push_back(Eigen::Vector3f(static_cast<float>(r * c), static_cast<float>(r * s), 0.0f), 0.0f, z);
      time_offset.push_back(dt);
      azimuth_index.push_back(static_cast<float>(row));
    }
  }
  return cloud;
}

}  // namespace rslam::features
