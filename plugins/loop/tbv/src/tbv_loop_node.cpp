// loop.tbv — the loop-closure node of TBV SLAM as the 4D-radar paper adapts it. For each new
// keyframe: a ScanContext of the last `keyframes` keyframes (levelled, in the newest one's frame)
// → retrieval of the top-k candidates by d_sc + d_odom (odometry coupling) → registration of each
// candidate onto the query from the descriptor's yaw guess → alignment-quality measures → the
// alignment classifier's linear score d_align → the verifier's probability over
// [d_odom, d_sc, d_align] → the best candidate above `threshold` becomes a loop constraint.
// Every candidate, accepted or not, is emitted on `candidates` (the runtime writes loops.csv).
// Without a verifier nothing is accepted: that is the mode for collecting verifier training data.
#include <rslam/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "rslam/scancontext/params.hpp"

namespace {

using namespace rslam;

class TbvLoopNode : public LoopDetector {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    scancontext::addDescriptorParams(s);
    scancontext::addRetrievalParams(s);
    s.add("keyframes", 1, "", "Consecutive keyframes accumulated into one descriptor (the paper: 1 or 5).").range(1, 100);
    s.addComponent("registration", Role::Registration, "registration.cfear",
                   "Registers each candidate keyframe onto the query (e.g. {plugin: registration.cfear, params: {dof: 3, "
                   "cost: p2d}}).");
    s.addComponentList("quality", Role::Quality, {"quality.cfear"},
                       "Alignment-quality measures evaluated at the registered pose (inputs of the alignment classifier).");
    s.addComponent("alignment_classifier", Role::Classifier, "",
                   "Logistic regression over the quality measures; its linear score is d_align. none: d_align = 0.");
    s.addComponent("verifier", Role::Classifier, "",
                   "Logistic regression over [d_odom, d_sc, d_align] (names as its model says). none: accept nothing "
                   "(collect candidates for training).");
    s.add("threshold", 0.9, "", "A candidate is accepted when the verifier's probability exceeds this (y_th).").range(0.0, 1.0);
    s.add("require_converged", true, "", "Reject candidates whose registration did not converge.");
    s.add("require_valid_measures", true, "",
          "Reject candidates a quality plugin flags as degenerate (CFEAR: no correspondence; CorAl: overlap below "
          "min_overlap): a zero cost over nothing must not read as a perfect alignment.");
    s.add("max_yaw_disagreement_deg", 0.0, "deg",
          "Odometry consistency gate (not in TBV; 0 = off): reject a candidate whose registered relative yaw differs "
          "from the odometry's by more than this plus yaw_drift_deg_per_100m per 100 m travelled between the two "
          "keyframes. The disagreement is recorded as the measure yaw_disagreement_deg either way.")
        .min(0.0);
    s.add("yaw_drift_deg_per_100m", 2.0, "deg/100m",
          "Yaw drift of the odometry the gate allows for, per 100 m travelled between query and candidate.")
        .min(0.0);
    return s;
  }

  void configure(const Params& p, Context& ctx) override {
    ctx_ = &ctx;
    const auto dcfg = scancontext::descriptorConfigFromParams(p);
    const auto rcfg = scancontext::retrievalConfigFromParams(p);
    descriptor_ = std::make_unique<scancontext::ScanContextDescriptor>(dcfg);
    retriever_ = std::make_unique<scancontext::LoopRetriever>(*descriptor_, rcfg);
    submap_size_ = static_cast<std::size_t>(p.getInt("keyframes"));
    augment_ = !dcfg.augmentation_offsets_m.empty();
    threshold_ = p.getDouble("threshold");
    require_converged_ = p.getBool("require_converged");
    require_valid_measures_ = p.getBool("require_valid_measures");
    max_yaw_disagreement_deg_ = p.getDouble("max_yaw_disagreement_deg");
    yaw_drift_deg_per_100m_ = p.getDouble("yaw_drift_deg_per_100m");
    const auto reg = p.getComponent("registration");
    if (reg.plugin.empty()) throw std::invalid_argument("'registration' must name a registration plugin");
    registration_ = ctx.create<Registration>(reg.plugin, Role::Registration, reg.params_yaml);
    for (const auto& q : p.getComponents("quality")) qualities_.push_back(ctx.create<Quality>(q.plugin, Role::Quality, q.params_yaml));
    const auto align = p.getComponent("alignment_classifier");
    if (!align.plugin.empty()) alignment_ = ctx.create<Classifier>(align.plugin, Role::Classifier, align.params_yaml);
    const auto ver = p.getComponent("verifier");
    if (!ver.plugin.empty()) verifier_ = ctx.create<Classifier>(ver.plugin, Role::Classifier, ver.params_yaml);
    else ctx.log(LogLevel::Info, "no verifier configured: every candidate is recorded and rejected");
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
    while (submap_.size() > submap_size_) submap_.pop_front();
    const std::vector<std::shared_ptr<const Keyframe>> submap(submap_.begin(), submap_.end());
    scancontext::ScanContext sc = descriptor_->compute(submap);
    const Eigen::Vector3d position = kf->T_world_base.translation();

    // Origin augmentation (spinning radar, TBV): queries with the origin shifted laterally; the
    // database keeps the unshifted descriptor.
    const auto candidates = augment_ ? retriever_->query(descriptor_->computeAugmented(submap), position,
                                                         kf->distance_travelled_m)
                                     : retriever_->query(sc, position, kf->distance_travelled_m);
    ctx_->count("queries");
    std::optional<LoopConstraint> best;
    int rank = 0;
    for (const auto& c : candidates) {
      auto it = keyframes_.find(c.keyframe_id);
      if (it == keyframes_.end()) continue;
      LoopCandidate record = judge(*kf, *it->second, c, rank++);
      if (record.accepted && (!best || record.probability > best->probability)) {
        LoopConstraint l;
        l.from_id = kf->id;
        l.to_id = c.keyframe_id;
        l.stamp_ns = kf->stamp_ns;
        l.T_from_to = record.T_query_candidate;
        l.probability = record.probability;
        best = l;
      }
      out.emit(1, makeMessage(kf->stamp_ns, std::move(record)));
    }
    if (best) {
      ctx_->count("loops_accepted");
      out.emit(0, makeMessage(kf->stamp_ns, *best));
    }
    retriever_->add(std::move(sc), position, kf->distance_travelled_m);
  }

 private:
  static AlignmentInput inputOf(const Keyframe& kf) {
    AlignmentInput in;
    in.surface_points = kf.surface_points;
    in.cloud = kf.cloud;
    return in;
  }

  // Registration, measures, alignment score and verification of one candidate.
  LoopCandidate judge(const Keyframe& query, const Keyframe& candidate, const scancontext::LoopCandidate& c, int rank) {
    ctx_->count("loop_candidates");
    LoopCandidate r;
    r.query_id = query.id;
    r.candidate_id = candidate.id;
    r.query_stamp_ns = query.stamp_ns;
    r.candidate_stamp_ns = candidate.stamp_ns;
    r.rank = rank;
    // The retrieval guess lives in levelled frames; registration works in the keyframes' base
    // frames, so the tilt of both keyframes is put back around the yaw guess.
    const Eigen::Isometry3d Lq(query.levelling), Lc(candidate.levelling);
    const Eigen::Isometry3d guess = Lq.inverse() * c.T_query_candidate * Lc;
    const AlignmentInput src = inputOf(candidate), tgt = inputOf(query);
    const RegistrationResult reg = registration_->align(src, tgt, guess);
    r.registration_converged = reg.converged;
    r.T_query_candidate = reg.T_target_source;

    std::map<std::string, double> measures;
    measures["d_sc"] = c.d_sc;
    measures["d_odom"] = c.d_odom;
    measures["joint_cost"] = c.joint_cost;
    measures["registration_cost"] = reg.final_cost;
    measures["registration_correspondences"] = reg.correspondences;
    bool measures_valid = true;
    for (const auto& q : qualities_) {
      const QualityMeasures m = q->evaluate(src, tgt, reg.T_target_source);
      measures_valid = measures_valid && m.valid;
      for (const auto& [k, v] : m.values) measures[k] = v;
    }
    measures["d_align"] = alignment_ ? alignment_->score(select(*alignment_, measures)) : 0.0;
    if (verifier_) r.probability = verifier_->probability(select(*verifier_, measures));
    measures["measures_valid"] = measures_valid ? 1.0 : 0.0;
    // Yaw of the registered relative pose against the odometry's, about the query's z axis.
    const Eigen::Isometry3d T_odom_qc = query.T_world_base.inverse() * candidate.T_world_base;
    const Eigen::Matrix3d dR = T_odom_qc.linear().transpose() * reg.T_target_source.linear();
    const double yaw_disagreement_deg = std::abs(std::atan2(dR(1, 0), dR(0, 0))) * 180.0 / M_PI;
    measures["yaw_disagreement_deg"] = yaw_disagreement_deg;
    const double travelled_m = std::abs(query.distance_travelled_m - candidate.distance_travelled_m);
    const bool odometry_consistent =
        max_yaw_disagreement_deg_ <= 0.0 ||
        yaw_disagreement_deg <= max_yaw_disagreement_deg_ + yaw_drift_deg_per_100m_ * travelled_m / 100.0;
    if (!odometry_consistent) ctx_->count("candidates_inconsistent_with_odometry");
    r.accepted = verifier_ && r.probability > threshold_ && (reg.converged || !require_converged_) &&
                 (measures_valid || !require_valid_measures_) && odometry_consistent;
    if (!measures_valid) ctx_->count("candidates_with_invalid_measures");
    for (const auto& [k, v] : measures) r.features.emplace_back(k, v);
    return r;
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
  std::unique_ptr<scancontext::ScanContextDescriptor> descriptor_;
  std::unique_ptr<scancontext::LoopRetriever> retriever_;
  std::shared_ptr<Registration> registration_;
  std::vector<std::shared_ptr<Quality>> qualities_;
  std::shared_ptr<Classifier> alignment_, verifier_;
  std::map<std::int64_t, std::shared_ptr<const Keyframe>> keyframes_;
  std::deque<std::shared_ptr<const Keyframe>> submap_;
  std::size_t submap_size_ = 1;
  bool augment_ = false;
  double threshold_ = 0.9;
  bool require_converged_ = true;
  bool require_valid_measures_ = true;
  double max_yaw_disagreement_deg_ = 0.0;
  double yaw_drift_deg_per_100m_ = 2.0;
};

}  // namespace

RSLAM_PLUGIN(TbvLoopNode, "loop.tbv", "1.0.0",
             "TBV loop closure: ScanContext + odometry retrieval, registration, introspective verification")
