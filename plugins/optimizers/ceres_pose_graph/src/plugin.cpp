// optimizer.ceres_pose_graph: keyframes + loop constraints → optimised keyframe poses.
// Odometry edges chain consecutive keyframes (T_prev_this); loop edges come from the loop node.
// batch: one optimisation at the end (TBV offline). incremental: re-optimise when a loop arrived
// and at least `incremental_period_s` of data time passed, so the online estimate improves; after
// each such optimisation every keyframe's current pose goes out on `estimate`, which a loop
// detector can take as feedback (a position along a tunnel's axis that the loops have corrected).
// Optimisations happen on keyframes only: a loop detector's edge to keyframe k reaches the graph
// before k itself (the detector runs first), so solving on the loop would name a missing node.
#include <rslam/param_binding.hpp>
#include <rslam/sdk.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "rslam/pose_graph/ceres_pose_graph.hpp"
#include "rslam/pose_graph/pose_graph.hpp"

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

enum class LoopInformation { ScaledOdometry, Measured, ScaledOdometryObserved };

// Every parameter, bound once: the defaults are these initial values.
struct Options {
  rslam::pose_graph::Options solver;  // dof (planar), loop_loss, loop_loss_scale, max_iterations
  bool incremental = false;
  double incremental_period_s = 1.0;
  bool final_from_odometry = true;
  std::vector<double> odometry_information{100, 100, 100, 1000, 1000, 1000};
  bool odometry_information_from_keyframes = false;
  double loop_information_scale = 2e-6;
  LoopInformation loop_information = LoopInformation::ScaledOdometry;
  bool rescale_odometry = false;
};

class CeresPoseGraph : public rslam::Optimizer {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    const Options defaults;
    binding().declare(s, defaults);
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context& ctx) override {
    ctx_ = &ctx;
    binding().readInto(p, o_);
    const auto& diag = o_.odometry_information;
    if (diag.size() != 6)
      throw std::invalid_argument("odometry_information needs 6 values [x y z rot_x rot_y rot_z], got " +
                                  std::to_string(diag.size()));
    odom_info_ = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(diag.data()).asDiagonal();
    period_ns_ = rslam::secondsToNs(o_.incremental_period_s);
  }

  std::vector<rslam::PortSpec> inputs() const override {
    return {
        {"keyframe", rslam::DataKind::Keyframe, "odometry keyframes, in order"},
        {"loop", rslam::DataKind::Loop, "verified loop constraints (from one or several loop detectors)", true, true}};
  }
  std::vector<rslam::PortSpec> outputs() const override {
    return {{"pose", rslam::DataKind::Pose, "optimised keyframe poses (world <- base)"},
            {"estimate", rslam::DataKind::Pose,
             "mode incremental: after each online optimisation, every keyframe's current pose (world <- base)"}};
  }

  void process(std::size_t port, const rslam::Message& msg, rslam::Emitter& out) override {
    if (port != 0) {
      addLoop(*msg.get<rslam::LoopConstraint>());
      return;
    }
    addKeyframe(*msg.get<rslam::Keyframe>(), out);
    if (o_.incremental && pending_loops_ && msg.stamp_ns - last_optimised_ns_ >= period_ns_) {
      solve();
      last_optimised_ns_ = msg.stamp_ns;
      emitPoses(out, 1);
    }
  }

  void finish(rslam::Emitter& out) override {
    // With a robust loop loss the problem is not convex: solved from the online state the final
    // answer can land in another minimum than batch mode's (one mine seed: 1.16 vs 2.08 m ATE).
    if (o_.rescale_odometry) {
      // Started from the odometry re-integrated with the final scale (batch mode too: its nodes were
      // chained from the edges as they came).
      rescaleOdometryEdges();
      if (!o_.incremental || o_.final_from_odometry) chainFromOdometryEdges();
    } else if (o_.incremental && o_.final_from_odometry) {
      for (std::size_t i = 0; i < graph_.nodes.size(); ++i) graph_.nodes[i].T_world_node = odometry_chain_[i];
    }
    solve();
    emitPoses(out, 0);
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
      odometry_edges_.push_back({graph_.edges.size(), kf.T_prev_this, validScale(kf.velocity_scale)});
      graph_.edges.push_back(e);
    } else {
      first_pose_ = kf.T_world_base;
    }
    newest_scale_ = validScale(kf.velocity_scale);
    graph_.nodes.push_back(node);
    if (o_.incremental) {
      odometry_chain_.push_back(odometry_chain_.empty() ? kf.T_world_base : odometry_chain_.back() * kf.T_prev_this);
    }
    if (o_.incremental) {
      rslam::PoseEstimate est;
      est.stamp_ns = kf.stamp_ns;
      est.T_world_base = node.T_world_node;
      out.emit(0, rslam::makeMessage(kf.stamp_ns, est));
    }
  }

  // Every node's current pose on `port` (0: pose, the result; 1: estimate, the online feedback).
  void emitPoses(rslam::Emitter& out, std::size_t port) const {
    for (const auto& n : graph_.nodes) {
      rslam::PoseEstimate e;
      e.stamp_ns = n.stamp_ns;
      e.T_world_base = n.T_world_node;
      out.emit(port, rslam::makeMessage(n.stamp_ns, e));
    }
  }

  Mat6 odomInformation(const rslam::Keyframe& kf) const {
    if (!o_.odometry_information_from_keyframes) return odom_info_;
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
    if (o_.loop_information == LoopInformation::ScaledOdometry) {
      e.information = odom_info_ * o_.loop_information_scale;
    } else {
      if (!l.information.allFinite() || l.information.isZero(0.0)) {
        // A loop without measured information cannot be weighted by it: say so and skip it.
        ctx_->count("loops_without_measured_information");
        return;
      }
      const Mat6 measured = 0.5 * (l.information + l.information.transpose());
      if (o_.loop_information == LoopInformation::Measured) {
        e.information = measured * o_.loop_information_scale;
      } else {
        const Mat6 Q = observedProjector(measured);
        e.information = Q * odom_info_ * Q * o_.loop_information_scale;
        if (!Q.isIdentity(0.0)) ctx_->count("loop_edges_with_unobserved_directions");
      }
    }
    pending_loops_ = true;
    if (l.replaces_to_id >= 0) {
      replaceLoop(l, e);
      return;
    }
    graph_.edges.push_back(e);
    ctx_->count("loop_edges");
  }

  // The orthogonal projector onto the directions a loop's registration observed: its measured
  // information is P^T H P with the unobservable directions projected out (rslam/conditioning.hpp),
  // so they are its null space. Eigenvalues this far below the largest are that null space: the
  // weakest observed direction sits orders of magnitude higher (>= 0.02 of trace(H_tt) against
  // rotation eigenvalues of trace(H_tt) L^2 with L tens of metres).
  static Mat6 observedProjector(const Mat6& information) {
    constexpr double kNullFraction = 1e-9;
    const Eigen::SelfAdjointEigenSolver<Mat6> es(information);
    Mat6 Q = Mat6::Identity();
    if (es.info() != Eigen::Success) return Q;
    const double top = es.eigenvalues().cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i)
      if (std::abs(es.eigenvalues()(i)) <= kNullFraction * top)
        Q -= es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose();
    return Q;
  }

  // A detector moved one of its loops (LoopConstraint::replaces_to_id): the edge changes in place,
  // the loop count does not. An edge that is not there (e.g. skipped for lack of information) is
  // added, so the graph holds what the detector last said.
  void replaceLoop(const rslam::LoopConstraint& l, const rslam::PoseGraphEdge& e) {
    const auto it = std::find_if(graph_.edges.begin(), graph_.edges.end(), [&](const rslam::PoseGraphEdge& x) {
      return x.kind == rslam::PoseGraphEdge::Kind::Loop && x.from_id == l.from_id && x.to_id == l.replaces_to_id;
    });
    if (it == graph_.edges.end()) {
      ctx_->count("moved_loop_edges_not_found");
      graph_.edges.push_back(e);
      return;
    }
    *it = e;
    ctx_->count("moved_loop_edges");
  }

  static double validScale(double k) { return std::isfinite(k) && k > 0.0 ? k : 1.0; }

  // rescale_odometry: each odometry edge's translation as the newest scale estimate would have
  // integrated it (Keyframe::velocity_scale k_i: the motion as measured is k_i · t, so t · k_i / k).
  void rescaleOdometryEdges() {
    for (const OdometryEdge& r : odometry_edges_) {
      Eigen::Isometry3d T = r.T_prev_this;
      T.translation() *= r.velocity_scale / newest_scale_;
      graph_.edges[r.edge].T_from_to = T;
    }
  }

  // Every node chained from the first keyframe's pose through the odometry edges as they are now.
  void chainFromOdometryEdges() {
    if (graph_.nodes.empty()) return;
    graph_.nodes[0].T_world_node = first_pose_;
    for (std::size_t i = 1; i < graph_.nodes.size(); ++i)
      graph_.nodes[i].T_world_node =
          graph_.nodes[i - 1].T_world_node * graph_.edges[odometry_edges_[i - 1].edge].T_from_to;
  }

  void solve() {
    if (graph_.edges.empty()) return;
    if (o_.rescale_odometry) rescaleOdometryEdges();
    const auto s = rslam::pose_graph::optimize(graph_, o_.solver);
    ctx_->count("optimisations");
    if (!s.usable) {
      ctx_->count("failed_optimisations");
      ctx_->log(rslam::LogLevel::Warn, "pose graph optimisation failed: " + s.message);
    }
    pending_loops_ = false;
  }

  static const rslam::ParamBinding<Options>& binding() {
    static const rslam::ParamBinding<Options> bound = [] {
      rslam::ParamBinding<Options> b;
      b.addChoice(
          "dof", [](auto& o) -> auto& { return o.solver.planar; },
          std::vector<std::pair<std::string, bool>>{{"se3", false}, {"se2", true}},
          "se3: 6-DoF poses (4D radar); se2: x, y, yaw (spinning radar).");
      b.addChoice(
          "mode", [](auto& o) -> auto& { return o.incremental; },
          std::vector<std::pair<std::string, bool>>{{"batch", false}, {"incremental", true}},
          "batch: optimise once at the end; incremental: also while running.");
      b.addChoice(
          "final_initialisation", [](auto& o) -> auto& { return o.final_from_odometry; },
          std::vector<std::pair<std::string, bool>>{{"odometry", true}, {"online", false}},
          "mode incremental: the final optimisation starts from the odometry (odometry: the result equals batch "
          "mode's for the same loops, however the online optimisations went) or from the last online estimate "
          "(online).");
      b.add(
           "incremental_period_s", [](auto& o) -> auto& { return o.incremental_period_s; }, "s",
           "Least data time between two online optimisations.")
          .min(0.0);
      b.add(
           "odometry_information", [](auto& o) -> auto& { return o.odometry_information; }, "",
           "Diagonal information of odometry edges over [x y z, rot_x rot_y rot_z] (TBV's 2D radar used "
           "[100, 100, 1, 1, 1, 1000]).")
          .min(1e-12);
      b.add(
          "odometry_information_from_keyframes", [](auto& o) -> auto& { return o.odometry_information_from_keyframes; },
          "", "Use the inverse of each keyframe's odometry covariance instead of odometry_information.");
      b.add(
           "loop_information_scale", [](auto& o) -> auto& { return o.loop_information_scale; }, "",
           "Loop edge information = odometry (or measured) information × this (TBV's published 1/500000 "
           "down-weights loops).")
          .min(0.0);
      b.addChoice(
          "loop_information", [](auto& o) -> auto& { return o.loop_information; },
          std::vector<std::pair<std::string, LoopInformation>>{
              {"scaled_odometry", LoopInformation::ScaledOdometry},
              {"measured", LoopInformation::Measured},
              {"scaled_odometry_observed", LoopInformation::ScaledOdometryObserved}},
          "scaled_odometry: odometry information x loop_information_scale (TBV); measured: the information the "
          "loop's registration measured (none along its unobservable directions) x loop_information_scale; "
          "scaled_odometry_observed: TBV's odometry information x loop_information_scale on the directions the "
          "registration observed, none along its unobservable ones (a tunnel's axis, where the edge rests on a "
          "prior; counted as loop_edges_with_unobserved_directions each time such an edge is placed, a moved edge "
          "again). The last two skip a loop without measured information (loops_without_measured_information).");
      b.add(
          "rescale_odometry", [](auto& o) -> auto& { return o.rescale_odometry; }, "",
          "Odometry edges re-integrated with the newest keyframe's velocity scale at every optimisation "
          "(Keyframe::velocity_scale: an odometry that calibrates its Doppler scale online integrated its early "
          "keyframes with early estimates); the final optimisation then starts from that odometry. No effect "
          "when the odometry's scale never changes. Approximate where the odometry subtracted a lever-arm "
          "velocity before scaling (centimetres per turn).");
      b.addChoice(
          "loop_loss", [](auto& o) -> auto& { return o.solver.loop_loss; },
          std::vector<std::pair<std::string, std::string>>{{"cauchy", "cauchy"}, {"huber", "huber"}, {"none", "none"}},
          "Robust loss on loop edges.");
      b.add(
           "loop_loss_scale", [](auto& o) -> auto& { return o.solver.loop_loss_scale; }, "",
           "Scale of the robust loss on the whitened loop residual.")
          .min(1e-9);
      b.add(
           "max_iterations", [](auto& o) -> auto& { return o.solver.max_iterations; }, "",
           "Ceres iterations per optimisation.")
          .range(1, 100000);
      return b;
    }();
    return bound;
  }

  rslam::PoseGraph graph_;
  Options o_;
  Mat6 odom_info_ = Mat6::Identity();
  bool pending_loops_ = false;
  rslam::StampNs period_ns_ = 0, last_optimised_ns_ = 0;
  std::vector<Eigen::Isometry3d> odometry_chain_;  // mode incremental: each node's pose chained by odometry alone
  // Every odometry edge as it came (node i + 1's is odometry_edges_[i]), for rescale_odometry.
  struct OdometryEdge {
    std::size_t edge = 0;  // in graph_.edges
    Eigen::Isometry3d T_prev_this = Eigen::Isometry3d::Identity();
    double velocity_scale = 1.0;
  };
  std::vector<OdometryEdge> odometry_edges_;
  Eigen::Isometry3d first_pose_ = Eigen::Isometry3d::Identity();
  double newest_scale_ = 1.0;
  rslam::Context* ctx_ = nullptr;
};

}  // namespace

RSLAM_PLUGIN(CeresPoseGraph, "optimizer.ceres_pose_graph", "1.3.0",
             "Ceres pose graph (SE(3) or SE(2)) over odometry keyframes and loop constraints")
