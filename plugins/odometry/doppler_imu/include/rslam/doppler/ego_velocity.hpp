// Linear ego-velocity of a 4D radar from the Doppler velocities of one scan (Kubelka et al. 2024,
// REVE). For a static point with unit direction d_i (sensor frame) the radial velocity is
// v_r,i = -d_i · v_s, so three non-coplanar static points determine v_s; RANSAC separates the
// static world (inliers) from moving objects, multipath ghosts and noise.
#pragma once
#include <rslam/geometry.hpp>
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "rslam/types.hpp"

namespace rslam::doppler {

enum class EgoVelocityStatus {
  Ok,            // RANSAC consensus, least-squares refit on the inliers
  TooFewPoints,  // fewer than 3 points survived the pre-filters
  NoConsensus,   // no model explains enough points (or the geometry is degenerate)
  ZeroVelocity,  // median |v_r| below the zero-velocity threshold: standing still
};
const char* toString(EgoVelocityStatus status);

struct EgoVelocityOptions {
  // +1 when the cloud follows the SDK convention (positive = moving away), -1 for sensors that
  // report approaching points as positive.
  int doppler_sign = 1;
  // Pre-filters (sensor frame). Azimuth is measured from the boresight, which lies at
  // boresight_azimuth_rad in the cloud's x-y plane (0: x forward; pi/2 for a y-forward sensor).
  double min_power_db = 10.0;
  double max_azimuth_rad = degToRad(56.5);
  double max_elevation_rad = degToRad(22.5);
  double boresight_azimuth_rad = 0.0;
  double min_range_m = 1.0;
  double max_range_m = 400.0;
  // RANSAC. The outlier prior fixes the minimum iteration count; the inlier ratio of the best
  // model found so far raises it adaptively (up to max_iterations) until success_probability.
  double inlier_threshold_mps = 0.5;
  double outlier_probability = 0.05;
  double success_probability = 0.995;
  int max_iterations = 100;
  // A consensus must hold at least this many points and this fraction of the valid points;
  // anything less is as likely a moving object as the static world.
  int min_inliers = 5;
  double min_inlier_fraction = 0.2;
  double zero_velocity_threshold_mps = 0.05;
  // Floor of the residual standard deviation: exact (synthetic or quantised) Doppler would give
  // a zero covariance, i.e. infinite information downstream.
  double min_sigma_mps = 0.01;
  std::uint64_t seed = 0;
};

// Throws std::invalid_argument naming the first option outside its valid range.
void validate(const EgoVelocityOptions& options);

// Variance reported for velocity components that the scan could not determine.
constexpr double kUnknownVariance = 1e6;

struct EgoVelocityResult {
  EgoVelocityStatus status = EgoVelocityStatus::TooFewPoints;
  // Sensor velocity relative to the static world, in the sensor frame; zero unless ok().
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  // σ²(AᵀA)⁻¹ when ok(); a large diagonal (kUnknownVariance) otherwise.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * kUnknownVariance;
  // Indices into the input cloud of the static points (empty unless ok()), ascending.
  std::vector<std::uint32_t> inliers;
  std::size_t valid_points = 0;  // points that passed the pre-filters
  int iterations = 0;            // RANSAC hypotheses drawn
  double sigma_mps = 0.0;        // residual standard deviation of the inliers (after the floor)

  // Motion prior (estimate with a prior only): the unconstrained consensus lay outside the
  // prior's gate and the best consensus inside it was used instead; or none inside was
  // acceptable and the unconstrained one was kept.
  bool prior_overrode_consensus = false;
  bool prior_gate_empty = false;
  // Velocity constraint (estimate with a constraint only): RANSAC hypotheses that violated it were
  // not counted (their number), and the refined consensus violated it (then NoConsensus).
  int constraint_skipped_hypotheses = 0;
  bool constraint_violated = false;

  bool ok() const { return status == EgoVelocityStatus::Ok || status == EgoVelocityStatus::ZeroVelocity; }
};

// A predicted sensor velocity (sensor frame), e.g. the previous scan's estimate propagated with
// a bounded acceleration. When RANSAC's refined winner lies farther than gate_mps from the
// prediction, the inliers of the prediction itself are refined the same way, and that consensus
// is used if it is acceptable (min_inliers, min_inlier_fraction) and stays inside the gate: a
// close, slowly moving object (a person walking just ahead) can rally as many points as the
// static world behind it, and the velocity such a consensus implies (a jump of ~1 m/s within one
// scan period) is physically impossible for the platform. Otherwise the prediction is assumed
// stale and the unconstrained consensus is kept.
struct VelocityPrior {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  double gate_mps = 0.5;
};

// A platform that moves along one axis of its own (a wheeled vehicle: no sideways or vertical
// velocity beyond slip), seen from a sensor mounted on it: the sensor's velocity is
// axis * u + offset_mps for some speed u, up to max_off_axis_mps. Two consensus sets of very
// different velocities can each hold most points of a scan (the inlier band is wide, and in a
// tunnel many rays are nearly perpendicular to the difference); the one that asks the vehicle to
// slide sideways is not the static world. Sensor frame throughout.
struct VelocityConstraint {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();       // the platform's forward axis, unit
  Eigen::Vector3d offset_mps = Eigen::Vector3d::Zero();  // the lever arm's velocity, ω × t, in the sensor frame
  double max_off_axis_mps = 0.3;
  bool allows(const Eigen::Vector3d& velocity_mps) const {
    const Eigen::Vector3d w = velocity_mps - offset_mps;
    return (w - w.dot(axis) * axis).norm() <= max_off_axis_mps;
  }
};

// Hypotheses needed so that, with probability success_probability, at least one minimal sample
// of sample_size points is outlier-free when a fraction inlier_fraction of the points are inliers.
// Clamped to [1, max_iterations].
int ransacIterations(double inlier_fraction, double success_probability, int sample_size, int max_iterations);

// The estimator with its scratch buffers kept between scans: at 10 000 points per scan the
// allocations of a fresh call cost as much as the RANSAC itself. Not thread-safe (the buffers
// are shared by calls): one estimator per thread.
class EgoVelocityEstimator {
 public:
  explicit EgoVelocityEstimator(const EgoVelocityOptions& options = {});  // validates
  ~EgoVelocityEstimator();
  EgoVelocityEstimator(EgoVelocityEstimator&&) noexcept;
  EgoVelocityEstimator& operator=(EgoVelocityEstimator&&) noexcept;

  const EgoVelocityOptions& options() const { return options_; }
  // Deterministic: the same cloud and seed give the same result. Throws std::invalid_argument for
  // a cloud whose doppler/power arrays do not match its points; every other input (NaN points,
  // empty clouds, degenerate geometry) yields a status, never NaN.
  EgoVelocityResult estimate(const RadarCloud& cloud, std::uint64_t seed) const {
    return estimate(cloud, seed, nullptr);
  }
  // With a motion prior (nullptr: none). The zero-velocity test does not use it.
  EgoVelocityResult estimate(const RadarCloud& cloud, std::uint64_t seed, const VelocityPrior* prior) const {
    return estimate(cloud, seed, prior, nullptr);
  }
  // ... and a velocity constraint (nullptr: none): only velocities it allows can win RANSAC or be
  // taken from the prior; a refined consensus it does not allow is no consensus.
  EgoVelocityResult estimate(const RadarCloud& cloud, std::uint64_t seed, const VelocityPrior* prior,
                             const VelocityConstraint* constraint) const;
  EgoVelocityResult estimate(const RadarCloud& cloud) const { return estimate(cloud, options_.seed); }

 private:
  struct Workspace;
  EgoVelocityOptions options_;
  std::unique_ptr<Workspace> work_;  // mutable scratch, not state: results depend on inputs only
};

// One-shot convenience: EgoVelocityEstimator(options).estimate(cloud, options.seed).
EgoVelocityResult estimateEgoVelocity(const RadarCloud& cloud, const EgoVelocityOptions& options);

}  // namespace rslam::doppler
