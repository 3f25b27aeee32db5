#include "rslam/sim/radar.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "rslam/sim/noise.hpp"

namespace rslam::sim {

namespace {

Eigen::Matrix3d rpy(const Eigen::Vector3d& r) {
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double materialPower(const RadarConfig& c, Material m) {
  switch (m) {
    case Material::Ground:
      return c.power_ground_db;
    case Material::Trunk:
      return c.power_trunk_db;
    case Material::Rock:
      return c.power_rock_db;
    case Material::Vegetation:
      return c.power_vegetation_db;
    case Material::Wall:
      return c.power_wall_db;
    case Material::Fixture:
      return c.power_fixture_db;
    case Material::Vehicle:
      return c.power_vehicle_db;
    case Material::Person:
      return c.power_person_db;
    case Material::Count:
      break;
  }
  return c.power_wall_db;
}

bool isRough(Material m) { return m == Material::Ground || m == Material::Vegetation; }

struct RawPoint {
  double range_m, az_rad, el_rad, doppler_mps, power_db;
  PointLabel label;
  Material material;
  double true_range_m;
};

using Uniform = std::uniform_real_distribution<double>;
// One object for the whole scan: it keeps the second value of each pair it draws.
using Normal = std::normal_distribution<double>;

struct RayFan {
  std::vector<Eigen::Vector3f> dirs;  // world frame
  std::vector<float> az, el;          // sensor frame
};

// Stratified jittered directions: dense and even like a real beam pattern, never a lattice.
RayFan jitteredRays(const RadarConfig& c, const Eigen::Matrix3d& R_ws, std::mt19937_64& rng, Uniform& U01) {
  const int na = c.azimuth_rays, ne = c.elevation_rays;
  RayFan fan;
  fan.dirs.resize(static_cast<std::size_t>(na) * ne);
  fan.az.resize(fan.dirs.size());
  fan.el.resize(fan.dirs.size());
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < ne; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * ne + j;
      const double az = c.azimuth_fov_rad * ((i + U01(rng)) / na - 0.5);
      const double el = c.elevation_fov_rad * ((j + U01(rng)) / ne - 0.5);
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      fan.dirs[k] = (R_ws * d).cast<float>();
      fan.az[k] = static_cast<float>(az);
      fan.el[k] = static_cast<float>(el);
    }
  return fan;
}

// --- Radar-like detections (docs/simulator.md "Radar-like detections") -------------------------
// A patch's state at scan k is a pure function of (seed, patch, k), so a scan does not depend on
// the scans simulated before it, on their order or on threads.

// Uniform in (0, 1) from 53 bits of a hash: never 0, so its logarithm is finite.
double unitOpen(std::uint64_t h) { return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

// Patch of a point: the cube of edge patch_size_m it lies in, hashed with the mover it belongs
// to (-1: the static world).
std::uint64_t patchId(std::uint64_t seed, const Eigen::Vector3d& p, double patch_size_m, int mover) {
  const auto cell = [patch_size_m](double x) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / patch_size_m)));
  };
  std::uint64_t h = splitmix64(seed ^ cell(p.x()) * 0x8DA6B343ULL);
  h = splitmix64(h ^ cell(p.y()) * 0xD8163841ULL);
  h = splitmix64(h ^ cell(p.z()) * 0xCB1AB31FULL);
  return splitmix64(h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(mover) + 1));
}

std::uint64_t stepHash(std::uint64_t patch, std::uint64_t k) { return splitmix64(patch ^ splitmix64(k)); }
enum Lane : std::uint64_t { kRefresh = 0, kDetect = 1, kRcs1 = 2, kRcs2 = 3, kGlint = 4 };
double laneUniform(std::uint64_t h, Lane lane) { return unitOpen(splitmix64(h + 0x632BE59BD9B4E019ULL * lane)); }

// The last scan j <= k at which the patch redrew its state: every scan redraws with probability
// 1 - persistence, so keeping the state drawn at j makes the patch's detected / not detected a
// two-state Markov chain whose stationary probability is the ray's own detection probability pd
// (stay detected: persistence + (1 - persistence) pd; re-appear: (1 - persistence) pd). Scan 0
// always draws; looking back is capped (persistence <= 0.99: 1024 scans leave 3e-5 unresolved,
// which then use scan k - 1024's draw).
std::uint64_t lastRedraw(std::uint64_t patch, std::uint64_t k, double persistence) {
  constexpr std::uint64_t kMaxLookback = 1024;
  if (persistence <= 0.0) return k;
  const std::uint64_t oldest = k > kMaxLookback ? k - kMaxLookback : 0;
  std::uint64_t j = k;
  while (j > oldest && laneUniform(stepHash(patch, j), kRefresh) < persistence) --j;
  return j;
}

// Swerling I / III power fluctuation in dB, linear-domain mean 1 (exponential; chi-square with 4
// degrees of freedom over 4).
double fluctuationDb(PowerFluctuation f, std::uint64_t state) {
  switch (f) {
    case PowerFluctuation::Swerling1:
      return 10.0 * std::log10(-std::log(laneUniform(state, kRcs1)));
    case PowerFluctuation::Swerling3:
      return 10.0 * std::log10(-0.5 * (std::log(laneUniform(state, kRcs1)) + std::log(laneUniform(state, kRcs2))));
    case PowerFluctuation::None:
      break;
  }
  return 0.0;
}

// The patch state a ray sees in scan k: its detection uniform and its power fluctuation.
struct PatchState {
  double u_det, fluctuation_db;
};
PatchState patchState(const RadarConfig& c, std::uint64_t patch, std::uint64_t k) {
  const bool glint = c.glint_fraction > 0.0 && laneUniform(patch, kGlint) < c.glint_fraction;
  const std::uint64_t state = stepHash(patch, lastRedraw(patch, k, glint ? c.glint_persistence : c.patch_persistence));
  return {laneUniform(state, kDetect), fluctuationDb(c.power_fluctuation, state)};
}

// Antenna pattern in dB: separable, quadratic in the angle from the boresight per axis.
double beamLossDb(const RadarConfig& c, double az, double el) {
  const double a = 2.0 * az / c.azimuth_fov_rad, e = 2.0 * el / c.elevation_fov_rad;
  return c.beam_edge_loss_db * (a * a + e * e);
}

double powerOf(const RadarConfig& c, Material m, double cos_inc, double range) {
  const double e = isRough(m) ? c.power_ground_incidence_exponent : c.power_incidence_exponent;
  return materialPower(c, m) + 10.0 * e * std::log10(std::max(cos_inc, 1e-3)) -
         c.range_loss_db_per_decade * std::log10(std::max(range, 1.0));
}

// Where the sensor is and how it moves during the scan (world frame).
struct SensorMotion {
  Eigen::Vector3d S, v_s;
  double t_s;
};

// What the scan's patches need: the scan index and the patch stream's seed; which parts of the
// radar-like model are on.
struct PatchContext {
  std::uint64_t scan = 0, seed = 0;
  bool detect = false, fluctuate = false;  // detectability from the patch; power fluctuation
  ScanTruth* truth = nullptr;              // collects every hit's patch and whether it was detected
  bool needed() const { return detect || fluctuate || truth; }
};

struct GhostSeed {
  Eigen::Vector3d P1, n;
  double r1;
  float az, el;
};

// The detections of a scan, and the first bounces of those that send a multipath ghost.
struct Detections {
  std::vector<RawPoint> pts;
  std::vector<Eigen::Vector3f> ghost_org, ghost_dir;
  std::vector<GhostSeed> ghosts;
  std::size_t nhit = 0;
};

void detectHits(const RadarConfig& c, const RayCaster& caster, const SensorMotion& s, const RayFan& fan,
                const std::vector<RayHit>& hits, const PatchContext& pc, std::mt19937_64& rng, Uniform& U01,
                Detections& det) {
  const double range_cap = c.max_range_m;
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const RayHit& h = hits[k];
    // Drawn for every ray, hit or not: a ray that grazes an edge differently (e.g. in a rotated
    // world) must not shift the random numbers of all the rays after it.
    double u_det = U01(rng);
    const double u_ghost = U01(rng);
    if (!h.hit) continue;
    ++det.nhit;
    const Eigen::Vector3d d = fan.dirs[k].cast<double>();
    const Eigen::Vector3d n = h.normal.cast<double>();
    const double cos_inc = std::min(1.0, std::abs(d.dot(n)));
    const double r = h.range_m;
    const double ed = isRough(h.material) ? c.detection_ground_incidence_exponent : c.detection_incidence_exponent;
    const double falloff = 1.0 - c.detection_range_falloff * (r / range_cap) * (r / range_cap);
    const double pd = c.detection_probability * std::pow(cos_inc, ed) * std::max(0.0, falloff);
    Eigen::Vector3d v_pt = Eigen::Vector3d::Zero();
    Eigen::Isometry3d T_world_mover = Eigen::Isometry3d::Identity();
    if (h.mover >= 0) caster.moverState(h.mover, s.t_s, T_world_mover, v_pt);
    double fluctuation_db = 0.0;
    if (pc.needed()) {
      const Eigen::Vector3d P = T_world_mover.inverse() * (s.S + r * d);  // a mover's patches move with it
      const std::uint64_t patch = patchId(pc.seed, P, c.patch_size_m, h.mover);
      const PatchState st = patchState(c, patch, pc.scan);
      if (pc.detect) u_det = st.u_det;
      fluctuation_db = st.fluctuation_db;
      if (pc.truth) {
        pc.truth->hit_patch_ids.push_back(patch);
        pc.truth->hit_detected.push_back(u_det < pd ? 1 : 0);
      }
    }
    if (u_det >= pd) continue;
    RawPoint p;
    p.true_range_m = r;
    p.range_m = r;
    p.az_rad = fan.az[k];
    p.el_rad = fan.el[k];
    p.doppler_mps = d.dot(v_pt - s.v_s);  // d(range)/dt: positive when moving away
    p.power_db = powerOf(c, h.material, cos_inc, r);
    if (pc.fluctuate) p.power_db += fluctuation_db;
    if (c.beam_edge_loss_db > 0.0) p.power_db -= beamLossDb(c, fan.az[k], fan.el[k]);
    p.label = h.mover >= 0 ? PointLabel::Moving : PointLabel::Static;
    p.material = h.material;
    det.pts.push_back(p);
    if (u_ghost < c.ghost_probability) {
      const Eigen::Vector3d P1 = s.S + r * d;
      const Eigen::Vector3d d2 = d - 2.0 * d.dot(n) * n;
      det.ghost_org.push_back((P1 + 1e-3 * n).cast<float>());
      det.ghost_dir.push_back(d2.normalized().cast<float>());
      det.ghosts.push_back({P1, n, r, fan.az[k], fan.el[k]});
    }
  }
}

// Multipath: the specular bounce off the first surface is traced to a second one, whose echo
// returns straight to the sensor (sensor → P1 → P2 → sensor). The radar reports it along the
// first leg's direction at half the path length, i.e. behind the true surface, and with the
// path's Doppler, which disagrees with that direction's static-world Doppler.
void traceGhosts(const RadarConfig& c, const RayCaster& caster, const SensorMotion& s, const PatchContext& pc,
                 std::mt19937_64& rng, Normal& N01, Detections& det) {
  std::vector<RayHit> g;
  caster.cast(det.ghost_org, det.ghost_dir, 0.0f, static_cast<float>(c.max_range_m), g);
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!g[k].hit) continue;
    const GhostSeed& gs = det.ghosts[k];
    const Eigen::Vector3d d2 = det.ghost_dir[k].cast<double>();
    const Eigen::Vector3d P2 = gs.P1 + static_cast<double>(g[k].range_m) * d2;
    const double r3 = (P2 - s.S).norm();
    const double R = 0.5 * (gs.r1 + g[k].range_m + r3);
    if (R > c.max_range_m || r3 < 1e-3) continue;
    Eigen::Vector3d v2 = Eigen::Vector3d::Zero();
    Eigen::Isometry3d T_world_mover = Eigen::Isometry3d::Identity();
    if (g[k].mover >= 0) caster.moverState(g[k].mover, s.t_s, T_world_mover, v2);
    const Eigen::Vector3d d1 = (gs.P1 - s.S) / gs.r1, d3 = (P2 - s.S) / r3;
    RawPoint p;
    p.true_range_m = R;
    p.range_m = R;
    p.az_rad = gs.az;
    p.el_rad = gs.el;
    p.doppler_mps = 0.5 * (-d1.dot(s.v_s) + d2.dot(v2) + d3.dot(v2 - s.v_s)) + c.ghost_doppler_spread_mps * N01(rng);
    const double cos2 = std::min(1.0, static_cast<double>(std::abs(det.ghost_dir[k].dot(g[k].normal))));
    p.power_db = powerOf(c, g[k].material, cos2, R) - c.ghost_loss_db;
    // A ghost's echo fluctuates with the second surface's patch.
    if (pc.fluctuate)
      p.power_db += patchState(c, patchId(pc.seed, T_world_mover.inverse() * P2, c.patch_size_m, g[k].mover), pc.scan)
                        .fluctuation_db;
    if (c.beam_edge_loss_db > 0.0) p.power_db -= beamLossDb(c, gs.az, gs.el);
    p.label = PointLabel::Ghost;
    p.material = g[k].material;
    det.pts.push_back(p);
  }
}

// Clutter: receiver/processing false alarms anywhere in the field of view. Its power follows a
// range law and the antenna pattern like the targets' when those are configured, with a spread
// drawn here, before the threshold.
void addClutter(const RadarConfig& c, std::mt19937_64& rng, Uniform& U01, Normal& N01, std::vector<RawPoint>& pts) {
  const std::size_t ndet = pts.size();
  if (!(c.clutter_fraction > 0 && ndet > 0)) return;
  std::poisson_distribution<int> count(c.clutter_fraction * static_cast<double>(ndet));
  const int nc = count(rng);
  for (int i = 0; i < nc; ++i) {
    RawPoint p;
    p.range_m = p.true_range_m = c.min_range_m + (c.max_range_m - c.min_range_m) * U01(rng);
    p.az_rad = c.azimuth_fov_rad * (U01(rng) - 0.5);
    p.el_rad = c.elevation_fov_rad * (U01(rng) - 0.5);
    p.doppler_mps = c.clutter_doppler_mps * (2.0 * U01(rng) - 1.0);
    p.power_db = c.clutter_power_db;
    if (c.clutter_range_loss_db_per_decade > 0.0)
      p.power_db -=
          c.clutter_range_loss_db_per_decade * std::log10(std::max(p.range_m, 0.1) / c.clutter_reference_range_m);
    if (c.beam_edge_loss_db > 0.0) p.power_db -= beamLossDb(c, p.az_rad, p.el_rad);
    if (c.clutter_power_spread_db > 0.0) p.power_db += c.clutter_power_spread_db * N01(rng);
    p.label = PointLabel::Clutter;
    p.material = Material::Ground;
    pts.push_back(p);
  }
}

// The CFAR-like threshold: echoes weaker than the noise floor plus the threshold are not detected.
// On the echo power before the reading noise (drawn in writePoints), so it draws nothing.
void applyThreshold(const RadarConfig& c, const std::vector<RawPoint>& pts, std::vector<std::size_t>& order) {
  if (c.cfar_threshold_db <= 0.0) return;
  const double min_db = c.noise_floor_db + c.cfar_threshold_db;
  order.erase(std::remove_if(order.begin(), order.end(), [&](std::size_t i) { return pts[i].power_db < min_db; }),
              order.end());
}

// The sensor's own sensitivity: every echo (targets, ghosts, clutter) is weaker by this before the
// threshold. Skipped at 0, so a profile without it keeps its stream bit for bit.
void applySensitivityLoss(const RadarConfig& c, std::vector<RawPoint>& pts) {
  if (c.sensitivity_loss_db <= 0.0) return;
  for (RawPoint& p : pts) p.power_db -= c.sensitivity_loss_db;
}

// The resolution-cell detector of a single-chip radar: its CFAR runs on the range x Doppler map
// and angles are estimated per detected cell, a few peaks of the cell's angle spectrum at most, so
// a scan holds at most cell_max_detections detections per cell however many surfaces share it.
// This, not the number of rays, sets how many points a scene yields. The strongest of a cell are
// kept, by noise-free power (ties: the lower index), on the noise-free range and Doppler, so it
// draws nothing.
void keepStrongestPerCell(const RadarConfig& c, const std::vector<RawPoint>& pts, std::vector<std::size_t>& order) {
  if (c.range_cell_m <= 0.0 || c.doppler_cell_mps <= 0.0 || order.empty()) return;
  using Cell = std::pair<std::int64_t, std::int64_t>;
  std::map<Cell, std::vector<std::size_t>> cells;
  for (std::size_t i : order)
    cells[{static_cast<std::int64_t>(std::floor(pts[i].range_m / c.range_cell_m)),
           static_cast<std::int64_t>(std::floor(pts[i].doppler_mps / c.doppler_cell_mps + 0.5))}]
        .push_back(i);
  const auto stronger = [&pts](std::size_t a, std::size_t b) {
    return pts[a].power_db != pts[b].power_db ? pts[a].power_db > pts[b].power_db : a < b;
  };
  const std::size_t per_cell = static_cast<std::size_t>(std::max(1, c.cell_max_detections));
  std::vector<std::size_t> kept;
  for (auto& [cell, members] : cells) {
    if (members.size() > per_cell) {
      std::partial_sort(members.begin(), members.begin() + static_cast<std::ptrdiff_t>(per_cell), members.end(),
                        stronger);
      members.resize(per_cell);
    }
    kept.insert(kept.end(), members.begin(), members.end());
  }
  std::sort(kept.begin(), kept.end());
  order = std::move(kept);
}

// The detection budget: a radar that finds more detections than it may report keeps the
// strongest (a truncated CFAR peak list). By noise-free power, so that the budget draws nothing
// from the scan's random stream; indices sorted afterwards, so that the kept set does not depend
// on how std::nth_element permutes.
void keepStrongest(int max_detections, const std::vector<RawPoint>& pts, std::vector<std::size_t>& order) {
  if (max_detections <= 0 || order.size() <= static_cast<std::size_t>(max_detections)) return;
  const auto keep = order.begin() + max_detections;
  std::nth_element(order.begin(), keep, order.end(), [&pts](std::size_t a, std::size_t b) {
    return pts[a].power_db != pts[b].power_db ? pts[a].power_db > pts[b].power_db : a < b;
  });
  order.erase(keep, order.end());
  std::sort(order.begin(), order.end());
}

// The points as the sensor reports them: measurement noise, output frame and sign, in `order`.
void writePoints(const RadarConfig& c, const std::vector<RawPoint>& pts, const std::vector<std::size_t>& order,
                 const Eigen::Matrix3f& R_out, std::mt19937_64& rng, Normal& N01, RadarCloud& cloud, ScanTruth* truth) {
  cloud.reserve(pts.size());
  auto& range_out = cloud.extra["range"];
  range_out.reserve(pts.size());
  std::vector<float>* label_out = c.emit_labels ? &cloud.extra["label"] : nullptr;
  std::vector<float>* az_out = c.emit_angles ? &cloud.extra["azimuth"] : nullptr;
  std::vector<float>* el_out = c.emit_angles ? &cloud.extra["elevation"] : nullptr;
  for (std::size_t idx : order) {
    const RawPoint& p = pts[idx];
    const double r = std::max(0.05, p.range_m + c.range_noise_m * N01(rng));
    const double az = p.az_rad + c.azimuth_noise_rad * N01(rng);
    const double el = p.el_rad + c.elevation_noise_rad * N01(rng);
    const double dop = (1.0 + c.doppler_scale_error) * p.doppler_mps + c.doppler_noise_mps * N01(rng);
    double pw = p.power_db + (p.label == PointLabel::Clutter ? 1.0 : c.power_noise_db) * N01(rng);
    if (c.report_snr) pw -= c.noise_floor_db;
    const Eigen::Vector3f xyz(static_cast<float>(r * std::cos(el) * std::cos(az)),
                              static_cast<float>(r * std::cos(el) * std::sin(az)),
                              static_cast<float>(r * std::sin(el)));
    cloud.push_back(R_out * xyz, static_cast<float>(c.doppler_sign * dop), static_cast<float>(pw));
    range_out.push_back(static_cast<float>(r));
    if (label_out) label_out->push_back(static_cast<float>(p.label));
    if (az_out) az_out->push_back(static_cast<float>(az));
    if (el_out) el_out->push_back(static_cast<float>(el));
    if (truth) {
      truth->labels.push_back(p.label);
      truth->materials.push_back(p.material);
      truth->true_range_m.push_back(static_cast<float>(p.true_range_m));
    }
  }
}

}  // namespace

RadarModel::RadarModel(const RadarConfig& config, const Trajectory& trajectory, RayCaster& caster, std::uint64_t seed)
    : cfg_(config), traj_(&trajectory), caster_(&caster), seed_(seed) {}

Eigen::Isometry3d RadarModel::T_base_sensor_nominal() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rpy(cfg_.mount_rpy_rad);
  T.translation() = cfg_.mount_xyz_m;
  return T;
}

Eigen::Isometry3d RadarModel::T_base_sensor_true() const {
  Eigen::Isometry3d T = T_base_sensor_nominal();
  T.linear() = T.linear() * Eigen::AngleAxisd(cfg_.yaw_misalignment_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Eigen::Matrix3d RadarModel::R_sensor_output() const {
  if (!cfg_.hugin_frame) return Eigen::Matrix3d::Identity();
  // Hugin: x_std = y_hugin, y_std = -x_hugin.
  Eigen::Matrix3d R;
  R << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  return R;
}

RadarCloud RadarModel::simulate(std::uint64_t scan_index, double t_s, StampNs stamp_ns, ScanTruth* truth) const {
  const RadarConfig& c = cfg_;
  auto rng = makeRng(seed_, "radar.scan", scan_index);
  Uniform U01(0.0, 1.0);
  Normal N01(0.0, 1.0);

  const FrameKinematics kin = traj_->kinematics(t_s, T_base_sensor_true());
  const Eigen::Matrix3d R_ws = kin.T_world_frame.linear();
  const SensorMotion motion{kin.T_world_frame.translation(), kin.velocity_world_mps, t_s};
  caster_->updateMovers(t_s);

  const RayFan fan = jitteredRays(c, R_ws, rng, U01);
  std::vector<RayHit> hits;
  caster_->cast(motion.S.cast<float>(), fan.dirs, static_cast<float>(c.min_range_m), static_cast<float>(c.max_range_m),
                hits);
  if (truth) {
    truth->hit_patch_ids.clear();
    truth->hit_detected.clear();
  }
  PatchContext pc;
  pc.scan = scan_index;
  pc.seed = streamSeed(seed_, "radar.patch");
  pc.detect = c.patch_persistence > 0.0 || c.glint_fraction > 0.0;
  pc.fluctuate = c.power_fluctuation != PowerFluctuation::None;
  pc.truth = truth;
  Detections det;
  det.pts.reserve(hits.size() + hits.size() / 4);
  detectHits(c, *caster_, motion, fan, hits, pc, rng, U01, det);
  if (!det.ghosts.empty()) traceGhosts(c, *caster_, motion, pc, rng, N01, det);
  addClutter(c, rng, U01, N01, det.pts);

  // Sensor output order carries no information about the point's origin.
  applySensitivityLoss(c, det.pts);
  std::vector<std::size_t> order(det.pts.size());
  std::iota(order.begin(), order.end(), 0);
  applyThreshold(c, det.pts, order);
  keepStrongestPerCell(c, det.pts, order);
  keepStrongest(c.max_detections, det.pts, order);
  std::shuffle(order.begin(), order.end(), rng);

  RadarCloud cloud;
  cloud.stamp_ns = stamp_ns;
  cloud.frame_id = frameId();
  const Eigen::Matrix3f R_out = R_sensor_output().transpose().cast<float>();  // output ← std
  if (truth) {
    truth->labels.clear();
    truth->materials.clear();
    truth->true_range_m.clear();
    truth->sensor = kin;
    truth->velocity_sensor_mps = R_ws.transpose() * motion.v_s;
    truth->rays = fan.dirs.size();
    truth->hits = det.nhit;
  }
  writePoints(c, det.pts, order, R_out, rng, N01, cloud, truth);
  return cloud;
}

}  // namespace rslam::sim
