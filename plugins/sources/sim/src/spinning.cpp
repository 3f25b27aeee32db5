#include "rslam/sim/spinning.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rslam/sim/noise.hpp"

namespace rslam::sim {

namespace {
constexpr double kUnitsPerDb = 2.5;

// Fast uniform (0, 1] for the per-bin speckle: 1.5 M draws per image.
struct FastUniform {
  std::uint64_t s;
  double operator()() {
    s = splitmix64(s);
    return (static_cast<double>(s >> 11) + 1.0) * (1.0 / 9007199254740992.0);
  }
};

double materialDb(Material m) {
  switch (m) {
    case Material::Ground:
      return 52.0;
    case Material::Vegetation:
      return 55.0;
    case Material::Trunk:
      return 62.0;
    case Material::Rock:
      return 62.0;
    case Material::Wall:
      return 62.0;
    case Material::Fixture:
      return 68.0;
    case Material::Vehicle:
      return 72.0;
    case Material::Person:
      return 55.0;
    case Material::Count:
      break;
  }
  return 60.0;
}
}  // namespace

SpinningRadarModel::SpinningRadarModel(const SpinningConfig& config, const Trajectory& trajectory, RayCaster& caster,
                                       std::uint64_t seed)
    : cfg_(config), traj_(&trajectory), caster_(&caster), seed_(seed) {}

Eigen::Isometry3d SpinningRadarModel::T_base_sensor() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = cfg_.mount_xyz_m;
  return T;
}

PolarScan SpinningRadarModel::simulate(std::uint64_t scan_index, double t_s, StampNs stamp_ns, StampNs start_ns) const {
  const int rows = cfg_.azimuths, bins = cfg_.bins;
  const double res = cfg_.range_resolution_m, max_range = res * bins;
  FastUniform fu{streamSeed(seed_, "spinning.scan", scan_index)};
  PolarScan scan;
  scan.stamp_ns = stamp_ns;
  scan.range_resolution_m = res;
  scan.bins = bins;
  scan.azimuth_rad.resize(rows);
  scan.azimuth_stamp_ns.resize(rows);
  std::vector<double> lin(static_cast<std::size_t>(rows) * bins, 0.0);
  const double period = 1.0 / cfg_.rate_hz;
  caster_->updateMovers(t_s + 0.5 * period);

  const int nb = std::max(1, cfg_.beam_rays), ne = std::max(1, cfg_.elevation_rays);
  std::vector<Eigen::Vector3f> dirs(static_cast<std::size_t>(nb) * ne), mp_org, mp_dir;
  std::vector<RayHit> hits, mp_hits;
  std::vector<double> mp_r1, mp_db;
  for (int row = 0; row < rows; ++row) {
    const double frac = static_cast<double>(row) / rows;
    const double t_row = t_s + frac * period;
    double az = 2.0 * kPi * frac * (cfg_.counter_clockwise ? 1.0 : -1.0);
    az = std::fmod(az + 2.0 * kPi, 2.0 * kPi);
    scan.azimuth_rad[row] = az;
    scan.azimuth_stamp_ns[row] = start_ns + secondsToNs(t_row);
    // Pose at this azimuth's own time: the image is motion-distorted like the real one.
    const Eigen::Isometry3d T = traj_->pose(t_row) * T_base_sensor();
    const Eigen::Matrix3d R = T.linear();
    for (int b = 0; b < nb; ++b)
      for (int e = 0; e < ne; ++e) {
        const double a = az + cfg_.beam_width_rad * ((b + fu()) / nb - 0.5);
        const double el = cfg_.elevation_fov_rad * ((e + fu()) / ne - 0.5);
        dirs[static_cast<std::size_t>(b) * ne + e] =
            (R * Eigen::Vector3d(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el))).cast<float>();
      }
    caster_->cast(T.translation().cast<float>(), dirs, 0.5f, static_cast<float>(max_range), hits);
    mp_org.clear();
    mp_dir.clear();
    mp_r1.clear();
    mp_db.clear();
    double* out = &lin[static_cast<std::size_t>(row) * bins];
    auto deposit = [&](double range, double db) {
      const double p = std::pow(10.0, db / 10.0) / (nb * ne);
      const double x = range / res - 0.5;
      const int i0 = static_cast<int>(std::floor(x));
      const double w = x - i0;
      // Speckle: the echo power of a rough target is exponentially distributed.
      const double sp = -std::log(fu());
      if (i0 >= 0 && i0 < bins) out[i0] += (1.0 - w) * p * sp;
      if (i0 + 1 >= 0 && i0 + 1 < bins) out[i0 + 1] += w * p * sp;
    };
    for (std::size_t k = 0; k < hits.size(); ++k) {
      if (!hits[k].hit) continue;
      const double r = hits[k].range_m;
      const double cos_inc = std::abs(dirs[k].dot(hits[k].normal));
      const double db = materialDb(hits[k].material) + 10.0 * std::log10(std::max(cos_inc, 1e-3)) -
                        20.0 * std::log10(std::max(r, 1.0));
      deposit(r, db);
      if (fu() < cfg_.multipath_probability) {
        const Eigen::Vector3f n = hits[k].normal;
        const Eigen::Vector3f d2 = dirs[k] - 2.0f * dirs[k].dot(n) * n;
        mp_org.push_back(T.translation().cast<float>() + static_cast<float>(r) * dirs[k] + 1e-3f * n);
        mp_dir.push_back(d2.normalized());
        mp_r1.push_back(r);
        mp_db.push_back(db);
      }
    }
    if (!mp_org.empty()) {
      caster_->cast(mp_org, mp_dir, 0.0f, static_cast<float>(max_range), mp_hits);
      for (std::size_t k = 0; k < mp_hits.size(); ++k) {
        if (!mp_hits[k].hit) continue;
        // sensor → P1 → P2 → sensor: appears at half the path length, behind P1.
        const Eigen::Vector3f P2 = mp_org[k] + mp_hits[k].range_m * mp_dir[k];
        const double r3 = (P2 - T.translation().cast<float>()).norm();
        const double R2 = 0.5 * (mp_r1[k] + mp_hits[k].range_m + r3);
        if (R2 < max_range) deposit(R2, mp_db[k] - 10.0 - 20.0 * std::log10(R2 / std::max(mp_r1[k], 1.0)));
      }
    }
  }
  const double noise_lin = std::pow(10.0, cfg_.noise_floor_db / 10.0);
  scan.power.resize(lin.size());
  for (std::size_t i = 0; i < lin.size(); ++i) {
    const double p = lin[i] + noise_lin * -std::log(fu());
    scan.power[i] = static_cast<float>(std::clamp(kUnitsPerDb * 10.0 * std::log10(p), 0.0, 255.0));
  }
  return scan;
}

}  // namespace rslam::sim
