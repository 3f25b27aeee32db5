// loop.tbv — the loop-closure node of TBV SLAM as the 4D-radar paper adapts it. For each new
// keyframe: a place descriptor (the `descriptor` component, ScanContext by default) of the last
// `keyframes` keyframes (levelled, in the newest one's frame) → retrieval of the top-k candidates
// by d_sc + d_odom (odometry coupling; d_sc is the descriptor's distance) → registration of each
// candidate onto the query from the descriptor's yaw guess → alignment-quality measures → the
// alignment classifier's linear score d_align → the verifier's probability over
// [d_odom, d_sc, d_align] → the best candidate above `threshold` becomes a loop constraint.
// Every candidate, accepted or not, is emitted on `candidates` (the runtime writes loops.csv).
// Without a verifier nothing is accepted: that is the mode for collecting verifier training data.
#include <rslam/sdk.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <deque>
#include <map>

#include "rslam/loop/place_retrieval.hpp"
#include "rslam/param_binding.hpp"

namespace {

using namespace rslam;

class TbvLoopNode : public LoopDetector {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.addComponent(
        "descriptor", Role::Descriptor, "descriptor.scancontext",
        "Place descriptor of the query submap and of every database entry; its key pre-filters, its "
        "compare() gives d_sc and the yaw guess (e.g. {plugin: descriptor.scancontext, params: {rings: 20}}).");
    loop::addRetrievalParams(s);
    s.addComponent(
        "registration", Role::Registration, "registration.cfear",
        "Registers each candidate keyframe onto the query (e.g. {plugin: registration.cfear, params: {dof: 3, "
        "cost: p2d}}).");
    s.addComponentList(
        "quality", Role::Quality, {"quality.cfear"},
        "Alignment-quality measures evaluated at the registered pose (inputs of the alignment classifier).");
    s.addComponent("alignment_classifier", Role::Classifier, "",
                   "Logistic regression over the quality measures; its linear score is d_align. none: d_align = 0.");
    s.addComponent("verifier", Role::Classifier, "",
                   "Logistic regression over [d_odom, d_sc, d_align] (names as its model says). none: accept nothing "
                   "(collect candidates for training).");
    binding().declare(s, TbvLoopNode{});
    return s;
  }

  // Every scalar parameter bound once to the member it sets (rslam/param_binding.hpp); the default
  // is the member's initial value. Components and retrieval parameters are declared in schema().
  static const ParamBinding<TbvLoopNode>& binding() {
    static const ParamBinding<TbvLoopNode> bound = [] {
      ParamBinding<TbvLoopNode> b;
      b.add(
           "keyframes", [](auto& o) -> auto& { return o.submap_size_; }, "",
           "Consecutive keyframes accumulated into one descriptor (the paper: 1 or 5).")
          .range(1, 100);
      b.add(
           "threshold", [](auto& o) -> auto& { return o.threshold_; }, "",
           "A candidate is accepted when the verifier's probability exceeds this (y_th).")
          .range(0.0, 1.0);
      b.add(
          "require_converged", [](auto& o) -> auto& { return o.require_converged_; }, "",
          "Reject candidates whose registration did not converge.");
      b.add(
          "require_valid_measures", [](auto& o) -> auto& { return o.require_valid_measures_; }, "",
          "Reject candidates a quality plugin flags as degenerate (CFEAR: no correspondence; CorAl: overlap below "
          "min_overlap): a zero cost over nothing must not read as a perfect alignment.");
      b.add(
           "max_yaw_disagreement_deg", [](auto& o) -> auto& { return o.max_yaw_disagreement_deg_; }, "deg",
           "Odometry consistency gate (not in TBV; 0 = off): reject a candidate whose registered relative yaw differs "
           "from the odometry's by more than this plus yaw_drift_deg_per_100m per 100 m travelled between the two "
           "keyframes. The disagreement is recorded as the measure yaw_disagreement_deg either way.")
          .min(0.0);
      b.add(
           "yaw_drift_deg_per_100m", [](auto& o) -> auto& { return o.yaw_drift_deg_per_100m_; }, "deg/100m",
           "Yaw drift of the odometry the gate allows for, per 100 m travelled between query and candidate.")
          .min(0.0);
      b.add(
           "degenerate_max_travelled_m", [](auto& o) -> auto& { return o.degenerate_max_travelled_m_; }, "m",
           "0 = off. Otherwise a candidate whose registration reported a translation direction unobservable (a "
           "tunnel's axis) is rejected when query and candidate are more than this far apart along the path: along "
           "that direction only the odometry says where the two keyframes are, and it drifts with distance travelled. "
           "Choose it as the error a loop may have divided by the odometry's drift (4 m / 7 % ≈ 50 m). Counted as "
           "candidates_degenerate_beyond_odometry.")
          .min(0.0);
      b.add(
           "submap_distance_m", [](auto& o) -> auto& { return o.submap_distance_m_; }, "m",
           "0: descriptors and registration use `keyframes` keyframes. > 0: they use every keyframe of the last this "
           "many metres travelled (a forward-looking radar's submap then reaches behind the vehicle, which is what an "
           "opposite-direction pass sees ahead).")
          .min(0.0);
      b.add(
           "submap_voxel_m", [](auto& o) -> auto& { return o.submap_voxel_m_; }, "m",
           "Submaps (submap_distance_m > 0): surface points thinned to one per voxel of this size before registration.")
          .min(0.0);
      b.addChoice(
          "direction", [](auto& o) -> auto& { return o.direction_; },
          std::vector<std::pair<std::string, Direction>>{
              {"any", Direction::Any}, {"same", Direction::Same}, {"opposite", Direction::Opposite}},
          "Which candidates are judged, by the odometry's relative yaw between query and candidate: any; same (below "
          "90 deg); opposite (above 90 deg). Lets one node specialise, with its own models, in opposite-direction "
          "revisits.");
      b.add(
           "facing_min_overlap", [](auto& o) -> auto& { return o.facing_min_overlap_; }, "",
           "opposite_edge: facing — least fraction of the query keyframe's points within facing_radius_m of the chosen "
           "keyframe's points under the registered pose; no keyframe of the candidate's submap reaches it: rejected.")
          .range(0.0, 1.0);
      b.add(
           "facing_radius_m", [](auto& o) -> auto& { return o.facing_radius_m_; }, "m",
           "opposite_edge: facing — neighbour radius of that overlap estimate.")
          .min(0.01);
      b.add(
          "along_axis_from_odometry", [](auto& o) -> auto& { return o.along_axis_from_odometry_; }, "",
          "Along the translation directions the registration reported unobservable (a tunnel's axis) the loop's "
          "relative pose is the odometry's, not the registration guess's: the only estimate of the position along a "
          "uniform tunnel the system has.");
      b.add(
           "reanchor_distance_m", [](auto& o) -> auto& { return o.reanchor_distance_m_; }, "m",
           "0 = off. Otherwise a loop whose registration had an unobservable translation goes to the keyframe within "
           "this path distance of the retrieved one that lies nearest the query under the loop's relative pose: in a "
           "uniform tunnel retrieval cannot tell neighbours along the axis apart, the odometry can.")
          .min(0.0);
      b.addChoice(
          "initial_translation", [](auto& o) -> auto& { return o.odometry_translation_; },
          std::vector<std::pair<std::string, bool>>{{"descriptor", false}, {"odometry", true}},
          "Translation of the registration's initial guess: descriptor (zero, as ScanContext's place match says; TBV) "
          "or odometry (the odometry's relative position of the two keyframes: the better prior along a tunnel's axis, "
          "where the registration keeps its guess).");
      b.addChoice(
          "initial_rotation", [](auto& o) -> auto& { return o.odometry_rotation_; },
          std::vector<std::pair<std::string, bool>>{{"descriptor", false}, {"odometry", true}},
          "Rotation of the registration's initial guess: descriptor (ScanContext's yaw, levelled; TBV) or odometry "
          "(the "
          "odometry's relative rotation of the two keyframes). A straight tunnel looks alike from both ends: the "
          "descriptor's best shift is as often 0 as 180 deg (measured in the simulated mine), the odometry's yaw "
          "drift is a few degrees.");
      b.addChoice(
          "opposite_edge", [](auto& o) -> auto& { return o.facing_edge_; },
          std::vector<std::pair<std::string, bool>>{{"candidate", false}, {"facing", true}},
          "Which keyframe of an accepted opposite-direction candidate's submap the loop edge goes to: candidate (the "
          "retrieved keyframe, beside the query but facing away) or facing (the keyframe of the candidate's submap "
          "whose view overlaps the query's most under the registered pose: ahead of the query, facing it).");
      return b;
    }();
    return bound;
  }

  void configure(const Params& p, Context& ctx) override {
    ctx_ = &ctx;
    const auto desc = p.getComponent("descriptor");
    if (desc.plugin.empty()) throw std::invalid_argument("'descriptor' must name a descriptor plugin");
    descriptor_ = ctx.create<Descriptor>(desc.plugin, desc.params_yaml);
    retriever_ = std::make_unique<loop::PlaceRetriever>(*descriptor_, loop::retrievalConfigFromParams(p));
    binding().readInto(p, *this);
    if (facing_edge_ && !(submap_distance_m_ > 0.0))
      throw std::invalid_argument(
          "opposite_edge: facing needs submap_distance_m > 0 (the facing keyframe is the oldest "
          "of the candidate's submap)");
    const auto reg = p.getComponent("registration");
    if (reg.plugin.empty()) throw std::invalid_argument("'registration' must name a registration plugin");
    registration_ = ctx.create<Registration>(reg.plugin, reg.params_yaml);
    for (const auto& q : p.getComponents("quality")) qualities_.push_back(ctx.create<Quality>(q.plugin, q.params_yaml));
    const auto align = p.getComponent("alignment_classifier");
    if (!align.plugin.empty()) alignment_ = ctx.create<Classifier>(align.plugin, align.params_yaml);
    const auto ver = p.getComponent("verifier");
    if (!ver.plugin.empty())
      verifier_ = ctx.create<Classifier>(ver.plugin, ver.params_yaml);
    else
      ctx.log(LogLevel::Info, "no verifier configured: every candidate is recorded and rejected");
  }

  std::vector<PortSpec> inputs() const override {
    return {{"keyframe", DataKind::Keyframe, "odometry keyframes with their cloud and surface points"}};
  }
  std::vector<PortSpec> outputs() const override {
    return {{"loop", DataKind::Loop, "accepted loop constraints (at most one per keyframe)"},
            {"candidates", DataKind::LoopCandidate, "every candidate judged, with its features and decision"}};
  }

  void process(std::size_t, const Message& msg, Emitter& out) override {
    auto kf = msg.share<Keyframe>();
    keyframes_[kf->id] = kf;
    submap_.push_back(kf);
    if (submap_distance_m_ > 0.0) {
      while (submap_.size() > 1 &&
             kf->distance_travelled_m - submap_.front()->distance_travelled_m > submap_distance_m_)
        submap_.pop_front();
    } else {
      while (submap_.size() > static_cast<std::size_t>(submap_size_)) submap_.pop_front();
    }
    const std::vector<std::shared_ptr<const Keyframe>> submap(submap_.begin(), submap_.end());
    const Eigen::Vector3d position = kf->T_world_base.translation();
    // The descriptor's query variants (ScanContext: one per origin augmentation offset); the
    // database keeps the unshifted one, computed again only if no variant is unshifted.
    const std::vector<PlaceDescriptor> queries = descriptor_->computeQueries(submap);
    PlaceDescriptor stored;
    const auto unshifted = std::find_if(queries.begin(), queries.end(),
                                        [](const PlaceDescriptor& d) { return d.lateral_offset_m == 0.0; });
    stored = unshifted != queries.end() ? *unshifted : descriptor_->compute(submap);
    const auto candidates = retriever_->query(queries, position, kf->distance_travelled_m);
    ctx_->count("queries");
    std::optional<LoopConstraint> best;
    std::optional<AlignmentInput> query_input;
    int rank = 0;
    for (const auto& c : candidates) {
      auto it = keyframes_.find(c.keyframe_id);
      if (it == keyframes_.end()) continue;
      if (!directionSelected(*kf, *it->second)) {
        ctx_->count("candidates_other_direction");
        continue;
      }
      if (!query_input) query_input = inputOf(*kf);  // built once per query, for every candidate
      Judged judged = judge(*kf, *query_input, *it->second, c, rank++);
      LoopCandidate& record = judged.record;
      if (record.accepted && (!best || record.probability > best->probability)) {
        LoopConstraint l;
        l.from_id = kf->id;
        l.to_id = record.candidate_id;
        l.stamp_ns = kf->stamp_ns;
        l.T_from_to = record.T_query_candidate;
        l.information = judged.edge_information;
        l.probability = record.probability;
        best = l;
      }
      out.emit(1, makeMessage(kf->stamp_ns, std::move(record)));
    }
    if (best) {
      ctx_->count("loops_accepted");
      out.emit(0, makeMessage(kf->stamp_ns, *best));
    }
    retriever_->add(std::move(stored), position, kf->distance_travelled_m);
  }

 private:
  enum class Direction { Any, Same, Opposite };

  static double relativeYawRad(const Keyframe& a, const Keyframe& b) {
    const Eigen::Matrix3d R = a.T_world_base.linear().transpose() * b.T_world_base.linear();
    return std::atan2(R(1, 0), R(0, 0));
  }

  bool directionSelected(const Keyframe& query, const Keyframe& candidate) const {
    if (direction_ == Direction::Any) return true;
    const bool opposite = std::abs(relativeYawRad(query, candidate)) > 0.5 * M_PI;
    return opposite == (direction_ == Direction::Opposite);
  }

  // The keyframes of the submap that ends at `newest`: the last submap_distance_m travelled, or
  // the last `keyframes` keyframes (oldest first).
  std::vector<std::shared_ptr<const Keyframe>> submapEndingAt(const Keyframe& newest) const {
    std::vector<std::shared_ptr<const Keyframe>> kfs;
    auto it = keyframes_.find(newest.id);
    if (it == keyframes_.end()) return kfs;
    for (;;) {
      const auto& kf = it->second;
      if (submap_distance_m_ > 0.0) {
        if (!kfs.empty() && newest.distance_travelled_m - kf->distance_travelled_m > submap_distance_m_) break;
      } else if (kfs.size() >= static_cast<std::size_t>(submap_size_)) {
        break;
      }
      kfs.push_back(kf);
      if (it == keyframes_.begin()) break;
      --it;
    }
    std::reverse(kfs.begin(), kfs.end());
    return kfs;
  }

  // Registration and quality input of a keyframe: its own points, or (submap_distance_m > 0) the
  // surface points of its submap in its base frame, thinned to one per voxel.
  AlignmentInput inputOf(const Keyframe& kf) const {
    AlignmentInput in;
    in.cloud = kf.cloud;
    if (!(submap_distance_m_ > 0.0)) {
      in.surface_points = kf.surface_points;
      return in;
    }
    const Eigen::Isometry3d T_kf_world = kf.T_world_base.inverse();
    std::set<std::array<std::int64_t, 3>> occupied;
    const auto submap = submapEndingAt(kf);
    // Newest first: where voxels collide the point seen from nearest in time wins.
    for (auto k = submap.rbegin(); k != submap.rend(); ++k) {
      const Eigen::Isometry3d T = T_kf_world * (*k)->T_world_base;
      for (const auto& sp : (*k)->surface_points) {
        SurfacePoint moved = sp;
        moved.mean_m = T * sp.mean_m;
        moved.normal = T.linear() * sp.normal;
        moved.covariance = T.linear() * sp.covariance * T.linear().transpose();
        if (submap_voxel_m_ > 0.0) {
          const std::array<std::int64_t, 3> key{
              static_cast<std::int64_t>(std::floor(moved.mean_m.x() / submap_voxel_m_)),
              static_cast<std::int64_t>(std::floor(moved.mean_m.y() / submap_voxel_m_)),
              static_cast<std::int64_t>(std::floor(moved.mean_m.z() / submap_voxel_m_))};
          if (!occupied.insert(key).second) continue;
        }
        in.surface_points.push_back(moved);
      }
    }
    return in;
  }

  // Fraction of the query keyframe's cloud points with a point of `other`'s cloud within
  // facing_radius_m under T_query_other (estimated poses only; the run's overlap truth rule does
  // the same with ground truth).
  double estimatedOverlap(const Keyframe& query, const Keyframe& other, const Eigen::Isometry3d& T_query_other) const {
    if (!query.cloud || !other.cloud || query.cloud->empty() || other.cloud->empty()) return 0.0;
    const double cell = facing_radius_m_;
    const auto keyOf = [cell](const Eigen::Vector3d& p) {
      return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(p.x() / cell)),
                                         static_cast<std::int64_t>(std::floor(p.y() / cell)),
                                         static_cast<std::int64_t>(std::floor(p.z() / cell))};
    };
    std::map<std::array<std::int64_t, 3>, std::vector<Eigen::Vector3d>> grid;
    for (const auto& p : other.cloud->xyz_m) {
      const Eigen::Vector3d q = T_query_other * p.cast<double>();
      grid[keyOf(q)].push_back(q);
    }
    std::size_t covered = 0;
    for (const auto& pf : query.cloud->xyz_m) {
      const Eigen::Vector3d p = pf.cast<double>();
      const auto k = keyOf(p);
      bool hit = false;
      for (int dx = -1; dx <= 1 && !hit; ++dx)
        for (int dy = -1; dy <= 1 && !hit; ++dy)
          for (int dz = -1; dz <= 1 && !hit; ++dz) {
            auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
            if (it == grid.end()) continue;
            for (const auto& q : it->second)
              if ((q - p).squaredNorm() <= cell * cell) {
                hit = true;
                break;
              }
          }
      covered += hit ? 1 : 0;
    }
    return static_cast<double>(covered) / static_cast<double>(query.cloud->size());
  }

  struct Judged {
    LoopCandidate record;
    Eigen::Matrix<double, 6, 6> edge_information = Eigen::Matrix<double, 6, 6>::Zero();
  };

  // Puts the loop edge on keyframe k (of the candidate's pass) instead of the candidate: its pose
  // in the candidate's frame is the odometry's, and the registration's information moves with it
  // (first order: that odometry is taken as exact).
  void moveEdge(Judged& judged, const RegistrationResult& reg, const Eigen::Isometry3d& T_qc, const Keyframe& candidate,
                const Keyframe& k) const {
    const Eigen::Isometry3d T_c_k = candidate.T_world_base.inverse() * k.T_world_base;
    judged.record.candidate_id = k.id;
    judged.record.candidate_stamp_ns = k.stamp_ns;
    judged.record.T_query_candidate = T_qc * T_c_k;
    Eigen::Matrix<double, 6, 6> Ad = Eigen::Matrix<double, 6, 6>::Zero();
    const Eigen::Matrix3d R = T_c_k.linear().transpose();
    const Eigen::Vector3d t = T_c_k.translation();
    Eigen::Matrix3d skew;
    skew << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
    // δ_k = Ad δ_c for right perturbations: δθ_k = Rᵀ δθ_c, δt_k = Rᵀ (δt_c + δθ_c × t).
    Ad.topLeftCorner<3, 3>() = R;
    Ad.topRightCorner<3, 3>() = -R * skew;
    Ad.bottomRightCorner<3, 3>() = R;
    const Eigen::Matrix<double, 6, 6> Ad_inv = Ad.inverse();  // H_k = Ad⁻ᵀ H_c Ad⁻¹
    RegistrationResult moved = reg;
    moved.information = Ad_inv.transpose() * reg.information * Ad_inv;
    judged.edge_information = edgeInformation(moved, judged.record.T_query_candidate);
  }

  // The registration's information (right perturbation of T_query_candidate, candidate frame)
  // expressed over the pose-graph residual of the edge (translation and rotation errors in the
  // query frame): H_from = M H M^T with M = blockdiag(R, R), R the edge's rotation.
  static Eigen::Matrix<double, 6, 6> edgeInformation(const RegistrationResult& reg, const Eigen::Isometry3d& T_qc) {
    Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
    M.topLeftCorner<3, 3>() = T_qc.linear();
    M.bottomRightCorner<3, 3>() = T_qc.linear();
    return M * reg.information * M.transpose();
  }

  // Registration, measures, alignment score and verification of one candidate, then where its
  // edge goes: judge → registrationMeasures, odometry gates, loopPose, reanchor, faceOpposite.
  Judged judge(const Keyframe& query, const AlignmentInput& tgt, const Keyframe& candidate,
               const loop::LoopCandidate& c, int rank) {
    ctx_->count("loop_candidates");
    Judged judged;
    LoopCandidate& r = judged.record;
    r.query_id = query.id;
    r.candidate_id = candidate.id;
    r.query_stamp_ns = query.stamp_ns;
    r.candidate_stamp_ns = candidate.stamp_ns;
    r.rank = rank;
    // The retrieval guess lives in levelled frames; registration works in the keyframes' base
    // frames, so the tilt of both keyframes is put back around the yaw guess.
    const Eigen::Isometry3d Lq(query.levelling), Lc(candidate.levelling);
    Eigen::Isometry3d guess = Lq.inverse() * c.T_query_candidate * Lc;
    const Eigen::Isometry3d T_odom_qc = query.T_world_base.inverse() * candidate.T_world_base;
    if (odometry_translation_) guess.translation() = T_odom_qc.translation();
    if (odometry_rotation_) guess.linear() = T_odom_qc.linear();
    const AlignmentInput src = inputOf(candidate);
    const RegistrationResult reg = registration_->align(src, tgt, guess);
    r.registration_converged = reg.converged;
    r.T_query_candidate = reg.T_target_source;

    std::map<std::string, double> measures = registrationMeasures(c, reg);
    bool measures_valid = true;
    for (const auto& q : qualities_) {
      const QualityMeasures m = q->evaluate(src, tgt, reg.T_target_source);
      measures_valid = measures_valid && m.valid;
      for (const auto& [k, v] : m.values) measures[k] = v;
    }
    measures["d_align"] = alignment_ ? alignment_->score(select(*alignment_, measures)) : 0.0;
    if (verifier_) r.probability = verifier_->probability(select(*verifier_, measures));
    measures["measures_valid"] = measures_valid ? 1.0 : 0.0;
    const bool consistent = passesOdometryGates(query, candidate, T_odom_qc, reg, measures);
    r.accepted = verifier_ && r.probability > threshold_ && (reg.converged || !require_converged_) &&
                 (measures_valid || !require_valid_measures_) && consistent;
    if (!measures_valid) ctx_->count("candidates_with_invalid_measures");
    if (reg.conditioning.degenerate()) ctx_->count("candidates_degenerate");
    const Eigen::Isometry3d T_qc = loopPose(reg, T_odom_qc);
    r.T_query_candidate = T_qc;
    judged.edge_information = edgeInformation(reg, T_qc);
    const bool opposite = std::abs(relativeYawRad(query, candidate)) > 0.5 * M_PI;
    if (reanchor_distance_m_ > 0.0 && !(facing_edge_ && opposite) && reg.conditioning.analysed &&
        reg.conditioning.unobservable_translation > 0)
      reanchor(judged, reg, T_qc, query, candidate);
    if (facing_edge_ && r.accepted && opposite) faceOpposite(judged, reg, T_qc, query, candidate);
    for (const auto& [k, v] : measures) r.features.emplace_back(k, v);
    return judged;
  }

  // What retrieval and registration say of a candidate, by feature name.
  static std::map<std::string, double> registrationMeasures(const loop::LoopCandidate& c,
                                                            const RegistrationResult& reg) {
    std::map<std::string, double> measures;
    measures["d_sc"] = c.d_sc;
    measures["d_odom"] = c.d_odom;
    measures["joint_cost"] = c.joint_cost;
    measures["registration_cost"] = reg.final_cost;
    measures["registration_correspondences"] = reg.correspondences;
    // Conditioning (rslam/conditioning.hpp): how many directions the matched geometry fixes and
    // how weak the weakest is — a tunnel loop fixes 5 of 6, a junction or a box all 6.
    const Conditioning& cond = reg.conditioning;
    const double min_fraction = cond.analysed ? cond.minFraction() : 0.0;
    measures["reg_min_fraction"] = min_fraction;
    measures["reg_log_min_fraction"] = std::log10(std::max(min_fraction, 1e-6));
    measures["reg_constrained_dof"] = cond.analysed ? cond.constrainedDof() : 0.0;
    measures["reg_unobservable"] = cond.analysed ? cond.unobservable() : 6.0;
    // The unobservable translation axis (candidate frame; zero when there is none), so that
    // training and evaluation can judge the registration only where it could observe.
    const Eigen::Vector3d axis = cond.analysed && cond.unobservable_translation > 0
                                     ? Eigen::Vector3d(cond.translation_eigenvectors.col(0))
                                     : Eigen::Vector3d::Zero();
    measures["reg_unobservable_axis_x"] = axis.x();
    measures["reg_unobservable_axis_y"] = axis.y();
    measures["reg_unobservable_axis_z"] = axis.z();
    return measures;
  }

  // The two gates against the odometry (both off by default): the registered yaw must agree with
  // the odometry's within its drift, and a registration that could not observe a translation
  // rests on the odometry along it, trusted only over degenerate_max_travelled_m of path.
  bool passesOdometryGates(const Keyframe& query, const Keyframe& candidate, const Eigen::Isometry3d& T_odom_qc,
                           const RegistrationResult& reg, std::map<std::string, double>& measures) {
    // Yaw of the registered relative pose against the odometry's, about the query's z axis.
    const Eigen::Matrix3d dR = T_odom_qc.linear().transpose() * reg.T_target_source.linear();
    const double yaw_disagreement_deg = std::abs(std::atan2(dR(1, 0), dR(0, 0))) * 180.0 / M_PI;
    measures["yaw_disagreement_deg"] = yaw_disagreement_deg;
    const double travelled_m = std::abs(query.distance_travelled_m - candidate.distance_travelled_m);
    const bool odometry_consistent =
        max_yaw_disagreement_deg_ <= 0.0 ||
        yaw_disagreement_deg <= max_yaw_disagreement_deg_ + yaw_drift_deg_per_100m_ * travelled_m / 100.0;
    if (!odometry_consistent) ctx_->count("candidates_inconsistent_with_odometry");
    const Conditioning& cond = reg.conditioning;
    const bool within_odometry_reach = degenerate_max_travelled_m_ <= 0.0 || !cond.analysed ||
                                       cond.unobservable_translation == 0 || travelled_m <= degenerate_max_travelled_m_;
    if (!within_odometry_reach) ctx_->count("candidates_degenerate_beyond_odometry");
    return odometry_consistent && within_odometry_reach;
  }

  // The loop's relative pose: the registration's, and along what it could not observe the
  // odometry's (along_axis_from_odometry).
  Eigen::Isometry3d loopPose(const RegistrationResult& reg, const Eigen::Isometry3d& T_odom_qc) const {
    Eigen::Isometry3d T_qc = reg.T_target_source;
    const Conditioning& cond = reg.conditioning;
    if (along_axis_from_odometry_ && cond.analysed && cond.unobservable_translation > 0) {
      Eigen::Vector3d t = T_qc.translation();
      for (int i = 0; i < cond.unobservable_translation; ++i) {
        const Eigen::Vector3d v = T_qc.linear() * cond.translation_eigenvectors.col(i);  // query frame
        t += v * v.dot(T_odom_qc.translation() - t);
      }
      T_qc.translation() = t;
    }
    return T_qc;
  }

  // Retrieval cannot tell neighbours along a uniform tunnel apart: the edge goes to the keyframe
  // near the retrieved one that lies nearest the query under T_qc.
  void reanchor(Judged& judged, const RegistrationResult& reg, const Eigen::Isometry3d& T_qc, const Keyframe& query,
                const Keyframe& candidate) {
    const Keyframe* nearest = &candidate;
    double best_m = T_qc.translation().norm();
    for (auto k = keyframes_.begin(); k != keyframes_.end(); ++k) {
      const Keyframe& kf = *k->second;
      if (std::abs(kf.distance_travelled_m - candidate.distance_travelled_m) > reanchor_distance_m_) continue;
      if (std::abs(query.distance_travelled_m - kf.distance_travelled_m) < submap_distance_m_ + 10.0) continue;
      const double d = (T_qc * candidate.T_world_base.inverse() * kf.T_world_base).translation().norm();
      if (d < best_m) {
        best_m = d;
        nearest = &kf;
      }
    }
    if (nearest != &candidate) {
      moveEdge(judged, reg, T_qc, candidate, *nearest);
      ctx_->count("reanchored_edges");
    }
  }

  // An accepted opposite-direction loop: the edge goes to the keyframe of the candidate's submap
  // whose own view overlaps the query's most under the registered pose (ahead of the query,
  // facing it): a co-located keyframe facing away shares no view with the query. Its pose in the
  // candidate's frame is the odometry's over at most submap_distance_m. No keyframe overlapping
  // enough: rejected.
  void faceOpposite(Judged& judged, const RegistrationResult& reg, const Eigen::Isometry3d& T_qc, const Keyframe& query,
                    const Keyframe& candidate) {
    const auto submap = submapEndingAt(candidate);
    const Keyframe* facing = nullptr;
    double best_overlap = -1.0;
    for (const auto& k : submap) {
      const Eigen::Isometry3d T_q_k = T_qc * candidate.T_world_base.inverse() * k->T_world_base;
      const double o = estimatedOverlap(query, *k, T_q_k);
      if (o > best_overlap) {
        best_overlap = o;
        facing = k.get();
      }
    }
    judged.record.features.emplace_back("facing_overlap", best_overlap);
    if (!facing || best_overlap < facing_min_overlap_) {
      judged.record.accepted = false;
      ctx_->count("opposite_without_facing_keyframe");
    } else {
      moveEdge(judged, reg, T_qc, candidate, *facing);
      ctx_->count("facing_edges");
    }
  }

  // The classifier's features, by name, from the measures of this candidate.
  static std::vector<double> select(const Classifier& classifier, const std::map<std::string, double>& measures) {
    std::vector<double> x;
    for (const auto& name : classifier.featureNames()) {
      auto it = measures.find(name);
      if (it == measures.end()) {
        std::string have;
        for (const auto& [k, v] : measures) have += (have.empty() ? "" : ", ") + k;
        throw std::runtime_error("classifier feature '" + name + "' is not measured by this node; measured: " + have);
      }
      x.push_back(it->second);
    }
    return x;
  }

  Context* ctx_ = nullptr;
  std::shared_ptr<Descriptor> descriptor_;
  std::unique_ptr<loop::PlaceRetriever> retriever_;
  std::shared_ptr<Registration> registration_;
  std::vector<std::shared_ptr<Quality>> qualities_;
  std::shared_ptr<Classifier> alignment_, verifier_;
  std::map<std::int64_t, std::shared_ptr<const Keyframe>> keyframes_;
  std::deque<std::shared_ptr<const Keyframe>> submap_;
  int submap_size_ = 1;
  double threshold_ = 0.9;
  bool require_converged_ = true;
  bool require_valid_measures_ = true;
  double max_yaw_disagreement_deg_ = 0.0;
  double degenerate_max_travelled_m_ = 0.0;
  double yaw_drift_deg_per_100m_ = 2.0;
  double submap_distance_m_ = 0.0;
  double submap_voxel_m_ = 1.0;
  Direction direction_ = Direction::Any;
  bool facing_edge_ = false;
  bool odometry_translation_ = false;
  bool odometry_rotation_ = false;
  double facing_min_overlap_ = 0.3;
  double facing_radius_m_ = 1.0;
  bool along_axis_from_odometry_ = false;
  double reanchor_distance_m_ = 0.0;
};

}  // namespace

RSLAM_PLUGIN(TbvLoopNode, "loop.tbv", "1.1.0",
             "TBV loop closure: descriptor + odometry retrieval, registration, introspective verification")
