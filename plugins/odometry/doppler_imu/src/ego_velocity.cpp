#include "rslam/doppler/ego_velocity.hpp"
#include <rslam/geometry.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace rslam::doppler {

const char* toString(EgoVelocityStatus status) {
  switch (status) {
    case EgoVelocityStatus::Ok:
      return "ok";
    case EgoVelocityStatus::TooFewPoints:
      return "too_few_points";
    case EgoVelocityStatus::NoConsensus:
      return "no_consensus";
    case EgoVelocityStatus::ZeroVelocity:
      return "zero_velocity";
  }
  return "?";
}

namespace {

constexpr int kSampleSize = 3;

void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("EgoVelocityOptions: " + what);
}

// The pre-filtered scan as a structure of float arrays: the inlier count over all points is the
// hot loop (≈ iterations × points), and contiguous floats let the compiler vectorise it.
struct Rays {
  std::vector<float> dx, dy, dz;     // unit direction from the sensor
  std::vector<float> vr_mps;         // radial velocity in the SDK convention (positive away)
  std::vector<std::uint32_t> index;  // into the input cloud

  std::size_t size() const { return index.size(); }
  void clear() {
    dx.clear();
    dy.clear();
    dz.clear();
    vr_mps.clear();
    index.clear();
  }
  void reserve(std::size_t n) {
    dx.reserve(n);
    dy.reserve(n);
    dz.reserve(n);
    vr_mps.reserve(n);
    index.reserve(n);
  }
  Eigen::Vector3d direction(std::size_t i) const { return {dx[i], dy[i], dz[i]}; }
};

void prefilter(const RadarCloud& cloud, const EgoVelocityOptions& o, Rays& rays) {
  rays.clear();
  rays.reserve(cloud.size());
  // Angles are compared through their cosine/sine so that the loop needs one sqrt per point and
  // no atan2; valid for azimuth limits in [0, π] and elevation limits in [0, π/2].
  const double cos_max_azimuth = std::cos(o.max_azimuth_rad);
  const double sin_max_elevation = std::sin(o.max_elevation_rad);
  const double cb = std::cos(o.boresight_azimuth_rad);
  const double sb = std::sin(o.boresight_azimuth_rad);
  const double sign = static_cast<double>(o.doppler_sign);
  // A zero range has no direction, whatever min_range_m says.
  const double min_range_m = std::max(o.min_range_m, 1e-6);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.xyz_m[i].cast<double>();
    const double vr = static_cast<double>(cloud.doppler_mps[i]);
    const double power = static_cast<double>(cloud.power_db[i]);
    if (!p.allFinite() || !std::isfinite(vr)) continue;
    if (!(power >= o.min_power_db)) continue;  // also rejects a NaN power
    const double range_m = p.norm();
    if (range_m < min_range_m || range_m > o.max_range_m) continue;
    const double along = cb * p.x() + sb * p.y();  // component along the boresight
    const double across = -sb * p.x() + cb * p.y();
    const double horizontal = std::sqrt(along * along + across * across);  // hypot is 10× slower
    if (along < cos_max_azimuth * horizontal) continue;
    if (std::abs(p.z()) > sin_max_elevation * range_m) continue;
    const Eigen::Vector3d d = p / range_m;
    rays.dx.push_back(static_cast<float>(d.x()));
    rays.dy.push_back(static_cast<float>(d.y()));
    rays.dz.push_back(static_cast<float>(d.z()));
    rays.vr_mps.push_back(static_cast<float>(sign * vr));
    rays.index.push_back(static_cast<std::uint32_t>(i));
  }
}

// Residual of ray i under model v: measured minus predicted radial velocity, v_r + d·v.
std::size_t countInliers(const Rays& rays, const Eigen::Vector3d& v, float threshold) {
  const float vx = static_cast<float>(v.x()), vy = static_cast<float>(v.y()), vz = static_cast<float>(v.z());
  const float* dx = rays.dx.data();
  const float* dy = rays.dy.data();
  const float* dz = rays.dz.data();
  const float* vr = rays.vr_mps.data();
  const std::size_t n = rays.size();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float r = vr[i] + dx[i] * vx + dy[i] * vy + dz[i] * vz;
    count += (std::abs(r) < threshold) ? 1u : 0u;
  }
  return count;
}

void collectInliers(const Rays& rays, const Eigen::Vector3d& v, double threshold, std::vector<std::uint32_t>& ray_ids) {
  ray_ids.clear();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const double r = rays.vr_mps[i] + rays.direction(i).dot(v);
    if (std::abs(r) < threshold) ray_ids.push_back(static_cast<std::uint32_t>(i));
  }
}

struct Fit {
  bool valid = false;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  // AᵀA
};

// Least squares of A v = b with rows A_i = -d_iᵀ, b_i = v_r,i. Invalid when the directions do not
// span 3D well enough for every velocity component to be determined.
Fit leastSquares(const Rays& rays, const std::vector<std::uint32_t>& ray_ids) {
  Fit fit;
  if (ray_ids.size() < static_cast<std::size_t>(kSampleSize)) return fit;
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (auto i : ray_ids) {
    const Eigen::Vector3d d = rays.direction(i);
    AtA.noalias() += d * d.transpose();
    Atb -= d * static_cast<double>(rays.vr_mps[i]);
  }
  // The smallest eigenvalue of AᵀA/n is the mean squared extent of the directions along the
  // worst-determined axis; a ±22.5° elevation field of view gives ≈ 0.05, a planar scan 0.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(AtA);
  if (eig.info() != Eigen::Success || eig.eigenvalues()(0) < 1e-4 * static_cast<double>(ray_ids.size())) return fit;
  fit.velocity_mps =
      eig.eigenvectors() * (eig.eigenvalues().cwiseInverse().asDiagonal() * (eig.eigenvectors().transpose() * Atb));
  fit.information = AtA;
  fit.valid = fit.velocity_mps.allFinite();
  return fit;
}

double sumSquaredResiduals(const Rays& rays, const std::vector<std::uint32_t>& ray_ids, const Eigen::Vector3d& v) {
  double sum = 0.0;
  for (auto i : ray_ids) {
    const double r = rays.vr_mps[i] + rays.direction(i).dot(v);
    sum += r * r;
  }
  return sum;
}

// σ²(AᵀA)⁻¹ with σ² from the residuals (n − 3 degrees of freedom), floored at min_sigma_mps.
void fillCovariance(const Rays& rays, const std::vector<std::uint32_t>& ray_ids, const Fit& fit,
                    const EgoVelocityOptions& o, EgoVelocityResult& result) {
  const double dof = std::max<double>(static_cast<double>(ray_ids.size()) - kSampleSize, 1.0);
  const double sigma2 =
      std::max(sumSquaredResiduals(rays, ray_ids, fit.velocity_mps) / dof, o.min_sigma_mps * o.min_sigma_mps);
  result.sigma_mps = std::sqrt(sigma2);
  result.covariance = sigma2 * fit.information.inverse();
  if (!result.covariance.allFinite()) result.covariance = Eigen::Matrix3d::Identity() * kUnknownVariance;
}

std::vector<std::uint32_t> toCloudIndices(const Rays& rays, const std::vector<std::uint32_t>& ray_ids) {
  std::vector<std::uint32_t> out;
  out.reserve(ray_ids.size());
  for (auto i : ray_ids) out.push_back(rays.index[i]);
  return out;
}

// Standing still: most points (the static world) show no radial velocity. Checked before
// RANSAC because a zero-velocity model makes every hypothesis fit the noise equally well.
bool standingStill(const Rays& rays, const EgoVelocityOptions& o, std::vector<float>& abs_vr,
                   std::vector<std::uint32_t>& all, EgoVelocityResult& result) {
  const std::size_t n = rays.size();
  abs_vr.resize(n);
  for (std::size_t i = 0; i < n; ++i) abs_vr[i] = std::abs(rays.vr_mps[i]);
  auto mid = abs_vr.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(abs_vr.begin(), mid, abs_vr.end());
  if (!(static_cast<double>(*mid) < o.zero_velocity_threshold_mps)) return false;
  all.resize(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<std::uint32_t>(i);
  result.status = EgoVelocityStatus::ZeroVelocity;
  result.velocity_mps.setZero();
  result.inliers = toCloudIndices(rays, all);
  Fit zero = leastSquares(rays, all);
  zero.velocity_mps.setZero();
  if (zero.valid)
    fillCovariance(rays, all, zero, o, result);
  else
    result.sigma_mps = o.min_sigma_mps;
  return true;
}

struct Consensus {
  std::size_t count = 0;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  int iterations = 0;
};

// Adaptive RANSAC over minimal samples of three rays, at least the iterations the prior outlier
// fraction asks for.
// With a constraint, a hypothesis it does not allow is drawn but not counted: the winner is the
// best consensus among the velocities the platform can have.
Consensus ransac(const Rays& rays, const EgoVelocityOptions& o, std::uint64_t seed,
                 const VelocityConstraint* constraint, int& skipped) {
  const std::size_t n = rays.size();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  const float threshold = static_cast<float>(o.inlier_threshold_mps);
  const int min_iterations =
      ransacIterations(1.0 - o.outlier_probability, o.success_probability, kSampleSize, o.max_iterations);
  int required = o.max_iterations;
  Consensus best;
  int k = 0;
  while (k < required) {
    ++k;
    const std::size_t a = pick(rng);
    std::size_t b = pick(rng);
    while (b == a) b = pick(rng);
    std::size_t c = pick(rng);
    while (c == a || c == b) c = pick(rng);
    Eigen::Matrix3d D;
    D.row(0) = rays.direction(a).transpose();
    D.row(1) = rays.direction(b).transpose();
    D.row(2) = rays.direction(c).transpose();
    // Nearly coplanar directions leave one velocity component to the noise: skip the sample (it
    // still counts as an iteration so that a degenerate scan terminates).
    if (std::abs(D.determinant()) < 1e-3) continue;
    const Eigen::Vector3d b_vec(rays.vr_mps[a], rays.vr_mps[b], rays.vr_mps[c]);
    const Eigen::Vector3d v = (-D).inverse() * b_vec;
    if (!v.allFinite()) continue;
    if (constraint && !constraint->allows(v)) {
      ++skipped;
      continue;
    }
    const std::size_t count = countInliers(rays, v, threshold);
    if (count > best.count) {
      best.count = count;
      best.velocity_mps = v;
      const double fraction = static_cast<double>(count) / static_cast<double>(n);
      required =
          std::max(min_iterations, ransacIterations(fraction, o.success_probability, kSampleSize, o.max_iterations));
    }
  }
  best.iterations = k;
  return best;
}

bool enoughInliers(const EgoVelocityOptions& o, std::size_t n, std::size_t count) {
  return count >= static_cast<std::size_t>(o.min_inliers) &&
         static_cast<double>(count) >= o.min_inlier_fraction * static_cast<double>(n);
}

// Refit on the consensus set, then re-select the inliers under the refined model once: the
// minimal-sample model is noisy, so points near the threshold move in or out.
Fit refine(const Rays& rays, const EgoVelocityOptions& o, const Eigen::Vector3d& v0, std::vector<std::uint32_t>& ids,
           std::vector<std::uint32_t>& scratch) {
  const std::size_t n = rays.size();
  collectInliers(rays, v0, o.inlier_threshold_mps, ids);
  Fit fit = leastSquares(rays, ids);
  if (fit.valid) {
    collectInliers(rays, fit.velocity_mps, o.inlier_threshold_mps, scratch);
    if (scratch != ids && enoughInliers(o, n, scratch.size())) {
      Fit refit = leastSquares(rays, scratch);
      if (refit.valid) {
        ids.swap(scratch);
        fit = refit;
      }
    }
  }
  if (!enoughInliers(o, n, ids.size())) fit.valid = false;
  return fit;
}

bool inGate(const Fit& f, const VelocityPrior& prior) {
  return f.valid && (f.velocity_mps - prior.velocity_mps).norm() <= prior.gate_mps;
}

// When the consensus contradicts the motion prior (or there is none): the static world seen
// from the predicted velocity, refined like a RANSAC winner, if it is an acceptable consensus
// that stays inside the gate.
void preferPrior(const Rays& rays, const EgoVelocityOptions& o, const VelocityPrior& prior, Fit& fit,
                 std::vector<std::uint32_t>& ray_ids, std::vector<std::uint32_t>& prior_ids,
                 std::vector<std::uint32_t>& scratch, const VelocityConstraint* constraint, EgoVelocityResult& result) {
  if (inGate(fit, prior)) return;
  Fit prior_fit = refine(rays, o, prior.velocity_mps, prior_ids, scratch);
  if (inGate(prior_fit, prior) && (!constraint || constraint->allows(prior_fit.velocity_mps))) {
    fit = prior_fit;
    ray_ids.swap(prior_ids);
    result.prior_overrode_consensus = true;
  } else {
    result.prior_gate_empty = true;
  }
}

}  // namespace

void validate(const EgoVelocityOptions& o) {
  require(o.doppler_sign == 1 || o.doppler_sign == -1, "doppler_sign must be +1 or -1");
  require(o.max_azimuth_rad >= 0.0 && o.max_azimuth_rad <= kPi, "max_azimuth must be in [0, 180] deg");
  require(o.max_elevation_rad >= 0.0 && o.max_elevation_rad <= kPi / 2, "max_elevation must be in [0, 90] deg");
  require(std::isfinite(o.boresight_azimuth_rad), "boresight_azimuth must be finite");
  require(o.min_range_m >= 0.0 && o.max_range_m > o.min_range_m, "need 0 <= min_range_m < max_range_m");
  require(o.inlier_threshold_mps > 0.0, "inlier_threshold_mps must be positive");
  require(o.outlier_probability >= 0.0 && o.outlier_probability < 1.0, "outlier_probability must be in [0, 1)");
  require(o.success_probability > 0.0 && o.success_probability < 1.0, "success_probability must be in (0, 1)");
  require(o.max_iterations >= 1, "max_iterations must be >= 1");
  require(o.min_inliers >= kSampleSize, "min_inliers must be >= 3");
  require(o.min_inlier_fraction >= 0.0 && o.min_inlier_fraction <= 1.0, "min_inlier_fraction must be in [0, 1]");
  require(o.zero_velocity_threshold_mps >= 0.0, "zero_velocity_threshold_mps must be >= 0");
  require(o.min_sigma_mps > 0.0, "min_sigma_mps must be positive");
}

int ransacIterations(double inlier_fraction, double success_probability, int sample_size, int max_iterations) {
  const double all_inliers = std::pow(std::clamp(inlier_fraction, 0.0, 1.0), sample_size);
  if (all_inliers >= 1.0) return 1;
  if (all_inliers <= 0.0) return max_iterations;
  const double n = std::ceil(std::log(1.0 - success_probability) / std::log(1.0 - all_inliers));
  if (!std::isfinite(n) || n >= static_cast<double>(max_iterations)) return max_iterations;
  return std::max(1, static_cast<int>(n));
}

struct EgoVelocityEstimator::Workspace {
  Rays rays;
  std::vector<float> abs_vr;
  std::vector<std::uint32_t> ray_ids, refined, prior_ids;
};

EgoVelocityEstimator::EgoVelocityEstimator(const EgoVelocityOptions& options)
    : options_(options), work_(std::make_unique<Workspace>()) {
  validate(options_);
}
EgoVelocityEstimator::~EgoVelocityEstimator() = default;
EgoVelocityEstimator::EgoVelocityEstimator(EgoVelocityEstimator&&) noexcept = default;
EgoVelocityEstimator& EgoVelocityEstimator::operator=(EgoVelocityEstimator&&) noexcept = default;

EgoVelocityResult estimateEgoVelocity(const RadarCloud& cloud, const EgoVelocityOptions& options) {
  return EgoVelocityEstimator(options).estimate(cloud, options.seed);
}

EgoVelocityResult EgoVelocityEstimator::estimate(const RadarCloud& cloud, std::uint64_t seed,
                                                 const VelocityPrior* prior,
                                                 const VelocityConstraint* constraint) const {
  if (prior && !(prior->velocity_mps.allFinite() && prior->gate_mps > 0.0)) prior = nullptr;
  const EgoVelocityOptions& o = options_;
  if (cloud.doppler_mps.size() != cloud.size() || cloud.power_db.size() != cloud.size())
    throw std::invalid_argument("estimateEgoVelocity: doppler_mps/power_db length differs from xyz_m");

  EgoVelocityResult result;
  Workspace& w = *work_;
  prefilter(cloud, o, w.rays);
  const Rays& rays = w.rays;
  const std::size_t n = rays.size();
  result.valid_points = n;
  if (n < static_cast<std::size_t>(kSampleSize)) {
    result.status = EgoVelocityStatus::TooFewPoints;
    return result;
  }

  if (standingStill(rays, o, w.abs_vr, w.ray_ids, result)) return result;

  const Consensus best = ransac(rays, o, seed, constraint, result.constraint_skipped_hypotheses);
  result.iterations = best.iterations;
  std::vector<std::uint32_t>& ray_ids = w.ray_ids;
  Fit fit;
  if (enoughInliers(o, n, best.count)) fit = refine(rays, o, best.velocity_mps, ray_ids, w.refined);
  if (prior) preferPrior(rays, o, *prior, fit, ray_ids, w.prior_ids, w.refined, constraint, result);
  // The refit moves off the winning hypothesis; if it leaves what the platform can do, the
  // consensus mixes the static world with something else.
  if (fit.valid && constraint && !constraint->allows(fit.velocity_mps)) {
    fit.valid = false;
    result.constraint_violated = true;
  }
  if (!fit.valid) {
    result.status = EgoVelocityStatus::NoConsensus;
    return result;
  }
  result.status = EgoVelocityStatus::Ok;
  result.velocity_mps = fit.velocity_mps;
  fillCovariance(rays, ray_ids, fit, o, result);
  result.inliers = toCloudIndices(rays, ray_ids);
  return result;
}

}  // namespace rslam::doppler
