// Test plugin `test.drift_odometry`: integrates the ground-truth increments with a yaw-rate bias,
// so its trajectory drifts measurably; emits a pose per scan and keyframes. `fail_at_scan` makes
// it throw, to test how the runtime reports a failing plugin.
#include <rslam/sdk.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

namespace {
class DriftOdometry : public rslam::Odometry {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("yaw_bias_deg_per_m", 0.1, "deg/m", "Heading error added per metre travelled.");
    s.add("noise_m", 0.0, "m", "Random position noise per scan (uses the node's seed).").min(0.0);
    s.add("fail_at_scan", -1, "", "Throw while processing this scan (-1: never).").min(-1);
    s.add("nan_from_scan", -1, "", "From this scan on, emit poses with a NaN position (-1: never).").min(-1);
    return s;
  }
  void configure(const rslam::Params& p, rslam::Context& ctx) override {
    bias_rad_per_m_ = p.getAngleRad("yaw_bias_deg_per_m");
    noise_m_ = p.getDouble("noise_m");
    fail_at_ = p.getInt("fail_at_scan");
    nan_from_ = p.getInt("nan_from_scan");
    rng_.seed(ctx.seed());
    ctx_ = &ctx;
  }
  std::vector<rslam::PortSpec> inputs() const override {
    return {{"radar", rslam::DataKind::RadarCloud, "scans"}, {"ground_truth", rslam::DataKind::GroundTruth, "motion"}};
  }
  std::vector<rslam::PortSpec> outputs() const override {
    return {{"pose", rslam::DataKind::Pose, ""}, {"keyframe", rslam::DataKind::Keyframe, ""}};
  }
  void process(std::size_t port, const rslam::Message& msg, rslam::Emitter& out) override {
    if (port == 1) {
      const auto& gt = *msg.get<rslam::GroundTruthPose>();
      if (have_gt_) {
        Eigen::Isometry3d delta = last_gt_.inverse() * gt.T_world_base;
        const double d = delta.translation().norm();
        travelled_ += d;
        Eigen::Isometry3d bias = Eigen::Isometry3d::Identity();
        bias.linear() = Eigen::AngleAxisd(bias_rad_per_m_ * d, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        pose_ = pose_ * delta * bias;
        if (noise_m_ > 0) {
          std::normal_distribution<double> n(0.0, noise_m_);
          pose_.translation() += Eigen::Vector3d(n(rng_), n(rng_), 0.0);
        }
      } else {
        pose_ = gt.T_world_base;
      }
      last_gt_ = gt.T_world_base;
      have_gt_ = true;
      return;
    }
    if (scan_ == fail_at_) throw std::runtime_error("injected failure at scan " + std::to_string(scan_));
    ++scan_;
    ctx_->count("scans");
    rslam::PoseEstimate p;
    p.stamp_ns = msg.stamp_ns;
    p.T_world_base = pose_;
    if (nan_from_ >= 0 && scan_ > nan_from_) p.T_world_base.translation().setConstant(std::nan(""));
    out.emit(0, rslam::makeMessage(msg.stamp_ns, p));
    if (!have_kf_ || policy_.isNewKeyframe(last_kf_, pose_)) {
      rslam::Keyframe kf;
      kf.id = next_id_++;
      kf.stamp_ns = msg.stamp_ns;
      kf.T_world_base = pose_;
      kf.T_prev_this = have_kf_ ? last_kf_.inverse() * pose_ : Eigen::Isometry3d::Identity();
      kf.distance_travelled_m = travelled_;
      kf.cloud = msg.share<rslam::RadarCloud>();
      out.emit(1, rslam::makeMessage(msg.stamp_ns, kf));
      last_kf_ = pose_;
      have_kf_ = true;
    }
  }

 private:
  double bias_rad_per_m_ = 0, noise_m_ = 0, travelled_ = 0;
  int fail_at_ = -1, nan_from_ = -1, scan_ = 0;
  std::int64_t next_id_ = 0;
  bool have_gt_ = false, have_kf_ = false;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity(), last_gt_ = Eigen::Isometry3d::Identity(),
                    last_kf_ = Eigen::Isometry3d::Identity();
  rslam::KeyframePolicy policy_;
  std::mt19937_64 rng_;
  rslam::Context* ctx_ = nullptr;
};
}  // namespace

RSLAM_PLUGIN(DriftOdometry, "test.drift_odometry", "1.0.0",
             "Test odometry: ground-truth increments with a heading bias")
