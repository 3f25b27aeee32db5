#include "rslam/doppler/online_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rslam::doppler {

namespace {
double priorInformation(double sigma) { return sigma > 0.0 ? 1.0 / (sigma * sigma) : 0.0; }
}  // namespace

double OnlineCalibration::scaleSigma() const {
  const double info = scale_information_ + priorInformation(options_.scale_prior_sigma);
  if (!(info > 0.0)) return 0.0;
  // k = 1/s: σ_k = σ_s / s².
  return std::sqrt(1.0 / info) / (inverse_scale_ * inverse_scale_);
}

double OnlineCalibration::mountYawSigmaRad() const {
  const double info = yaw_information_ + priorInformation(options_.mount_yaw_prior_sigma_rad);
  return info > 0.0 ? std::sqrt(1.0 / info) : std::numeric_limits<double>::infinity();
}

Eigen::Vector3d OnlineCalibration::correct(const Eigen::Vector3d& v_est_radar) const {
  return Eigen::AngleAxisd(mount_yaw_rad_, Eigen::Vector3d::UnitZ()) * v_est_radar * inverse_scale_;
}

bool OnlineCalibration::addScan(const Eigen::Vector3d& v_est_radar, const Eigen::Matrix3d& R_base_radar,
                                const Eigen::Vector3d& lever_velocity_base, double yaw_rate_radps,
                                double distance_travelled_m) {
  if (!options_.mount_yaw || frozen(distance_travelled_m) || !v_est_radar.allFinite()) return false;
  const Eigen::Vector3d v = R_base_radar * (v_est_radar * inverse_scale_);
  if (std::hypot(v.x(), v.y()) < options_.min_speed_mps) return false;
  if (options_.max_yaw_rate_radps > 0.0 && std::abs(yaw_rate_radps) > options_.max_yaw_rate_radps) return false;
  // The yaw δ that leaves the base no lateral velocity (after the lever arm), exactly: with w the
  // radar-frame velocity and c the base's lateral axis in radar coordinates, cᵀ·Rz(δ)·w = l_y is
  // |c_xy||w_xy|·cos(θ_c − θ_w − δ) = l_y − c_z·w_z; of its two solutions the one nearer zero.
  // Weighted by the slope of that lateral velocity in δ, |c_xy||w_xy| (the forward speed).
  const Eigen::Vector3d w = v_est_radar * inverse_scale_;
  const Eigen::Vector3d c = R_base_radar.transpose() * Eigen::Vector3d::UnitY();
  const double J = std::hypot(c.x(), c.y()) * std::hypot(w.x(), w.y());
  if (!(J > 1e-9)) return false;
  const double target = (lever_velocity_base.y() - c.z() * w.z()) / J;
  if (!(std::abs(target) < 1.0)) return false;
  const double base_angle = std::atan2(c.y(), c.x()) - std::atan2(w.y(), w.x());
  const double a = std::acos(target);
  const auto wrap = [](double x) { return std::atan2(std::sin(x), std::cos(x)); };
  const double d1 = wrap(base_angle - a), d2 = wrap(base_angle + a);
  const double delta = std::abs(d1) < std::abs(d2) ? d1 : d2;
  if (options_.max_yaw_residual_rad > 0.0 && yaw_observations_ >= options_.min_yaw_observations &&
      std::abs(delta - mount_yaw_rad_) > options_.max_yaw_residual_rad) {
    ++rejected_yaw_scans_;
    return false;
  }
  const double weight = J * J / (options_.lateral_sigma_mps * options_.lateral_sigma_mps);
  yaw_information_ += weight;
  yaw_moment_ += weight * delta;
  ++yaw_observations_;
  mount_yaw_rad_ = yaw_moment_ / (yaw_information_ + priorInformation(options_.mount_yaw_prior_sigma_rad));
  return true;
}

bool OnlineCalibration::addPair(const Eigen::Vector3d& unscaled_m, const Eigen::Vector3d& lever_m,
                                const Eigen::Vector3d& registered_m, double distance_travelled_m) {
  if (!options_.scale || frozen(distance_travelled_m)) return false;
  const Eigen::Vector2d a = unscaled_m.head<2>(), b = lever_m.head<2>(), t = registered_m.head<2>();
  if (!a.allFinite() || !b.allFinite() || !t.allFinite() || a.norm() < 1e-6) return false;
  // The odometry says a·s − b with s = 1/k̂ (the current estimate, or the prior's 1); a registration
  // that disagrees with it by more than max_pair_disagreement of the length is a bad registration,
  // not a scale error.
  const double s = options_.pair_gate == PairGate::prior ? 1.0 : inverse_scale_;
  const Eigen::Vector2d predicted = a * s - b;
  if ((predicted - t).norm() > options_.max_pair_disagreement * std::max(predicted.norm(), 1e-6)) {
    ++rejected_pairs_;
    return false;
  }
  const double w = 1.0 / (options_.registration_sigma_m * options_.registration_sigma_m);
  scale_information_ += w * a.squaredNorm();
  scale_moment_ += w * a.dot(t + b);
  ++scale_pairs_;
  const double prior = priorInformation(options_.scale_prior_sigma);
  inverse_scale_ = (scale_moment_ + prior * 1.0) / (scale_information_ + prior);
  return true;
}

}  // namespace rslam::doppler
