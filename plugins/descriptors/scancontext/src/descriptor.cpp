#include "rslam/scancontext/descriptor.hpp"
#include <rslam/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rslam::scancontext {

namespace {

// atan2 to ~1e-5 rad (Hastings' minimax polynomial on [0, 1] plus octant folding): 0.8 mm at
// 80 m, far below a 3° sector, and several times faster than std::atan2, which dominated the
// descriptor time on 50 000-point submaps.
inline float fastAtan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = std::max(ax, ay);
  if (hi == 0.0f) return 0.0f;
  const float t = std::min(ax, ay) / hi;
  const float t2 = t * t;
  float a = t * (0.9998660f + t2 * (-0.3302995f + t2 * (0.1801410f + t2 * (-0.0851330f + t2 * 0.0208351f))));
  if (ay > ax) a = static_cast<float>(kPi / 2) - a;
  if (x < 0.0f) a = static_cast<float>(kPi) - a;
  return y < 0.0f ? -a : a;
}
}  // namespace

Encoding encodingFromString(const std::string& name) {
  if (name == "sum_intensity") return Encoding::SumIntensity;
  if (name == "z_max") return Encoding::ZMax;
  if (name == "p_max") return Encoding::PMax;
  throw std::invalid_argument("scancontext: unknown encoding '" + name + "' (expected sum_intensity, z_max or p_max)");
}

const char* toString(Encoding e) {
  switch (e) {
    case Encoding::SumIntensity:
      return "sum_intensity";
    case Encoding::ZMax:
      return "z_max";
    case Encoding::PMax:
      return "p_max";
  }
  return "?";
}

void DescriptorConfig::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("scancontext: " + what); };
  if (rings < 1) fail("rings must be >= 1, got " + std::to_string(rings));
  if (sectors < 2) fail("sectors must be >= 2, got " + std::to_string(sectors));
  if (!(max_range_m > 0.0)) fail("max_range_m must be > 0");
  if (!(intensity_divider != 0.0) || !std::isfinite(intensity_divider))
    fail("intensity_divider must be finite and non-zero");
  if (fov_only && !(fov_deg > 0.0 && fov_deg <= 360.0)) fail("fov_deg must be in (0, 360]");
  if (search_radius_sectors < 0) fail("search_radius_sectors must be >= 0");
  if (!std::isfinite(empty_value)) fail("empty_value must be finite");
  for (double o : augmentation_offsets_m)
    if (!std::isfinite(o)) fail("augmentation_offsets_m must be finite");
}

double DescriptorConfig::spanRad() const { return fov_only ? fov_deg * kPi / 180.0 : kTwoPi; }

LevelledPoints accumulateSubmap(const std::vector<std::shared_ptr<const Keyframe>>& submap,
                                const std::string& intensity_field) {
  if (submap.empty() || !submap.back())
    throw std::invalid_argument("scancontext: the submap needs at least one keyframe (newest last)");
  const Keyframe& newest = *submap.back();
  LevelledPoints out;
  out.keyframe_id = newest.id;
  out.stamp_ns = newest.stamp_ns;
  std::size_t total = 0;
  for (const auto& kf : submap)
    if (kf && kf->cloud) total += kf->cloud->size();
  out.xyz_m.reserve(total);
  out.intensity.reserve(total);

  const Eigen::Isometry3d T_newest_world = newest.T_world_base.inverse();
  const Eigen::Matrix3d R_level = newest.levelling.normalized().toRotationMatrix();
  for (const auto& kf : submap) {
    if (!kf || !kf->cloud) continue;
    const RadarCloud& cloud = *kf->cloud;
    cloud.checkConsistent();
    const std::vector<float>* values = &cloud.power_db;
    if (intensity_field != "power_db") {
      auto it = cloud.extra.find(intensity_field);
      if (it == cloud.extra.end())
        throw std::invalid_argument("scancontext: keyframe " + std::to_string(kf->id) + " has no point field '" +
                                    intensity_field + "' (intensity_field)");
      values = &it->second;
    }
    // One float transform per keyframe: level(newest ← kf); float is plenty within 80 m.
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R_level;
    T = T * (T_newest_world * kf->T_world_base);
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      out.xyz_m.push_back(R * cloud.xyz_m[i] + t);
      out.intensity.push_back((*values)[i]);
    }
  }
  return out;
}

PlaceDescriptor ScanContext::toPlaceDescriptor() const {
  PlaceDescriptor d;
  d.keyframe_id = keyframe_id;
  d.stamp_ns = stamp_ns;
  d.cells = cells;
  d.key = ring_key;
  return d;
}

std::size_t ScanContext::memoryBytes() const {
  return sizeof(float) *
             static_cast<std::size_t>(cells.size() + ring_key.size() + sector_key.size() + column_norm.size()) +
         column_occupied.size() + sizeof(ScanContext);
}

ScanContextDescriptor::ScanContextDescriptor(DescriptorConfig config) : config_(std::move(config)) {
  config_.validate();
}

ScanContext ScanContextDescriptor::compute(const std::vector<std::shared_ptr<const Keyframe>>& submap) const {
  return fromPoints(accumulateSubmap(submap, config_.intensity_field), 0.0);
}

std::vector<ScanContext> ScanContextDescriptor::computeAugmented(
    const std::vector<std::shared_ptr<const Keyframe>>& submap) const {
  const LevelledPoints points = accumulateSubmap(submap, config_.intensity_field);
  std::vector<ScanContext> out;
  if (config_.augmentation_offsets_m.empty()) {
    out.push_back(fromPoints(points, 0.0));
    return out;
  }
  out.reserve(config_.augmentation_offsets_m.size());
  for (double offset_m : config_.augmentation_offsets_m) out.push_back(fromPoints(points, offset_m));
  return out;
}

ScanContext ScanContextDescriptor::fromPoints(const LevelledPoints& points, double lateral_offset_m) const {
  const int R = config_.rings;
  const int S = config_.sectors;
  const bool use_max = config_.encoding != Encoding::SumIntensity;
  const float ring_scale = static_cast<float>(R / config_.max_range_m);
  const float sector_scale = static_cast<float>(S / config_.spanRad());
  const float max_range = static_cast<float>(config_.max_range_m);
  const float max_range_sq = max_range * max_range;
  const float half_fov = static_cast<float>(config_.spanRad() / 2.0);
  const float offset = static_cast<float>(lateral_offset_m);
  const float height = static_cast<float>(config_.sensor_height_m);
  const float inv_divider = static_cast<float>(1.0 / config_.intensity_divider);

  ScanContext d;
  d.keyframe_id = points.keyframe_id;
  d.stamp_ns = points.stamp_ns;
  d.lateral_offset_m = lateral_offset_m;
  d.cells = Eigen::MatrixXf::Constant(R, S, use_max ? -std::numeric_limits<float>::infinity() : 0.0f);
  std::vector<std::uint8_t> hit(static_cast<std::size_t>(R) * S, 0);

  const std::size_t n = points.xyz_m.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = points.xyz_m[i];
    const float x = p.x();
    const float y = p.y() - offset;  // origin moved to (0, offset)
    const float r_sq = x * x + y * y;
    if (!(r_sq <= max_range_sq)) continue;  // also drops NaN
    float azimuth = fastAtan2(y, x);
    int sector;
    if (config_.fov_only) {
      if (azimuth < -half_fov || azimuth > half_fov) continue;
      sector = static_cast<int>((azimuth + half_fov) * sector_scale);
    } else {
      if (azimuth < 0.0f) azimuth += static_cast<float>(kTwoPi);
      sector = static_cast<int>(azimuth * sector_scale);
    }
    sector = std::min(std::max(sector, 0), S - 1);
    const int ring = std::min(static_cast<int>(std::sqrt(r_sq) * ring_scale), R - 1);
    float value = 0.0f;
    switch (config_.encoding) {
      case Encoding::SumIntensity:
        value = points.intensity[i] * inv_divider;
        break;
      case Encoding::ZMax:
        value = p.z() + height;
        break;
      case Encoding::PMax:
        value = points.intensity[i];
        break;
    }
    if (!std::isfinite(value)) continue;
    float& cell = d.cells(ring, sector);
    cell = use_max ? std::max(cell, value) : cell + value;
    hit[static_cast<std::size_t>(sector) * R + ring] = 1;
  }

  const float empty = config_.empty_value;
  for (int s = 0; s < S; ++s)
    for (int r = 0; r < R; ++r) {
      float& cell = d.cells(r, s);
      if (!hit[static_cast<std::size_t>(s) * R + r]) cell = empty;
      // Occupancy is read back from the cells (PlaceDescriptor carries no mask), so an occupied
      // cell must never hold the empty value: move it by one ulp.
      else if (cell == empty)
        cell = std::nextafter(cell, std::numeric_limits<float>::infinity());
    }
  finish(d);
  return d;
}

ScanContext ScanContextDescriptor::fromPlaceDescriptor(const PlaceDescriptor& p) const {
  if (p.cells.rows() != config_.rings || p.cells.cols() != config_.sectors)
    throw std::invalid_argument("scancontext: descriptor of " + std::to_string(p.cells.rows()) + "x" +
                                std::to_string(p.cells.cols()) + " cells, configured for " +
                                std::to_string(config_.rings) + "x" + std::to_string(config_.sectors));
  ScanContext d;
  d.keyframe_id = p.keyframe_id;
  d.stamp_ns = p.stamp_ns;
  d.cells = p.cells;
  finish(d);
  return d;
}

void ScanContextDescriptor::finish(ScanContext& d) const {
  const int S = static_cast<int>(d.cells.cols());
  d.ring_key = d.cells.rowwise().mean();
  d.sector_key = d.cells.colwise().mean().transpose();
  d.column_norm = d.cells.colwise().norm().transpose();
  d.column_occupied.assign(static_cast<std::size_t>(S), 0);
  for (int s = 0; s < S; ++s)
    d.column_occupied[static_cast<std::size_t>(s)] = (d.cells.col(s).array() != config_.empty_value).any() ? 1 : 0;
}

double ScanContextDescriptor::yawOfShift(int shift) const {
  double yaw = shift * config_.sectorWidthRad();
  if (config_.circular()) {
    yaw = std::remainder(yaw, kTwoPi);  // (−π, π]
    if (yaw <= -kPi) yaw += kTwoPi;
  }
  return yaw;
}

double ScanContextDescriptor::distanceAtShift(const ScanContext& q, const ScanContext& c, int shift) const {
  const int S = static_cast<int>(q.cells.cols());
  const int R = static_cast<int>(q.cells.rows());
  const bool circular = config_.circular();
  const float* qd = q.cells.data();
  const float* cd = c.cells.data();
  double similarity = 0.0;
  int overlap = 0;
  for (int j = 0; j < S; ++j) {
    int i = j - shift;
    if (circular) {
      i %= S;
      if (i < 0) i += S;
    } else if (i < 0 || i >= S) {
      continue;
    }
    if (!q.column_occupied[static_cast<std::size_t>(i)] || !c.column_occupied[static_cast<std::size_t>(j)]) continue;
    const float nq = q.column_norm(i);
    const float nc = c.column_norm(j);
    ++overlap;
    // An occupied column of zeros (possible with empty_value ≠ 0) has no direction: it is
    // similar only to another zero column.
    if (nq <= 0.0f || nc <= 0.0f) {
      similarity += (nq <= 0.0f && nc <= 0.0f) ? 1.0 : 0.0;
      continue;
    }
    const float* a = qd + static_cast<std::ptrdiff_t>(i) * R;
    const float* b = cd + static_cast<std::ptrdiff_t>(j) * R;
    // Eigen vectorises the reduction explicitly (the compiler may not reorder a float sum).
    const float dot = Eigen::Map<const Eigen::VectorXf>(a, R).dot(Eigen::Map<const Eigen::VectorXf>(b, R));
    similarity += static_cast<double>(dot) / (static_cast<double>(nq) * nc);
  }
  if (overlap == 0) return 1.0;
  // Negative mean similarity (anticorrelated columns, possible with empty −1 or negative dB)
  // is as dissimilar as no overlap: clamp so the distance stays in [0, 1].
  return std::min(1.0, std::max(0.0, 1.0 - similarity / overlap));
}

int ScanContextDescriptor::coarseShift(const ScanContext& q, const ScanContext& c) const {
  // Sector keys (column means) aligned by the least mean squared difference over the columns
  // that pair up at that shift.
  const int S = static_cast<int>(q.cells.cols());
  const bool circular = config_.circular();
  const float* ck = c.sector_key.data();
  int best = 0;
  float best_cost = std::numeric_limits<float>::infinity();
  if (circular) {
    // Query key twice in a row: shift k pairs query (j − k) mod S = doubled[j − k + S].
    std::vector<float> doubled(2 * static_cast<std::size_t>(S));
    std::copy(q.sector_key.data(), q.sector_key.data() + S, doubled.begin());
    std::copy(q.sector_key.data(), q.sector_key.data() + S, doubled.begin() + S);
    for (int k = 0; k < S; ++k) {
      const float cost =
          (Eigen::Map<const Eigen::VectorXf>(doubled.data() + (S - k), S) - Eigen::Map<const Eigen::VectorXf>(ck, S))
              .squaredNorm();
      if (cost < best_cost) {
        best_cost = cost;
        best = k;
      }
    }
    return best;
  }
  const float* qk = q.sector_key.data();
  for (int k = -(S - 1); k <= S - 1; ++k) {
    const int j0 = std::max(0, k), j1 = std::min(S, S + k);  // 0 ≤ j − k < S
    const int n = j1 - j0;
    // Without wrapping, a shift must keep at least half of the columns paired, or a tiny
    // overlap at the edge would win by chance.
    if (2 * n < S) continue;
    float cost = 0.0f;
    for (int j = j0; j < j1; ++j) {
      const float diff = qk[j - k] - ck[j];
      cost += diff * diff;
    }
    cost /= static_cast<float>(n);
    if (cost < best_cost) {
      best_cost = cost;
      best = k;
    }
  }
  return best;
}

Match ScanContextDescriptor::compare(const ScanContext& q, const ScanContext& c) const {
  const int S = config_.sectors;
  if (q.cells.rows() != config_.rings || q.cells.cols() != S || c.cells.rows() != config_.rings || c.cells.cols() != S)
    throw std::invalid_argument("scancontext: compare() of descriptors with another grid than configured");
  Match best;
  best.distance = std::numeric_limits<double>::infinity();
  auto consider = [&](int k) {
    const double dist = distanceAtShift(q, c, k);
    // Ties go to the smaller rotation so that featureless input reports yaw 0.
    if (dist < best.distance || (dist == best.distance && std::abs(k) < std::abs(best.shift))) {
      best.distance = dist;
      best.shift = k;
    }
  };
  const bool circular = config_.circular();
  if (config_.exhaustive) {
    for (int k = circular ? 0 : -(S - 1); k <= S - 1; ++k) consider(circular && k > S / 2 ? k - S : k);
  } else {
    int k0 = coarseShift(q, c);
    if (circular && k0 > S / 2) k0 -= S;
    const int radius = std::min(config_.search_radius_sectors, circular ? S / 2 : S - 1);
    for (int dk = -radius; dk <= radius; ++dk) {
      int k = k0 + dk;
      if (circular) {
        if (k > S / 2) k -= S;
        if (k <= -S / 2 - (S % 2)) k += S;
      } else if (k < -(S - 1) || k > S - 1) {
        continue;
      }
      consider(k);
    }
  }
  if (!std::isfinite(best.distance)) best = Match{};
  best.yaw_rad = yawOfShift(best.shift);
  return best;
}

}  // namespace rslam::scancontext
