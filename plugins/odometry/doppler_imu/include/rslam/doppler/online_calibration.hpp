// Online calibration of the Doppler+IMU odometry (issue #16): the radar's Doppler velocity scale
// and its mounting yaw, estimated while running from what the odometry already has.
//
// The model. A radar whose Doppler reads (1 + e) times the true radial speed, mounted δ about its
// z axis off the configured mount, reports the ego-velocity v_est = (1 + e)·Rz(δ)ᵀ·v in the
// configured radar frame (v the true one there). The odometry corrects it as
// v = Rz(δ̂)·v_est / k̂ (k̂ = 1 + ê) before rotating it into the base frame.
//
// - Mounting yaw from the non-holonomic constraint: a wheeled or tracked vehicle's base does not
//   slip sideways, so the lateral base velocity (after the lever arm) is zero; a mounting yaw
//   error turns a part of the forward speed into it. Each scan moving faster than min_speed_mps
//   and turning slower than max_yaw_rate (slip, lever-arm errors) gives one observation of δ
//   (the yaw that makes its lateral velocity zero, weighted by its forward speed squared). Wrong for hand-held or
//   slipping platforms: then leave it off.
// - Scale from scan registration: Doppler cannot see its own scale, metric displacement can. The
//   surface points of keyframes pair_distance_m apart are registered; a registration that
//   converged and constrains both horizontal translations gives one observation of 1/k̂ (the
//   Doppler-integrated displacement, without its scale, against the registered one). A pair is
//   kept when its registered translation agrees with a predicted one within max_pair_disagreement
//   of its length (PairGate): `estimate` predicts with the current estimate — a wrong early pair
//   then moves the gate, and the right pairs fall outside it (a lock-in: the simulated mine, seed
//   290, 1.080 for a true 1.005, though its pairs peaked at 1.00-1.01); `prior` predicts with the
//   prior's scale 1, so no order of pairs can move the gate, at the price of truncating the pairs'
//   spread asymmetrically when the true scale is not 1 (a bias of a fraction of the error).
// Both are weighted least squares with a Gaussian prior at the configured values (δ = 0,
// k = 1; the yaw's only when its sigma is > 0, the node's default is none): a state without
// excitation stays at the configured value, its sigma then the prior's (infinite without one). The uncertainties are
// the formal ones of that least squares (observations taken as independent), so they are optimistic; docs/results.md
// measures the estimates against the simulator's true values.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

namespace rslam::doppler {

enum class PairGate { estimate, prior };

struct CalibrationOptions {
  bool mount_yaw = false;                  // estimate δ (non-holonomic constraint)
  bool scale = false;                      // estimate k (scan registration)
  double mount_yaw_prior_sigma_rad = 0.0;  // 0: no prior (the node's parameter is in degrees)
  double scale_prior_sigma = 0.02;
  double lateral_sigma_mps = 0.05;  // one scan's lateral base velocity: noise and slip
  double min_speed_mps = 1.0;
  double max_yaw_rate_radps = 0.0;  // set by the node's parameter
  // > 0: after min_yaw_observations, a scan whose yaw differs from the estimate by more than this
  // is an outlier (a RANSAC velocity caught by a mover, a slipping turn), not used.
  double max_yaw_residual_rad = 0.0;
  std::size_t min_yaw_observations = 50;
  double registration_sigma_m = 0.05;   // one registration's horizontal translation error
  double pair_distance_m = 10.0;        // scale pairs: keyframes this far apart along the path
  double max_pair_disagreement = 0.05;  // reject a pair whose registered length differs more (relative)
  // > 0: a pair is used only when its registration's translation information along the pair's own
  // displacement is at least this fraction of the largest (a tunnel registration that calls every
  // translation observable may still hold little along the axis, where it slides).
  double min_along_motion_fraction = 0.0;
  double freeze_after_m = 0.0;              // > 0: stop estimating after this distance travelled
  PairGate pair_gate = PairGate::estimate;  // about what max_pair_disagreement is measured
};

class OnlineCalibration {
 public:
  OnlineCalibration() = default;
  explicit OnlineCalibration(const CalibrationOptions& options) : options_(options) {}

  double scale() const { return 1.0 / inverse_scale_; }  // k̂ = 1 + ê
  double scaleSigma() const;                             // of k̂ (first order from that of 1/k̂)
  double mountYawRad() const { return mount_yaw_rad_; }  // δ̂
  double mountYawSigmaRad() const;                       // +inf before any information
  std::size_t yawObservations() const { return yaw_observations_; }
  std::size_t rejectedYawScans() const { return rejected_yaw_scans_; }
  std::size_t scalePairs() const { return scale_pairs_; }
  std::size_t rejectedScalePairs() const { return rejected_pairs_; }
  bool frozen(double distance_travelled_m) const {
    return options_.freeze_after_m > 0.0 && distance_travelled_m > options_.freeze_after_m;
  }

  // The corrected radar-frame ego-velocity: Rz(δ̂)·v_est / k̂.
  Eigen::Vector3d correct(const Eigen::Vector3d& v_est_radar) const;

  // One scan: the estimated radar velocity (uncorrected, radar frame), the radar's rotation into
  // the base frame, the lever-arm velocity ω × t_base_radar (base frame; zero if not compensated)
  // and the base yaw rate. Returns whether it was used.
  bool addScan(const Eigen::Vector3d& v_est_radar, const Eigen::Matrix3d& R_base_radar,
               const Eigen::Vector3d& lever_velocity_base, double yaw_rate_radps, double distance_travelled_m);

  // One registered keyframe pair, both in the older keyframe's base frame: the displacement the
  // Doppler integrated with δ̂ applied but without 1/k̂ (`unscaled`), the part that 1/k̂ does not
  // scale (the lever arm's, `lever`), and the registered translation. Horizontal components only
  // (a 3-DoF registration keeps z at the guess). Returns whether it was used.
  bool addPair(const Eigen::Vector3d& unscaled_m, const Eigen::Vector3d& lever_m, const Eigen::Vector3d& registered_m,
               double distance_travelled_m);

 private:
  CalibrationOptions options_;
  double mount_yaw_rad_ = 0.0;
  double yaw_information_ = 0.0;  // Σ J²/σ² (without the prior)
  double yaw_moment_ = 0.0;       // Σ J²/σ² · δᵢ
  std::size_t yaw_observations_ = 0, rejected_yaw_scans_ = 0;
  double inverse_scale_ = 1.0;
  double scale_information_ = 0.0;  // Σ |a|²/σ² of 1/k
  double scale_moment_ = 0.0;       // Σ a·(t + b)/σ²
  std::size_t scale_pairs_ = 0, rejected_pairs_ = 0;
};

}  // namespace rslam::doppler
