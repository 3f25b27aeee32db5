// optimizer.ceres_pose_graph: keyframes + loop constraints → optimised keyframe poses.
// Odometry edges chain consecutive keyframes (T_prev_this); loop edges come from the loop node.
// batch: one optimisation at the end (TBV offline). incremental: re-optimise when a loop arrived
// and at least `incremental_period_s` of data time passed, so the online estimate improves.
#include <rslam/sdk.hpp>

#include <sstream>

#include "rslam/pose_graph/ceres_pose_graph.hpp"

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

class CeresPoseGraph : public rslam::Optimizer {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("dof", "se3", "", "se3: 6-DoF poses (4D radar); se2: x, y, yaw (spinning radar).").choices({"se3", "se2"});
    s.add("mode", "batch", "", "batch: optimise once at the end; incremental: also while running.")
        .choices({"batch", "incremental"});
    s.add("incremental_period_s", 1.0, "s", "Least data time between two online optimisations.").min(0.0);
    s.add("odometry_information", std::vector<double>{100, 100, 100, 1000, 1000, 1000}, "",
          "Diagonal information of odometry edges over [x y z, rot_x rot_y rot_z] (TBV's 2D radar used "
          "[100, 100, 1, 1, 1, 1000]).")
        .min(1e-12);
    s.add("odometry_information_from_keyframes", false, "",
          "Use the inverse of each keyframe's odometry covariance instead of odometry_information.");
    s.add("loop_information_scale", 2e-6, "",
          "Loop edge information = odometry (or measured) information × this (TBV's published 1/500000 down-weights "
          "loops).")
        .min(0.0);
    s.add("loop_information", "scaled_odometry", "",
          "scaled_odometry: odometry information x loop_information_scale (TBV); measured: the information the "
          "loop's registration measured (none along its unobservable directions) x loop_information_scale.")
        .choices({"scaled_odometry", "measured"});
    s.add("loop_loss", "cauchy", "", "Robust loss on loop edges.").choices({"cauchy", "huber", "none"});
    s.add("loop_loss_scale", 0.1, "", "Scale of the robust loss on the whitened loop residual.").min(1e-9);
    s.add("max_iterations", 200, "", "Ceres iterations per optimisation.").range(1, 100000);
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context& ctx) override {
    ctx_ = &ctx;
    options_.planar = p.getString("dof") == "se2";
    options_.loop_loss = p.getString("loop_loss");
    options_.loop_loss_scale = p.getDouble("loop_loss_scale");
    options_.max_iterations = p.getInt("max_iterations");
    incremental_ = p.getString("mode") == "incremental";
    period_ns_ = rslam::secondsToNs(p.getDouble("incremental_period_s"));
    const auto diag = p.get<std::vector<double>>("odometry_information");
    if (diag.size() != 6)
      throw std::invalid_argument("odometry_information needs 6 values [x y z rot_x rot_y rot_z], got " +
                                  std::to_string(diag.size()));
    odom_info_ = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(diag.data()).asDiagonal();
    from_keyframes_ = p.getBool("odometry_information_from_keyframes");
    loop_scale_ = p.getDouble("loop_information_scale");
    measured_loop_information_ = p.getString("loop_information") == "measured";
  }

  std::vector<rslam::PortSpec> inputs() const override {
    return {
        {"keyframe", rslam::DataKind::Keyframe, "odometry keyframes, in order"},
        {"loop", rslam::DataKind::Loop, "verified loop constraints (from one or several loop detectors)", true, true}};
  }
  std::vector<rslam::PortSpec> outputs() const override {
    return {{"pose", rslam::DataKind::Pose, "optimised keyframe poses (world <- base)"}};
  }

  void process(std::size_t port, const rslam::Message& msg, rslam::Emitter& out) override {
    if (port == 0)
      addKeyframe(*msg.get<rslam::Keyframe>(), out);
    else
      addLoop(*msg.get<rslam::LoopConstraint>());
    if (incremental_ && pending_loops_ && msg.stamp_ns - last_optimised_ns_ >= period_ns_) {
      solve();
      last_optimised_ns_ = msg.stamp_ns;
    }
  }

  void finish(rslam::Emitter& out) override {
    solve();
    for (const auto& n : graph_.nodes) {
      rslam::PoseEstimate e;
      e.stamp_ns = n.stamp_ns;
      e.T_world_base = n.T_world_node;
      out.emit(0, rslam::makeMessage(n.stamp_ns, e));
    }
  }

 private:
  void addKeyframe(const rslam::Keyframe& kf, rslam::Emitter& out) {
    rslam::PoseGraphNode node{kf.id, kf.stamp_ns, kf.T_world_base};
    if (!graph_.nodes.empty()) {
      const auto& prev = graph_.nodes.back();
      // Chain from the (possibly optimised) previous node, so online estimates stay consistent.
      node.T_world_node = prev.T_world_node * kf.T_prev_this;
      rslam::PoseGraphEdge e;
      e.kind = rslam::PoseGraphEdge::Kind::Odometry;
      e.from_id = prev.id;
      e.to_id = kf.id;
      e.T_from_to = kf.T_prev_this;
      e.information = odomInformation(kf);
      graph_.edges.push_back(e);
    }
    graph_.nodes.push_back(node);
    if (incremental_) {
      rslam::PoseEstimate est;
      est.stamp_ns = kf.stamp_ns;
      est.T_world_base = node.T_world_node;
      out.emit(0, rslam::makeMessage(kf.stamp_ns, est));
    }
  }

  Mat6 odomInformation(const rslam::Keyframe& kf) const {
    if (!from_keyframes_) return odom_info_;
    Eigen::LDLT<Mat6> ldlt(kf.covariance_prev_this);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
      ctx_->count("keyframes_with_unusable_covariance");
      return odom_info_;
    }
    return ldlt.solve(Mat6::Identity());
  }

  void addLoop(const rslam::LoopConstraint& l) {
    rslam::PoseGraphEdge e;
    e.kind = rslam::PoseGraphEdge::Kind::Loop;
    e.from_id = l.from_id;
    e.to_id = l.to_id;
    e.T_from_to = l.T_from_to;
    if (measured_loop_information_) {
      if (!l.information.allFinite() || l.information.isZero(0.0)) {
        // A loop without measured information cannot be weighted by it: say so and skip it.
        ctx_->count("loops_without_measured_information");
        return;
      }
      e.information = 0.5 * (l.information + l.information.transpose()) * loop_scale_;
    } else {
      e.information = odom_info_ * loop_scale_;
    }
    graph_.edges.push_back(e);
    pending_loops_ = true;
    ctx_->count("loop_edges");
  }

  void solve() {
    if (graph_.edges.empty()) return;
    const auto s = rslam::pose_graph::optimize(graph_, options_);
    ctx_->count("optimisations");
    if (!s.usable) {
      ctx_->count("failed_optimisations");
      ctx_->log(rslam::LogLevel::Warn, "pose graph optimisation failed: " + s.message);
    }
    pending_loops_ = false;
  }

  rslam::PoseGraph graph_;
  rslam::pose_graph::Options options_;
  Mat6 odom_info_ = Mat6::Identity();
  bool from_keyframes_ = false, incremental_ = false, pending_loops_ = false, measured_loop_information_ = false;
  double loop_scale_ = 2e-6;
  rslam::StampNs period_ns_ = 0, last_optimised_ns_ = 0;
  rslam::Context* ctx_ = nullptr;
};

}  // namespace

RSLAM_PLUGIN(CeresPoseGraph, "optimizer.ceres_pose_graph", "1.0.0",
             "Ceres pose graph (SE(3) or SE(2)) over odometry keyframes and loop constraints")
