#include "rslam/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "world_common.hpp"

namespace rslam::sim {

namespace {
constexpr double kKnotSpacing_m = 0.5;
constexpr double kDiffStep_s = 2e-3;  // finite-difference step for velocities and accelerations
}  // namespace

Trajectory::Trajectory(const World& world, const VehicleConfig& cfg, std::uint64_t seed) : world_(&world), cfg_(cfg) {
  if (world.route_local.size() < 2) throw std::invalid_argument("Trajectory: empty route");
  // Vehicle behaviour on top of the nominal route: corners are cut, the driver weaves a little.
  auto pts = resamplePolyline(world.route_local, kKnotSpacing_m);
  pts = detail::smoothPolyline(pts, kKnotSpacing_m, cfg.corner_smoothing_m, 3);
  const ValueNoise wander(streamSeed(seed, "vehicle.wander"));
  const double A = cfg.lateral_wander_m;
  pts = detail::offsetPolyline(pts, [&](double s) { return A * wander.at(s / 25.0); });
  q_ = resamplePolyline(pts, kKnotSpacing_m);
  const std::size_t n = q_.size();
  s_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) s_[i] = s_[i - 1] + (q_[i] - q_[i - 1]).norm();

  // Speed limit per knot: slowly varying cruise speed, lowered in curves (lateral acceleration).
  const ValueNoise cruise(streamSeed(seed, "vehicle.cruise"));
  std::vector<double> vmax(n);
  const std::size_t k = 2;
  for (std::size_t i = 0; i < n; ++i) {
    double v = cfg.cruise_speed_mps + cfg.speed_variation_mps * cruise.at(s_[i] / 40.0);
    v = std::clamp(v, cfg.min_speed_mps, cfg.max_speed_mps);
    if (i >= k && i + k < n) {
      const Eigen::Vector2d a = (q_[i] - q_[i - k]).head<2>(), b = (q_[i + k] - q_[i]).head<2>();
      const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
      const double kappa = turn / (0.5 * (a.norm() + b.norm()));
      if (kappa > 1e-6) v = std::min(v, std::sqrt(cfg.max_lateral_accel_mps2 / kappa));
    }
    vmax[i] = v;
  }
  v_ = vmax;
  v_.front() = 0.0;
  v_.back() = 0.0;
  const double acc = cfg.max_longitudinal_accel_mps2;
  for (std::size_t i = 1; i < n; ++i)
    v_[i] = std::min(v_[i], std::sqrt(v_[i - 1] * v_[i - 1] + 2 * acc * (s_[i] - s_[i - 1])));
  for (std::size_t i = n - 1; i-- > 0;)
    v_[i] = std::min(v_[i], std::sqrt(v_[i + 1] * v_[i + 1] + 2 * acc * (s_[i + 1] - s_[i])));
  t_.assign(n, cfg.start_still_s);
  for (std::size_t i = 1; i < n; ++i) t_[i] = t_[i - 1] + 2.0 * (s_[i] - s_[i - 1]) / std::max(1e-6, v_[i - 1] + v_[i]);
  duration_s_ = t_.back() + cfg.end_still_s;
}

double Trajectory::distanceAt(double t) const {
  if (t <= t_.front()) return 0.0;
  if (t >= t_.back()) return s_.back();
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin()) - 1;
  const double ds = s_[i + 1] - s_[i];
  // Constant acceleration between knots: s(t) is C1, so velocities are continuous.
  const double a = ds > 0 ? (v_[i + 1] * v_[i + 1] - v_[i] * v_[i]) / (2.0 * ds) : 0.0;
  const double tau = t - t_[i];
  return std::min(s_[i + 1], s_[i] + v_[i] * tau + 0.5 * a * tau * tau);
}

Eigen::Vector3d Trajectory::curve(double s, Eigen::Vector3d* tangent) const {
  // Catmull-Rom through the knots: C1, so heading and yaw rate are continuous.
  const std::size_t n = q_.size();
  s = std::clamp(s, 0.0, s_.back());
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t i = std::min(n - 2, static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin() - 1, 0)));
  const double len = s_[i + 1] - s_[i];
  const double f = len > 0 ? (s - s_[i]) / len : 0.0;
  const Eigen::Vector3d& P1 = q_[i];
  const Eigen::Vector3d& P2 = q_[i + 1];
  const Eigen::Vector3d P0 = i > 0 ? q_[i - 1] : Eigen::Vector3d(2 * P1 - P2);
  const Eigen::Vector3d P3 = i + 2 < n ? q_[i + 2] : Eigen::Vector3d(2 * P2 - P1);
  const Eigen::Vector3d c1 = -P0 + P2, c2 = 2 * P0 - 5 * P1 + 4 * P2 - P3, c3 = -P0 + 3 * P1 - 3 * P2 + P3;
  if (tangent) *tangent = 0.5 * (c1 + 2 * c2 * f + 3 * c3 * f * f);
  return 0.5 * (2 * P1 + c1 * f + c2 * f * f + c3 * f * f * f);
}

Eigen::Isometry3d Trajectory::pose(double t) const {
  Eigen::Vector3d tan;
  const Eigen::Vector3d c = curve(distanceAt(t), &tan);
  Eigen::Vector2d fwd = tan.head<2>();
  if (fwd.norm() < 1e-9) fwd = Eigen::Vector2d::UnitX();
  fwd.normalize();
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  // Wheel contacts: the body rests on the plane through the four contact heights.
  const double hl = 0.5 * cfg_.wheelbase_m, ht = 0.5 * cfg_.track_m;
  auto h = [&](double a, double b) {
    const Eigen::Vector2d p = c.head<2>() + a * fwd + b * left;
    return world_->groundHeightLocal(p.x(), p.y(), c.z());
  };
  const double fl = h(hl, ht), fr = h(hl, -ht), rl = h(-hl, ht), rr = h(-hl, -ht);
  const double slope_fwd = ((fl + fr) - (rl + rr)) / (2.0 * cfg_.wheelbase_m);
  const double slope_left = ((fl + rl) - (fr + rr)) / (2.0 * cfg_.track_m);
  const Eigen::Vector3d x = Eigen::Vector3d(fwd.x(), fwd.y(), slope_fwd).normalized();
  const Eigen::Vector3d yl = Eigen::Vector3d(left.x(), left.y(), slope_left);
  const Eigen::Vector3d z = x.cross(yl).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T_local_base = Eigen::Isometry3d::Identity();
  T_local_base.linear().col(0) = x;
  T_local_base.linear().col(1) = y;
  T_local_base.linear().col(2) = z;
  T_local_base.translation() = Eigen::Vector3d(c.x(), c.y(), 0.25 * (fl + fr + rl + rr));
  return world_->T_world_local * T_local_base;
}

FrameKinematics Trajectory::kinematics(double t, const Eigen::Isometry3d& T_base_frame) const {
  const double hs = kDiffStep_s;
  const Eigen::Isometry3d Tm = pose(t - hs) * T_base_frame, T0 = pose(t) * T_base_frame,
                          Tp = pose(t + hs) * T_base_frame;
  FrameKinematics k;
  k.T_world_frame = T0;
  k.velocity_world_mps = (Tp.translation() - Tm.translation()) / (2 * hs);
  k.accel_world_mps2 = (Tp.translation() - 2 * T0.translation() + Tm.translation()) / (hs * hs);
  const Eigen::AngleAxisd d(Tm.linear().transpose() * Tp.linear());
  k.omega_frame_radps = d.axis() * d.angle() / (2 * hs);
  return k;
}

}  // namespace rslam::sim
