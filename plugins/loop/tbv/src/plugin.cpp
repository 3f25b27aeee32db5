// loop.tbv — the loop-closure node of TBV SLAM as the 4D-radar paper adapts it. For each new
// keyframe: a place descriptor (the `descriptor` component, ScanContext by default) of the last
// `keyframes` keyframes (levelled, in the newest one's frame) → retrieval of the top-k candidates
// by d_sc + d_odom (odometry coupling; d_sc is the descriptor's distance) → registration of each
// candidate onto the query from the descriptor's yaw guess → alignment-quality measures → the
// alignment classifier's linear score d_align → the verifier's probability over
// [d_odom, d_sc, d_align] → the best candidate above `threshold` becomes a loop constraint.
// Every candidate, accepted or not, is emitted on `candidates` (the runtime writes loops.csv).
// Without a verifier nothing is accepted: that is the mode for collecting verifier training data.
// The judging arithmetic, submaps included, is the static library rslam_loop_tbv
// (rslam/loop/tbv_judging.hpp), tested without the runtime; this file is the node and its
// parameters.
#include <rslam/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <limits>
#include <optional>
#include <set>

#include "rslam/loop/place_retrieval.hpp"
#include "rslam/loop/tbv_judging.hpp"
#include "rslam/param_binding.hpp"

namespace {

using namespace rslam;

class TbvLoopNode : public LoopDetector {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    const TbvLoopNode defaults{};
    descriptorBinding().declare(s, defaults);
    loop::addRetrievalParams(s);
    binding().declare(s, defaults);
    return s;
  }

  // The descriptor leads the schema, before the retrieval parameters (loop::addRetrievalParams,
  // which PlaceRetriever reads itself), so it has a binding of its own.
  static const ParamBinding<TbvLoopNode>& descriptorBinding() {
    static const ParamBinding<TbvLoopNode> bound = [] {
      ParamBinding<TbvLoopNode> b;
      b.addComponent(
          "descriptor", [](auto& o) -> auto& { return o.descriptor_spec_; }, Role::Descriptor,
          "Place descriptor of the query submap and of every database entry; its key pre-filters, its "
          "compare() gives d_sc and the yaw guess (e.g. {plugin: descriptor.scancontext, params: {rings: 20}}).");
      return b;
    }();
    return bound;
  }

  // Every other parameter, components included, bound once to the member it sets
  // (rslam/param_binding.hpp); the default is the member's initial value.
  static const ParamBinding<TbvLoopNode>& binding() {
    static const ParamBinding<TbvLoopNode> bound = [] {
      ParamBinding<TbvLoopNode> b;
      addJudgingComponents(b);
      b.add(
           "keyframes", [](auto& o) -> auto& { return o.submap_spec_.keyframes; }, "",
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
           "max_yaw_disagreement_deg", [](auto& o) -> auto& { return o.gates_.max_yaw_disagreement_deg; }, "deg",
           "Odometry consistency gate (not in TBV; 0 = off): reject a candidate whose registered relative yaw differs "
           "from the odometry's by more than this plus yaw_drift_deg_per_100m per 100 m travelled between the two "
           "keyframes. The disagreement is recorded as the measure yaw_disagreement_deg either way.")
          .min(0.0);
      b.add(
           "yaw_drift_deg_per_100m", [](auto& o) -> auto& { return o.gates_.yaw_drift_deg_per_100m; }, "deg/100m",
           "Yaw drift of the odometry the gate allows for, per 100 m travelled between query and candidate.")
          .min(0.0);
      b.add(
           "degenerate_max_travelled_m", [](auto& o) -> auto& { return o.gates_.degenerate_max_travelled_m; }, "m",
           "0 = off. Otherwise a candidate whose registration reported a translation direction unobservable (a "
           "tunnel's axis) is rejected when query and candidate are more than this far apart along the path: along "
           "that direction only the odometry says where the two keyframes are, and it drifts with distance travelled. "
           "Choose it as the error a loop may have divided by the odometry's drift (4 m / 7 % ≈ 50 m). Counted as "
           "candidates_degenerate_beyond_odometry.")
          .min(0.0);
      b.add(
           "submap_distance_m", [](auto& o) -> auto& { return o.submap_spec_.distance_m; }, "m",
           "0: descriptors and registration use `keyframes` keyframes. > 0: they use every keyframe of the last this "
           "many metres travelled (a forward-looking radar's submap then reaches behind the vehicle, which is what an "
           "opposite-direction pass sees ahead).")
          .min(0.0);
      b.add(
           "submap_voxel_m", [](auto& o) -> auto& { return o.submap_spec_.voxel_m; }, "m",
           "Submaps (submap_distance_m > 0): surface points thinned to one per voxel of this size before registration.")
          .min(0.0);
      addEdgeParams(b);
      return b;
    }();
    return bound;
  }

  // The plugins that judge a retrieved candidate: registration, quality measures, classifiers.
  static void addJudgingComponents(ParamBinding<TbvLoopNode>& b) {
    b.addComponent(
        "registration", [](auto& o) -> auto& { return o.registration_spec_; }, Role::Registration,
        "Registers each candidate keyframe onto the query (e.g. {plugin: registration.cfear, params: {dof: 3, "
        "cost: p2d}}).");
    b.addComponentList(
        "quality", [](auto& o) -> auto& { return o.quality_specs_; }, Role::Quality,
        "Alignment-quality measures evaluated at the registered pose (inputs of the alignment classifier).");
    b.addComponent(
        "alignment_classifier", [](auto& o) -> auto& { return o.alignment_spec_; }, Role::Classifier,
        "Logistic regression over the quality measures; its linear score is d_align. none: d_align = 0.");
    b.addComponent(
        "verifier", [](auto& o) -> auto& { return o.verifier_spec_; }, Role::Classifier,
        "Logistic regression over [d_odom, d_sc, d_align] (names as its model says). none: accept nothing "
        "(collect candidates for training).");
  }

  // Which candidates a node judges and where an accepted loop's edge goes (direction, guesses,
  // along-axis prior, re-anchoring, facing edges).
  static void addEdgeParams(ParamBinding<TbvLoopNode>& b) {
    b.addChoice(
        "direction", [](auto& o) -> auto& { return o.direction_; },
        std::vector<std::pair<std::string, Direction>>{
            {"any", Direction::Any}, {"same", Direction::Same}, {"opposite", Direction::Opposite}},
        "Which candidates are judged, by the odometry's relative yaw between query and candidate: any; same (below "
        "90 deg); opposite (above 90 deg). Lets one node specialise, with its own models, in opposite-direction "
        "revisits.");
    b.add(
         "opposite_min_yaw_deg", [](auto& o) -> auto& { return o.opposite_min_yaw_deg_; }, "deg",
         "opposite_edge: facing — choose only facing keyframes whose odometry yaw relative to the query exceeds "
         "this (90 = any opposite-direction keyframe). The facing edge assumes two passes along one tunnel; at a "
         "junction turn (100-140 deg) the facing pair's views cross at an angle and share less than they seem to. "
         "Such a candidate, verified, still anchors the along-axis prior (along_axis_prior: anchored).")
        .range(90.0, 180.0);
    b.add(
         "facing_min_overlap", [](auto& o) -> auto& { return o.facing_min_overlap_; }, "",
         "opposite_edge: facing — least fraction of the query keyframe's points within facing_radius_m of the chosen "
         "keyframe's points under the registered pose; no keyframe of the candidate's submap reaches it: rejected.")
        .range(0.0, 1.0);
    b.add(
         "facing_axis_margin_m", [](auto& o) -> auto& { return o.facing_axis_margin_m_; }, "m",
         "opposite_edge: facing — 0 = off. Otherwise, when the registration had an unobservable translation, each "
         "keyframe's overlap is also estimated with the query moved this far either way along it, and the least of "
         "the three counts: the edge goes to the keyframe whose shared view survives that much error of the loop's "
         "position along the axis (which only the odometry or the estimate knows).")
        .min(0.0);
    b.add(
         "facing_target_separation_m", [](auto& o) -> auto& { return o.facing_target_separation_m_; }, "m",
         "opposite_edge: facing — 0 = the keyframe with the largest overlap. Otherwise, of the keyframes whose overlap "
         "reaches facing_min_overlap (under facing_axis_margin_m), the one whose distance from the query under the "
         "loop's pose is nearest this: two radars facing each other share a view over a window of separations, and "
         "the best-overlapping pair lies near its far end, where an along-axis error the margin does not cover "
         "leaves the pair's view.")
        .min(0.0);
    b.add(
         "facing_max_separation_m", [](auto& o) -> auto& { return o.facing_max_separation_m_; }, "m",
         "opposite_edge: facing — 0 = no limit. Otherwise no keyframe farther than this from the query under the "
         "loop's pose is chosen: beyond it two facing views share too little to be one place (in the simulated mine "
         "the ground-truth overlap of facing pairs falls below 30 % past about 14 m).")
        .min(0.0);
    b.add(
         "facing_min_separation_m", [](auto& o) -> auto& { return o.facing_min_separation_m_; }, "m",
         "opposite_edge: facing — 0 = no limit. Otherwise no keyframe nearer than this to the query under the "
         "loop's pose is chosen: two radars facing each other from a few metres look past each other, so their "
         "views share little even when the pose is right (in the simulated mine fewer than 27 % of facing pairs "
         "under 5 m apart share 30 % of their view, half or more from 5 m on).")
        .min(0.0);
    b.add(
         "facing_radius_m", [](auto& o) -> auto& { return o.facing_radius_m_; }, "m",
         "opposite_edge: facing — neighbour radius of that overlap estimate.")
        .min(0.01);
    b.add(
        "along_axis_from_odometry", [](auto& o) -> auto& { return o.along_axis_from_odometry_; }, "",
        "Along the translation directions the registration reported unobservable (a tunnel's axis) the loop's "
        "relative pose is the odometry's, not the registration guess's: the only estimate of the position along a "
        "uniform tunnel the system has.");
    b.addChoice(
        "along_axis_prior", [](auto& o) -> auto& { return o.prior_; },
        std::vector<std::pair<std::string, AlongAxisPrior>>{{"odometry", AlongAxisPrior::Odometry},
                                                            {"estimate", AlongAxisPrior::Estimate},
                                                            {"anchored", AlongAxisPrior::Anchored}},
        "Where the relative pose of query and candidate comes from along the unobservable directions "
        "(along_axis_from_odometry) and for reanchoring: odometry (the keyframes' odometry poses: over a long loop "
        "the odometry's drift along a tunnel, 1-2 % of the path), estimate (the poses on the `estimate` input, "
        "fed back from an incremental pose graph (optimizer.ceres_pose_graph mode: incremental, `feedback: "
        "[graph.estimate]`), which earlier loops corrected; the query and keyframes newer than the last estimate "
        "are chained onto it by odometry; without any estimate yet: odometry, counted as "
        "priors_from_odometry) or anchored (the odometry chained through this node's accepted loop whose "
        "registration observed every translation — an anchor, e.g. at a junction — nearest along both passes: "
        "odometry from the query to the anchor's query, the anchor's registered pose, odometry from the anchor's "
        "candidate to the candidate; its error grows with that path only, not with the whole loop. A candidate "
        "with an unobservable translation and no anchor within anchor_max_path_m is rejected, counted as "
        "candidates_beyond_anchor_reach; loops.csv records the path as anchor_path_m, -1 without an anchor). "
        "Registration guesses and measures stay the odometry's either way, so verifier models trained without "
        "feedback still apply.");
    b.add(
         "anchor_min_translation_fraction", [](auto& o) -> auto& { return o.anchor_min_translation_fraction_; }, "",
         "along_axis_prior: anchored — an accepted loop becomes an anchor only when its weakest translation "
         "direction holds at least this fraction of the translation information (loops.csv: "
         "reg_translation_min_fraction; the registration's degeneracy_threshold is the least it can be): a loop "
         "barely observed along the tunnel can be metres off there and would carry that to every loop it anchors.")
        .range(0.0, 1.0);
    b.add(
         "anchor_max_yaw_disagreement_deg", [](auto& o) -> auto& { return o.anchor_max_yaw_disagreement_deg_; }, "deg",
         "along_axis_prior: anchored — 0 = off. Otherwise a candidate with an anchor within anchor_max_path_m is "
         "rejected when its registered yaw disagrees with the anchored prior's by more than this plus "
         "yaw_drift_deg_per_100m per 100 m of the anchor's path (counted as candidates_inconsistent_with_anchor; "
         "loops.csv: anchor_yaw_disagreement_deg): the odometry's yaw drifted over that path only, so the check "
         "is tighter than max_yaw_disagreement_deg over the whole loop.")
        .min(0.0);
    b.add(
         "anchor_max_path_m", [](auto& o) -> auto& { return o.anchor_max_path_m_; }, "m",
         "along_axis_prior: anchored — the longest path (odometry from the query to the anchor's query plus from the "
         "anchor's candidate to the candidate) over which the anchored prior is trusted: the odometry drifts about "
         "1 % of it along a tunnel, and a facing edge stays true for a few metres of error.")
        .min(0.0);
    b.add(
         "anchor_max_prior_error_m", [](auto& o) -> auto& { return o.anchor_max_prior_error_m_; }, "m",
         "along_axis_prior: anchored — 0 = off. Otherwise the reach is measured in the run: each new anchor is "
         "compared with the prior the earlier anchors give for it, and where that prior spans at least "
         "anchor_drift_min_path_m of path, their translation difference over that path is a measured error rate "
         "of the anchored prior (the largest so far is kept: an odometry that drifts shows it between anchors); "
         "the anchored prior is then trusted up to this error, i.e. over at most this / rate of path (and never "
         "beyond anchor_max_path_m). loops.csv: anchor_reach_m, the reach a candidate was judged under; counted as "
         "anchor_drift_measurements.")
        .min(0.0);
    b.add(
         "anchor_drift_min_path_m", [](auto& o) -> auto& { return o.anchor_drift_min_path_m_; }, "m",
         "anchor_max_prior_error_m — the shortest path between two anchors that measures the prior's error rate: "
         "over shorter paths a registration's own error (decimetres) would read as drift.")
        .min(0.0);
    b.add(
        "anchor_deferred", [](auto& o) -> auto& { return o.anchor_deferred_; }, "",
        "along_axis_prior: anchored — a candidate the verifier and the gates accept but that is rejected only "
        "because no anchor lies within anchor_max_path_m is kept, and judged again under each later anchor that "
        "brings it within reach (the anchored prior chains the odometry through an anchor either way along the "
        "passes): the anchor's yaw gate, the edge's placement and the facing search as for any candidate. If it "
        "then holds, its query gets the loop late (at most one per query; the highest probability of its held "
        "candidates) and its record takes the place of the rejected one (loops.csv: decided_after_s, how long "
        "after its query the decision came). Kept until no later anchor can reach it. Counted as "
        "candidates_deferred and deferred_accepted. Such a loop is not moved by reanchor_on_estimate.");
    b.add(
         "anchor_fallback_after_m", [](auto& o) -> auto& { return o.anchor_fallback_after_m_; }, "m",
         "anchor_deferred (without it nothing waits and this has no effect) — 0 = off. Otherwise a deferred candidate "
         "that no anchor has brought within reach by the "
         "time the vehicle has travelled this far past its query is judged once more with the pose graph's current "
         "estimate as the prior along the axis (the `estimate` input, e.g. `feedback: [graph.estimate]`; the "
         "odometry where no estimate has arrived, counted as fallback_priors_from_odometry): the edge placed and the "
         "facing search under that prior, as for any candidate; the odometry gates it passed when judged still "
         "hold. A route on which no junction registration is ever verified has no anchor, and without this its "
         "opposite-direction candidates wait to the end (fresh seed 389, session 24: 959 verified, none closed). "
         "The edge's information along the unobservable axis is the registration's (near zero): the loop ties the "
         "passes across the axis only. Such a loop is neither an anchor nor moved by reanchor_on_estimate; a later "
         "anchor still decides the candidates the fallback placed no edge for. Counted as deferred_fallback_judged "
         "and deferred_fallback_accepted; loops.csv: fallback_prior 1 (with decided_after_s).")
        .min(0.0);
    b.add(
        "anchor_fallback_at_end", [](auto& o) -> auto& { return o.anchor_fallback_at_end_; }, "",
        "anchor_fallback_after_m — when the input ends, every candidate still waiting is judged under the last "
        "estimate, however recent its query: no anchor can come any more, and without this the queries of a "
        "route's last anchor_fallback_after_m get no fallback loop (the loops go to the graph's final "
        "optimisation, stamped with the last keyframe).");
    b.add(
        "anchor_prior_rescaled", [](auto& o) -> auto& { return o.anchor_prior_rescaled_; }, "",
        "along_axis_prior: anchored — both odometry pieces of the anchored prior (and of the prior-error "
        "measurement, anchor_max_prior_error_m) are re-integrated with the newest keyframe's velocity scale "
        "(Keyframe::velocity_scale: an odometry that calibrates its Doppler scale online moves it along the run) "
        "instead of chaining the keyframe poses, each integrated with the estimate of its own time. A constant "
        "scale error cancels between the two passes; one that changed between their times does not (over "
        "hundreds of metres of anchor path a 1 % change is metres along a tunnel). No effect when the odometry's "
        "scale never changes.");
    b.add(
        "reanchor_opposite", [](auto& o) -> auto& { return o.reanchor_opposite_; }, "",
        "opposite_edge: facing — reanchor an opposite-direction loop too (reanchor_distance_m > 0): the facing "
        "keyframe is searched in the submap ending at the keyframe nearest the query instead of at the retrieved "
        "one. Meant with along_axis_prior: estimate; with the odometry's prior it only moves the edge by the "
        "odometry's drift.");
    b.add(
        "reanchor_on_estimate", [](auto& o) -> auto& { return o.reanchor_on_estimate_; }, "",
        "Needs reanchor_distance_m > 0 and the `estimate` input. An accepted loop whose registration had an "
        "unobservable translation rests on a prior along that axis; whenever a new estimate arrives its edge is "
        "placed again (loopPose, reanchoring — following the estimate up to 3 reanchor_distance_m along the path "
        "from the retrieved keyframe —, for opposite_edge: facing the facing search) under the estimate's "
        "relative pose, whatever along_axis_prior judged it under, and if it lands on another keyframe it goes out "
        "again replacing the old edge (LoopConstraint::replaces_to_id; the graph moves that edge). loops.csv shows "
        "where each loop ended, loop_revisions.csv the records replaced, metrics.json loops.moved_edges the "
        "dangerous failures had no edge moved.");
    b.add(
         "consistency_window_m", [](auto& o) -> auto& { return o.consistency_.window_m; }, "m",
         "0 = off. Otherwise an accepted candidate must agree with this node's loops whose queries lie within this "
         "path before its own (pairwise consistency, PCM-like): each such loop chained with the odometry on both "
         "passes predicts the new loop's relative pose; with at least consistency_min_loops of them and fewer "
         "than half agreeing within consistency_tolerance_m + consistency_drift_per_m per metre of odometry "
         "chained, the candidate is rejected (candidates_inconsistent_with_recent_loops; the features "
         "recent_loops_comparable, recent_loops_consistent). Along a tunnel a registration can lock onto the "
         "wrong stretch, or keep a prior metres off, with every other measure of a good loop. Edges moved later "
         "(reanchor_on_estimate) and deferred loops are not judged again. Use it with consistency_contenders "
         "(as tbv_mine.yaml does): alone, loops that rest on one prior along a tunnel's axis agree because they "
         "share it, and in the simulated mine such a run outvoted the right loops after it (docs/results.md, "
         "session 23).")
        .min(0.0);
    b.add(
         "consistency_tolerance_m", [](auto& o) -> auto& { return o.consistency_.tolerance_m; }, "m",
         "consistency_window_m: disagreement in translation allowed between a loop and a recent loop's "
         "prediction of it before any odometry is chained.")
        .min(0.0);
    b.add(
         "consistency_drift_per_m", [](auto& o) -> auto& { return o.consistency_.drift_per_m; }, "",
         "consistency_window_m: disagreement allowed per metre of odometry chained between the two loops "
         "(both passes; TBV's odom_sigma is 0.05).")
        .min(0.0);
    b.add(
         "consistency_min_loops", [](auto& o) -> auto& { return o.consistency_.min_loops; }, "",
         "consistency_window_m: with fewer recent loops to compare with, a candidate is not judged (one loop "
         "against one cannot say which is wrong).")
        .range(1, 1000);
    b.add(
        "consistency_contenders", [](auto& o) -> auto& { return o.consistency_.contenders; }, "",
        "consistency_window_m: a candidate the check rejects stays a contender while its query lies within the "
        "window: a later candidate it agrees with counts it as support against the recent loops that disagree, "
        "and one that passes only so (most of the recent loops disagreeing with it) accepts its supporting "
        "contenders late (per query the most probable; contenders_accepted, their records with "
        "decided_after_s). Without, the loops accepted first outvote "
        "every later one within the window, right or wrong; with, a run of rejected loops that agree with each "
        "other wins once it outnumbers them there. The loops they outvote stay; those resting on a prior "
        "move with later estimates (reanchor_on_estimate). A contender accepted late is not an anchor "
        "(along_axis_prior: anchored).");
    b.add(
         "moved_edge_min_change_m", [](auto& o) -> auto& { return o.moved_edge_min_change_m_; }, "m",
         "reanchor_on_estimate: an edge is placed again only when the estimate has moved its query and candidate "
         "relative to each other by more than this since it was last placed (the facing search is the costly part; "
         "keyframes are about 1 m apart).")
        .min(0.0);
    b.add(
         "reanchor_distance_m", [](auto& o) -> auto& { return o.reanchor_distance_m_; }, "m",
         "0 = off. Otherwise a loop whose registration had an unobservable translation goes to the keyframe within "
         "this path distance of the retrieved one that lies nearest the query under the loop's relative pose: in a "
         "uniform tunnel retrieval cannot tell neighbours along the axis apart, the odometry can.")
        .min(0.0);
    b.add(
         "reanchor_steps", [](auto& o) -> auto& { return o.reanchor_steps_; }, "",
         "reanchor_distance_m: how many reach-lengths a newly accepted loop's edge may follow its relative pose "
         "along the path (each step goes to the keyframe nearest the query within reanchor_distance_m of the "
         "last). 1 = within reach of the retrieved keyframe only: a candidate retrieved more than "
         "reanchor_distance_m from the query's place, but registered right, keeps an edge between keyframes "
         "metres apart. Edges placed again under an estimate (reanchor_on_estimate) always follow up to 3.")
        .range(1, 10);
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
  }

  void configure(const Params& p, Context& ctx) override {
    ctx_ = &ctx;
    descriptorBinding().readInto(p, *this);
    if (descriptor_spec_.plugin.empty()) throw std::invalid_argument("'descriptor' must name a descriptor plugin");
    descriptor_ = ctx.create<Descriptor>(descriptor_spec_.plugin, descriptor_spec_.params_yaml);
    retriever_ = std::make_unique<loop::PlaceRetriever>(*descriptor_, loop::retrievalConfigFromParams(p));
    binding().readInto(p, *this);
    if (reanchor_on_estimate_ && !(reanchor_distance_m_ > 0.0))
      throw std::invalid_argument(
          "reanchor_on_estimate needs reanchor_distance_m > 0 (only reanchored edges rest on a prior that can "
          "move)");
    if (facing_edge_ && !(submap_spec_.distance_m > 0.0))
      throw std::invalid_argument(
          "opposite_edge: facing needs submap_distance_m > 0 (the facing keyframe is the oldest "
          "of the candidate's submap)");
    if (registration_spec_.plugin.empty())
      throw std::invalid_argument("'registration' must name a registration plugin");
    registration_ = ctx.create<Registration>(registration_spec_.plugin, registration_spec_.params_yaml);
    for (const auto& q : quality_specs_) qualities_.push_back(ctx.create<Quality>(q.plugin, q.params_yaml));
    if (!alignment_spec_.plugin.empty())
      alignment_ = ctx.create<Classifier>(alignment_spec_.plugin, alignment_spec_.params_yaml);
    if (!verifier_spec_.plugin.empty())
      verifier_ = ctx.create<Classifier>(verifier_spec_.plugin, verifier_spec_.params_yaml);
    else
      ctx.log(LogLevel::Info, "no verifier configured: every candidate is recorded and rejected");
  }

  // The estimate of the last keyframe's optimisation arrives after that keyframe: edges move once more.
  void finish(Emitter& out) override {
    if (estimate_changed_ && reanchor_on_estimate_) moveEdges(out);
    estimate_changed_ = false;
    // No anchor comes after the input: what still waits is judged under the last estimate.
    if (anchor_fallback_at_end_ && anchor_fallback_after_m_ > 0.0 && !by_stamp_.empty()) {
      std::map<std::int64_t, std::pair<Judged, const Keyframe*>> best;
      const Keyframe& last = *by_stamp_.rbegin()->second;
      const std::set<std::int64_t> by_fallback = fallbackDeferred(last, best, true);
      emitDeferred(last, best, by_fallback, out);
    }
  }

  std::vector<PortSpec> inputs() const override {
    return {{"keyframe", DataKind::Keyframe, "odometry keyframes with their cloud and surface points"},
            {"estimate", DataKind::Pose,
             "optional feedback: current optimised keyframe poses (along_axis_prior: estimate), e.g. "
             "`feedback: [graph.estimate]`",
             true}};
  }
  std::vector<PortSpec> outputs() const override {
    return {{"loop", DataKind::Loop, "accepted loop constraints (at most one per keyframe)"},
            {"candidates", DataKind::LoopCandidate, "every candidate judged, with its features and decision"}};
  }

  void process(std::size_t port, const Message& msg, Emitter& out) override {
    if (port == 1) {
      const PoseEstimate& e = *msg.get<PoseEstimate>();
      estimates_[e.stamp_ns] = e.T_world_base;
      estimate_changed_ = true;
      return;
    }
    if (estimate_changed_ && reanchor_on_estimate_) moveEdges(out);
    estimate_changed_ = false;
    auto kf = msg.share<Keyframe>();
    keyframes_[kf->id] = kf;
    rescaled_odometry_.add(*kf);
    by_stamp_[kf->stamp_ns] = kf.get();
    submap_.push_back(kf);
    if (submap_spec_.distance_m > 0.0) {
      while (submap_.size() > 1 &&
             kf->distance_travelled_m - submap_.front()->distance_travelled_m > submap_spec_.distance_m)
        submap_.pop_front();
    } else {
      while (submap_.size() > static_cast<std::size_t>(submap_spec_.keyframes)) submap_.pop_front();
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
    std::optional<std::size_t> best_movable;
    std::optional<AlignmentInput> query_input;
    int rank = 0;
    for (const auto& c : candidates) {
      auto it = keyframes_.find(c.keyframe_id);
      if (it == keyframes_.end()) continue;
      if (!directionSelected(*kf, *it->second)) {
        ctx_->count("candidates_other_direction");
        continue;
      }
      // Built once per query, for every candidate.
      if (!query_input) query_input = loop::alignmentInput(keyframes_, *kf, submap_spec_);
      Judged judged = judge(*kf, *query_input, *it->second, c, rank++);
      LoopCandidate& record = judged.record;
      if (record.accepted && (!best || record.probability > best->probability)) {
        best = loopOf(*kf, judged);
        best_movable = judged.movable;
      }
      out.emit(1, makeMessage(kf->stamp_ns, std::move(record)));
    }
    if (best) {
      ctx_->count("loops_accepted");
      out.emit(0, makeMessage(kf->stamp_ns, *best));
      if (best_movable) movable_[*best_movable].is_loop = true;
      rememberLoop(*kf, *best);
      queries_with_loop_.insert(kf->id);
    }
    if (consistency_.contenders) acceptContenders(*kf, out);
    if (anchor_deferred_) resolveDeferred(*kf, out);
    retriever_->add(std::move(stored), position, kf->distance_travelled_m);
  }

 private:
  enum class Direction { Any, Same, Opposite };
  enum class AlongAxisPrior { Odometry, Estimate, Anchored };

  bool directionSelected(const Keyframe& query, const Keyframe& candidate) const {
    if (direction_ == Direction::Any) return true;
    return loop::oppositeDirection(query, candidate) == (direction_ == Direction::Opposite);
  }

  struct Judged {
    LoopCandidate record;
    Eigen::Matrix<double, 6, 6> edge_information = Eigen::Matrix<double, 6, 6>::Zero();
    std::optional<std::size_t> movable;  // its entry in movable_ (reanchor_on_estimate)
  };

  // Registration, measures, alignment score and verification of one candidate, then where its
  // edge goes: judge → registrationMeasures, odometry gates, loopPose, reanchor, faceOpposite
  // (the arithmetic in rslam/loop/tbv_judging.hpp).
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
    const AlignmentInput src = loop::alignmentInput(keyframes_, candidate, submap_spec_);
    const RegistrationResult reg = registration_->align(src, tgt, guess);
    r.registration_converged = reg.converged;
    r.T_query_candidate = reg.T_target_source;

    std::map<std::string, double> measures = loop::registrationMeasures(c, reg);
    bool measures_valid = true;
    for (const auto& q : qualities_) {
      const QualityMeasures m = q->evaluate(src, tgt, reg.T_target_source);
      measures_valid = measures_valid && m.valid;
      for (const auto& [k, v] : m.values) measures[k] = v;
    }
    measures["d_align"] = alignment_ ? alignment_->score(loop::classifierFeatures(*alignment_, measures)) : 0.0;
    if (verifier_) r.probability = verifier_->probability(loop::classifierFeatures(*verifier_, measures));
    measures["measures_valid"] = measures_valid ? 1.0 : 0.0;
    const bool consistent = passesOdometryGates(query, candidate, T_odom_qc, reg, measures);
    r.accepted = verifier_ && r.probability > threshold_ && (reg.converged || !require_converged_) &&
                 (measures_valid || !require_valid_measures_) && consistent;
    if (!measures_valid) ctx_->count("candidates_with_invalid_measures");
    if (reg.conditioning.degenerate()) ctx_->count("candidates_degenerate");
    Eigen::Isometry3d T_prior_qc = priorRelativePose(query, candidate, T_odom_qc);
    bool deferrable = false;  // accepted but for the want of an anchor within reach (anchor_deferred)
    if (prior_ == AlongAxisPrior::Anchored) {
      const loop::AnchoredPrior a = loop::anchoredPrior(anchors_, query, candidate, rescaledOdometry());
      r.features.emplace_back("anchor_path_m", a.found ? a.path_m : -1.0);
      if (anchor_max_prior_error_m_ > 0.0) r.features.emplace_back("anchor_reach_m", anchorReach());
      const bool needs_prior = reg.conditioning.analysed && reg.conditioning.unobservable_translation > 0;
      if (a.found && a.path_m <= anchorReach()) {
        T_prior_qc = a.T_qc;
        if (needs_prior) ctx_->count("priors_from_anchor");
        if (!passesAnchorYawGate(a, reg, r) && r.accepted) {
          r.accepted = false;
          ctx_->count("candidates_inconsistent_with_anchor");
        }
      } else if (needs_prior && r.accepted) {
        r.accepted = false;
        ctx_->count("candidates_beyond_anchor_reach");
        deferrable = anchor_deferred_;
      }
    }
    const bool accepted = r.accepted;
    const Judged unplaced = judged;
    placeEdge(judged, reg, query, candidate, T_prior_qc, true);
    const bool consistent_with_recent = judgeConsistency(judged, query);
    // An anchor is a verified registration: its loop may still find no facing keyframe (e.g. at a
    // junction turn), and the passes are tied all the same — unless its own revisit contradicts it.
    if (prior_ == AlongAxisPrior::Anchored && accepted && consistent_with_recent && reg.conditioning.analysed &&
        reg.conditioning.unobservable_translation == 0 &&
        reg.conditioning.translation_eigenvalues(0) >= anchor_min_translation_fraction_) {
      measurePriorError(query, candidate, reg);
      anchors_.push_back({&query, &candidate, reg.T_target_source});
    }
    std::vector<std::pair<std::string, double>> features(measures.begin(), measures.end());
    r.features.insert(r.features.end(), features.begin(), features.end());
    if (accepted && r.accepted && reanchor_on_estimate_ && slides(reg)) {
      // Along the axis this edge rests on a prior: kept, to be placed again under later estimates.
      // Its records then carry what the consistency check found when it was accepted.
      appendCheckFeatures(r, features);
      judged.movable = movable_.size();
      movable_.push_back({&query, &candidate, reg, unplaced, std::move(features), r.candidate_id, false, T_prior_qc});
    }
    if (!consistent_with_recent && consistency_.contenders) {
      // Rejected by the check alone: a contender (judged again by no one; later candidates count it).
      Contender k{{&query, keyframes_.at(r.candidate_id).get(), r.T_query_candidate},
                  &candidate,
                  reg,
                  unplaced,
                  {},
                  judged,
                  T_prior_qc};
      appendCheckFeatures(r, features);
      k.features = features;
      contenders_.push_back(std::move(k));
    }
    if (deferrable) {
      Judged held = unplaced;
      held.record.accepted = true;  // as the verifier and the gates decided
      deferred_.push_back(
          {&query, &candidate, reg, std::move(held), std::move(features), std::numeric_limits<double>::infinity()});
      ctx_->count("candidates_deferred");
    }
    return judged;
  }

  // What the anchored prior chains the odometry with: the keyframe poses, or re-integrated with the
  // newest scale (anchor_prior_rescaled).
  const loop::RescaledOdometry* rescaledOdometry() const {
    return anchor_prior_rescaled_ ? &rescaled_odometry_ : nullptr;
  }

  // The path over which the anchored prior is trusted: anchor_max_path_m, or less where the run has
  // measured the prior's error rate (anchor_max_prior_error_m).
  double anchorReach() const {
    if (!(anchor_max_prior_error_m_ > 0.0) || !(prior_error_rate_ > 0.0)) return anchor_max_path_m_;
    return std::min(anchor_max_path_m_, anchor_max_prior_error_m_ / prior_error_rate_);
  }

  // A new anchor against the prior the earlier anchors give for it (anchor_max_prior_error_m): over a
  // long enough path their difference is the anchored prior's error there.
  void measurePriorError(const Keyframe& query, const Keyframe& candidate, const RegistrationResult& reg) {
    if (!(anchor_max_prior_error_m_ > 0.0) || anchors_.empty()) return;
    const loop::AnchoredPrior p = loop::anchoredPrior(anchors_, query, candidate, rescaledOdometry());
    if (!p.found || p.path_m < anchor_drift_min_path_m_ || !(p.path_m > 0.0)) return;
    const double error_m = (p.T_qc.inverse() * reg.T_target_source).translation().norm();
    prior_error_rate_ = std::max(prior_error_rate_, error_m / p.path_m);
    ctx_->count("anchor_drift_measurements");
  }

  // The anchored prior's yaw drifted over path_m only: a tighter check than the whole loop's
  // (anchor_max_yaw_disagreement_deg), recorded in r's features.
  bool passesAnchorYawGate(const loop::AnchoredPrior& a, const RegistrationResult& reg, LoopCandidate& r) const {
    loop::OdometryGateConfig g = gates_;
    g.max_yaw_disagreement_deg = anchor_max_yaw_disagreement_deg_;
    g.degenerate_max_travelled_m = 0.0;
    const loop::OdometryGateResult yaw = loop::odometryGates(g, a.T_qc, reg, a.path_m);
    r.features.emplace_back("anchor_yaw_disagreement_deg", yaw.yaw_disagreement_deg);
    return yaw.odometry_consistent;
  }

  // A candidate accepted but for the want of an anchor within reach (anchor_deferred).
  struct DeferredLoop {
    const Keyframe* query = nullptr;
    const Keyframe* candidate = nullptr;  // the retrieved one
    RegistrationResult reg;
    Judged held;  // its judged record before its edge was placed, accepted, features but anchor_path_m apart
    std::vector<std::pair<std::string, double>> features;  // the measures
    double tried_path_m;          // the shortest anchor path it was judged again under (infinity: none yet)
    bool fallback_tried = false;  // judged under the estimate once (anchor_fallback_after_m)
  };

  // After keyframe `now`: every deferred candidate that a new anchor brings within reach is judged
  // again under it; per query the held candidate of highest probability becomes the query's loop,
  // its record replacing the rejected one (same query and rank: RunRecorder keeps the later
  // record). Candidates no later anchor can reach are dropped: a later anchor's query lies at
  // least `now`'s travelled distance along the path.
  void resolveDeferred(const Keyframe& now, Emitter& out) {
    const bool new_anchor = anchors_.size() > anchors_judged_;
    anchors_judged_ = anchors_.size();
    std::map<std::int64_t, std::pair<Judged, const Keyframe*>> best;  // by query id: deterministic order
    for (auto it = deferred_.begin(); it != deferred_.end();) {
      DeferredLoop& d = *it;
      if (queries_with_loop_.count(d.query->id) ||
          now.distance_travelled_m - d.query->distance_travelled_m > anchorReach()) {
        it = deferred_.erase(it);
        continue;
      }
      ++it;
      if (!new_anchor) continue;
      const loop::AnchoredPrior a = loop::anchoredPrior(anchors_, *d.query, *d.candidate, rescaledOdometry());
      if (!a.found || a.path_m > anchorReach() || !(a.path_m < d.tried_path_m)) continue;
      d.tried_path_m = a.path_m;
      Judged judged = d.held;
      for (auto& [name, value] : judged.record.features)
        if (name == "anchor_path_m")
          value = a.path_m;
        else if (name == "anchor_reach_m")
          value = anchorReach();
      if (!passesAnchorYawGate(a, d.reg, judged.record)) {
        ctx_->count("deferred_inconsistent_with_anchor");
        continue;
      }
      offerLate(d, std::move(judged), a.T_qc, false, now, best);
    }
    const std::set<std::int64_t> by_fallback =
        anchor_fallback_after_m_ > 0.0 ? fallbackDeferred(now, best, false) : std::set<std::int64_t>{};
    emitDeferred(now, best, by_fallback, out);
  }

  // A deferred candidate judged again under T_prior_qc: placed (facing search); if it still holds, its record
  // gets the measures and when it was decided, and it becomes its query's entry in `best` unless that
  // holds a more probable one.
  void offerLate(const DeferredLoop& d, Judged judged, const Eigen::Isometry3d& T_prior_qc, bool by_fallback,
                 const Keyframe& now, std::map<std::int64_t, std::pair<Judged, const Keyframe*>>& best) {
    placeEdge(judged, d.reg, *d.query, *d.candidate, T_prior_qc, true);
    if (!judged.record.accepted) {
      ctx_->count("deferred_without_facing_keyframe");
      return;
    }
    auto& r = judged.record;
    r.features.insert(r.features.end(), d.features.begin(), d.features.end());
    if (by_fallback) r.features.emplace_back("fallback_prior", 1.0);
    r.features.emplace_back("decided_after_s", 1e-9 * static_cast<double>(now.stamp_ns - d.query->stamp_ns));
    auto [slot, inserted] = best.try_emplace(d.query->id, judged, d.query);
    if (!inserted && r.probability > slot->second.first.record.probability) slot->second.first = judged;
  }

  // The late loops of keyframe `now` (resolveDeferred, fallbackDeferred): per query its loop and its
  // revised record.
  void emitDeferred(const Keyframe& now, std::map<std::int64_t, std::pair<Judged, const Keyframe*>>& best,
                    const std::set<std::int64_t>& by_fallback, Emitter& out) {
    for (auto& [query_id, entry] : best) {
      auto& [judged, query] = entry;
      queries_with_loop_.insert(query_id);
      ctx_->count(by_fallback.count(query_id) ? "deferred_fallback_accepted" : "deferred_accepted");
      ctx_->count("loops_accepted");
      out.emit(0, makeMessage(now.stamp_ns, loopOf(*query, judged)));
      out.emit(1, makeMessage(now.stamp_ns, std::move(judged.record)));
    }
  }

  // After the anchors of resolveDeferred: each deferred candidate anchor_fallback_after_m past its query,
  // of a query that got no loop there, is judged once under the graph's estimate along the axis; per
  // query the most probable one that finds its facing keyframe joins `best` (which the anchored
  // decisions of this keyframe already hold first). Returns the queries it added. `at_end`: the input
  // has ended (anchor_fallback_at_end), every candidate still waiting is judged, however recent.
  std::set<std::int64_t> fallbackDeferred(const Keyframe& now,
                                          std::map<std::int64_t, std::pair<Judged, const Keyframe*>>& best,
                                          bool at_end) {
    std::map<std::int64_t, std::pair<Judged, const Keyframe*>> fallback;  // by query id
    for (DeferredLoop& d : deferred_) {
      if (d.fallback_tried || best.count(d.query->id) || queries_with_loop_.count(d.query->id) ||
          (!at_end && now.distance_travelled_m - d.query->distance_travelled_m < anchor_fallback_after_m_))
        continue;
      d.fallback_tried = true;
      ctx_->count("deferred_fallback_judged");
      const auto Eq = estimatedPose(*d.query), Ec = estimatedPose(*d.candidate);
      Eigen::Isometry3d T_prior_qc = d.query->T_world_base.inverse() * d.candidate->T_world_base;
      if (Eq && Ec)
        T_prior_qc = Eq->inverse() * *Ec;
      else
        ctx_->count("fallback_priors_from_odometry");
      offerLate(d, d.held, T_prior_qc, true, now, fallback);
    }
    std::set<std::int64_t> added;
    for (auto& [query_id, entry] : fallback) {
      added.insert(query_id);
      best.emplace(query_id, std::move(entry));
    }
    return added;
  }

  // A candidate rejected by the consistency check alone (consistency_contenders).
  struct Contender {
    loop::AnchorLoop loop;                // query, the keyframe its edge was placed on, the edge
    const Keyframe* retrieved = nullptr;  // the candidate retrieval gave
    RegistrationResult reg;
    Judged unplaced;                                       // before its edge was placed (reanchor_on_estimate)
    std::vector<std::pair<std::string, double>> features;  // the measures and the check's counts
    Judged judged;                                         // placed, rejected by the check
    Eigen::Isometry3d placed_under;                        // the prior it was placed under
  };

  // After keyframe `now`'s candidates: the contenders an accepted candidate of `now` counted as
  // support are accepted (per query the most probable, if the query has no loop yet), their records
  // replacing the rejected ones (same query and rank: RunRecorder keeps the later record); then
  // contenders whose query has a loop or lies beyond the window go.
  void acceptContenders(const Keyframe& now, Emitter& out) {
    std::map<std::int64_t, std::size_t> best;  // by query id: deterministic order
    for (const std::size_t i : supported_) {
      const Contender& k = contenders_[i];
      if (queries_with_loop_.count(k.loop.query->id)) continue;
      auto [slot, inserted] = best.try_emplace(k.loop.query->id, i);
      if (!inserted && k.judged.record.probability > contenders_[slot->second].judged.record.probability)
        slot->second = i;
    }
    supported_.clear();
    for (const auto& [query_id, i] : best) {
      Contender& k = contenders_[i];
      Judged judged = k.judged;
      judged.record.accepted = true;
      judged.record.features.emplace_back("decided_after_s",
                                          1e-9 * static_cast<double>(now.stamp_ns - k.loop.query->stamp_ns));
      const LoopConstraint l = loopOf(*k.loop.query, judged);
      if (reanchor_on_estimate_ && slides(k.reg)) {
        movable_.push_back({k.loop.query, k.retrieved, k.reg, k.unplaced, k.features, judged.record.candidate_id, true,
                            k.placed_under});
      }
      queries_with_loop_.insert(query_id);
      rememberLoop(*k.loop.query, l);
      ctx_->count("contenders_accepted");
      ctx_->count("loops_accepted");
      out.emit(0, makeMessage(now.stamp_ns, l));
      out.emit(1, makeMessage(now.stamp_ns, std::move(judged.record)));
    }
    contenders_.erase(std::remove_if(contenders_.begin(), contenders_.end(),
                                     [&](const Contender& k) {
                                       return queries_with_loop_.count(k.loop.query->id) ||
                                              now.distance_travelled_m - k.loop.query->distance_travelled_m >
                                                  consistency_.window_m;
                                     }),
                      contenders_.end());
  }

  // The loop constraint of a judged candidate from `query`.
  static LoopConstraint loopOf(const Keyframe& query, const Judged& judged) {
    LoopConstraint l;
    l.from_id = query.id;
    l.to_id = judged.record.candidate_id;
    l.stamp_ns = query.stamp_ns;
    l.T_from_to = judged.record.T_query_candidate;
    l.information = judged.edge_information;
    l.probability = judged.record.probability;
    return l;
  }

  // What the consistency check found when `r` was judged, for the records of its edge placed again.
  static void appendCheckFeatures(const LoopCandidate& r, std::vector<std::pair<std::string, double>>& features) {
    for (const auto& f : r.features)
      if (f.first == "recent_loops_comparable" || f.first == "recent_loops_consistent" ||
          f.first == "recent_contenders_consistent")
        features.push_back(f);
  }

  // The placed edge against the node's recent loops (consistency_window_m); false when that rejects
  // an accepted candidate.
  bool judgeConsistency(Judged& judged, const Keyframe& query) {
    if (!(consistency_.window_m > 0.0)) return true;
    LoopCandidate& r = judged.record;
    const auto it = keyframes_.find(r.candidate_id);
    if (it == keyframes_.end()) return true;
    std::vector<loop::AnchorLoop> contenders;
    for (const Contender& k : contenders_) contenders.push_back(k.loop);
    const loop::LoopConsistency c =
        loop::loopConsistency(consistency_, recent_loops_, query, *it->second, r.T_query_candidate, contenders);
    r.features.emplace_back("recent_loops_comparable", c.comparable);
    r.features.emplace_back("recent_loops_consistent", c.consistent);
    if (consistency_.contenders)
      r.features.emplace_back("recent_contenders_consistent", static_cast<double>(c.supporting_contenders.size()));
    if (c.decided_by_contenders && r.accepted)
      supported_.insert(c.supporting_contenders.begin(), c.supporting_contenders.end());
    if (c.passed || !r.accepted) return true;
    r.accepted = false;
    ctx_->count("candidates_inconsistent_with_recent_loops");
    return false;
  }

  // The query's loop joins the recent loops (consistency_window_m); those beyond the window go.
  void rememberLoop(const Keyframe& query, const LoopConstraint& l) {
    if (!(consistency_.window_m > 0.0)) return;
    const auto it = keyframes_.find(l.to_id);
    if (it == keyframes_.end()) return;
    recent_loops_.push_back({&query, it->second.get(), l.T_from_to});
    recent_loops_.erase(std::remove_if(recent_loops_.begin(), recent_loops_.end(),
                                       [&](const loop::AnchorLoop& a) {
                                         return query.distance_travelled_m - a.query->distance_travelled_m >
                                                consistency_.window_m;
                                       }),
                        recent_loops_.end());
  }

  bool slides(const RegistrationResult& reg) const {
    return reanchor_distance_m_ > 0.0 && reg.conditioning.analysed && reg.conditioning.unobservable_translation > 0;
  }

  // Where an accepted candidate's edge goes, given the prior relative pose along the registration's
  // unobservable axes: loopPose, then reanchor, or for an opposite-direction loop faceOpposite
  // (which may reject it). `counting`: count the placements (not when an edge is placed again).
  void placeEdge(Judged& judged, const RegistrationResult& reg, const Keyframe& query, const Keyframe& candidate,
                 const Eigen::Isometry3d& T_prior_qc, bool counting) {
    LoopCandidate& r = judged.record;
    const Eigen::Isometry3d T_qc = loop::loopPose(reg, T_prior_qc, along_axis_from_odometry_);
    r.T_query_candidate = T_qc;
    judged.edge_information = loop::edgeInformation(reg.information, T_qc);
    const bool opposite = loop::oppositeDirection(query, candidate);
    if (slides(reg) && !(facing_edge_ && opposite)) reanchor(judged, reg, T_qc, query, candidate, counting);
    if (facing_edge_ && r.accepted && opposite) {
      const Keyframe* root = &candidate;
      if (slides(reg) && reanchor_opposite_)
        root = loop::reanchorTarget(keyframes_, query, candidate, T_qc, reanchor_distance_m_, submap_spec_.distance_m);
      faceOpposite(judged, reg, T_qc, query, candidate, *root, counting);
    }
  }

  // An accepted loop whose edge rests on a prior along an unobservable axis (reanchor_on_estimate).
  struct MovableLoop {
    const Keyframe* query = nullptr;
    const Keyframe* candidate = nullptr;  // the retrieved one
    RegistrationResult reg;
    Judged unplaced;  // the judged record before its edge was placed, without its features
    std::vector<std::pair<std::string, double>> features;  // the measures, after facing_overlap
    std::int64_t anchor_id = -1;                           // where its edge is now
    bool is_loop = false;                                  // the query's loop constraint (the best accepted candidate)
    Eigen::Isometry3d placed_under;                        // the prior it was last placed under
  };

  // A new estimate arrived: every movable loop is placed again under it; one that lands on another
  // keyframe goes out again as a moved edge (record and, for the query's loop, constraint), replacing
  // where it was. A loop the facing search now rejects stays where it is.
  void moveEdges(Emitter& out) {
    for (MovableLoop& m : movable_) {
      if (m.anchor_id < 0) continue;
      const auto Eq = estimatedPose(*m.query), Ec = estimatedPose(*m.candidate);
      if (!Eq || !Ec) continue;
      const Eigen::Isometry3d T_prior_qc = Eq->inverse() * *Ec;
      // Query and candidate moved less than moved_edge_min_change_m relative to each other since the
      // edge was placed: the same placement (keyframes are ~1 m apart), the search is skipped.
      if ((T_prior_qc.translation() - m.placed_under.translation()).norm() < moved_edge_min_change_m_) continue;
      m.placed_under = T_prior_qc;
      Judged judged = m.unplaced;
      placeEdge(judged, m.reg, *m.query, *m.candidate, T_prior_qc, false);
      judged.record.features.insert(judged.record.features.end(), m.features.begin(), m.features.end());
      if (!judged.record.accepted) {
        ctx_->count("moved_edges_kept_without_facing_keyframe");
        continue;
      }
      if (judged.record.candidate_id == m.anchor_id) continue;
      judged.record.replaces_candidate_id = m.anchor_id;
      if (m.is_loop) {
        LoopConstraint l = loopOf(*m.query, judged);
        l.replaces_to_id = m.anchor_id;
        out.emit(0, makeMessage(m.query->stamp_ns, l));
        for (loop::AnchorLoop& a : recent_loops_)
          if (a.query == m.query) a = {m.query, keyframes_.at(judged.record.candidate_id).get(), l.T_from_to};
      }
      m.anchor_id = judged.record.candidate_id;
      ctx_->count("moved_edges");
      out.emit(1, makeMessage(m.query->stamp_ns, std::move(judged.record)));
    }
  }

  // T_query_candidate from the prior along_axis_prior names: the odometry's, or the fed-back estimate's
  // (anchored: see anchoredPrior; this returns the odometry's).
  Eigen::Isometry3d priorRelativePose(const Keyframe& query, const Keyframe& candidate,
                                      const Eigen::Isometry3d& T_odom_qc) {
    if (prior_ != AlongAxisPrior::Estimate) return T_odom_qc;
    const auto Eq = estimatedPose(query), Ec = estimatedPose(candidate);
    if (!Eq || !Ec) {
      ctx_->count("priors_from_odometry");
      return T_odom_qc;
    }
    ctx_->count("priors_from_estimate");
    return Eq->inverse() * *Ec;
  }

  std::optional<Eigen::Isometry3d> estimatedPose(const Keyframe& kf) const {
    return loop::estimatedPose(estimates_, by_stamp_, kf);
  }

  // The two gates against the odometry (loop::odometryGates), recorded as the measure
  // yaw_disagreement_deg and counted.
  bool passesOdometryGates(const Keyframe& query, const Keyframe& candidate, const Eigen::Isometry3d& T_odom_qc,
                           const RegistrationResult& reg, std::map<std::string, double>& measures) {
    const double travelled_m = std::abs(query.distance_travelled_m - candidate.distance_travelled_m);
    const loop::OdometryGateResult g = loop::odometryGates(gates_, T_odom_qc, reg, travelled_m);
    measures["yaw_disagreement_deg"] = g.yaw_disagreement_deg;
    if (!g.odometry_consistent) ctx_->count("candidates_inconsistent_with_odometry");
    if (!g.within_odometry_reach) ctx_->count("candidates_degenerate_beyond_odometry");
    return g.passed();
  }

  // Puts the loop edge on keyframe k (of the candidate's pass) instead of the candidate
  // (loop::moveEdge).
  static void moveEdge(Judged& judged, const RegistrationResult& reg, const Eigen::Isometry3d& T_qc,
                       const Keyframe& candidate, const Keyframe& k) {
    const Eigen::Isometry3d T_c_k = candidate.T_world_base.inverse() * k.T_world_base;
    const loop::MovedEdge moved = loop::moveEdge(T_qc, reg.information, T_c_k);
    judged.record.candidate_id = k.id;
    judged.record.candidate_stamp_ns = k.stamp_ns;
    judged.record.T_query_candidate = moved.T_query_keyframe;
    judged.edge_information = moved.edge_information;
  }

  // Retrieval cannot tell neighbours along a uniform tunnel apart: the edge goes to the keyframe
  // near the retrieved one that lies nearest the query under T_qc.
  void reanchor(Judged& judged, const RegistrationResult& reg, const Eigen::Isometry3d& T_qc, const Keyframe& query,
                const Keyframe& candidate, bool counting) {
    // Placed again under an estimate (not counting), the edge may follow it beyond reach of the
    // retrieved keyframe: the estimate can be metres from the odometry the retrieval coupled to.
    // Newly accepted, as far as reanchor_steps says (1: within reach).
    const Keyframe* nearest =
        loop::reanchorTargetFollowing(keyframes_, query, candidate, T_qc, reanchor_distance_m_, submap_spec_.distance_m,
                                      counting ? reanchor_steps_ : kMovedEdgeSteps);
    if (nearest != &candidate) {
      moveEdge(judged, reg, T_qc, candidate, *nearest);
      if (counting) ctx_->count("reanchored_edges");
    }
  }

  // An accepted opposite-direction loop: the edge goes to the keyframe of the candidate's submap
  // whose own view overlaps the query's most under the registered pose (ahead of the query,
  // facing it): a co-located keyframe facing away shares no view with the query. Its pose in the
  // candidate's frame is the odometry's over at most submap_distance_m. No keyframe overlapping
  // enough: rejected.
  // The search runs over the submap ending at `root` (the candidate, or with reanchor_opposite the
  // keyframe nearest the query).
  void faceOpposite(Judged& judged, const RegistrationResult& reg, const Eigen::Isometry3d& T_qc, const Keyframe& query,
                    const Keyframe& candidate, const Keyframe& root, bool counting) {
    auto submap = loop::submapEndingAt(keyframes_, root, submap_spec_);
    // The pair itself must be as antiparallel as the node's candidates (the candidate's pass may
    // turn within its submap).
    submap.erase(std::remove_if(submap.begin(), submap.end(),
                                [&](const auto& k) {
                                  return std::abs(loop::relativeYawRad(query, *k)) * 180.0 / M_PI <=
                                         opposite_min_yaw_deg_;
                                }),
                 submap.end());
    std::vector<Eigen::Vector3d> shifts;
    if (facing_axis_margin_m_ > 0.0)
      for (const Eigen::Vector3d& axis : loop::unobservableAxesInQuery(reg, T_qc)) {
        shifts.push_back(facing_axis_margin_m_ * axis);
        shifts.push_back(-facing_axis_margin_m_ * axis);
      }
    const loop::FacingKeyframe facing =
        loop::facingKeyframe(submap, query, candidate, T_qc, facing_radius_m_, shifts, facing_target_separation_m_,
                             facing_min_overlap_, facing_max_separation_m_, facing_min_separation_m_);
    judged.record.features.emplace_back("facing_overlap", facing.overlap);
    if (!facing.keyframe || facing.overlap < facing_min_overlap_) {
      judged.record.accepted = false;
      if (counting) ctx_->count("opposite_without_facing_keyframe");
    } else {
      moveEdge(judged, reg, T_qc, candidate, *facing.keyframe);
      if (counting) ctx_->count("facing_edges");
    }
  }

  // How many reach-lengths (reanchor_distance_m) a moved edge may follow the estimate along the path.
  static constexpr int kMovedEdgeSteps = 3;
  Context* ctx_ = nullptr;
  // The components as configured (plugin and parameters; "" = none), created in configure(). The
  // initial plugin names are the schema's defaults.
  ComponentRef descriptor_spec_{"descriptor.scancontext", ""};
  ComponentRef registration_spec_{"registration.cfear", ""};
  std::vector<ComponentRef> quality_specs_ = {ComponentRef{"quality.cfear", ""}};
  ComponentRef alignment_spec_, verifier_spec_;
  std::shared_ptr<Descriptor> descriptor_;
  std::unique_ptr<loop::PlaceRetriever> retriever_;
  std::shared_ptr<Registration> registration_;
  std::vector<std::shared_ptr<Quality>> qualities_;
  std::shared_ptr<Classifier> alignment_, verifier_;
  loop::KeyframeMap keyframes_;
  std::deque<std::shared_ptr<const Keyframe>> submap_;
  loop::SubmapSpec submap_spec_;  // keyframes, submap_distance_m, submap_voxel_m
  double threshold_ = 0.9;
  bool require_converged_ = true;
  bool require_valid_measures_ = true;
  loop::OdometryGateConfig gates_;  // max_yaw_disagreement_deg, yaw_drift_deg_per_100m, degenerate_max_travelled_m
  Direction direction_ = Direction::Any;
  bool facing_edge_ = false;
  bool odometry_translation_ = false;
  bool odometry_rotation_ = false;
  double facing_min_overlap_ = 0.3;
  double facing_radius_m_ = 1.0;
  double facing_axis_margin_m_ = 0.0;
  double opposite_min_yaw_deg_ = 90.0;
  double facing_target_separation_m_ = 0.0;
  double facing_max_separation_m_ = 0.0;
  double facing_min_separation_m_ = 0.0;
  bool along_axis_from_odometry_ = false;
  double reanchor_distance_m_ = 0.0;
  int reanchor_steps_ = 1;
  AlongAxisPrior prior_ = AlongAxisPrior::Odometry;
  double anchor_max_path_m_ = 100.0;
  double anchor_max_yaw_disagreement_deg_ = 0.0;
  double anchor_min_translation_fraction_ = 0.0;
  // Accepted loops of this node whose registration observed every translation (along_axis_prior:
  // anchored), in acceptance order.
  std::vector<loop::AnchorLoop> anchors_;
  double anchor_max_prior_error_m_ = 0.0;
  double anchor_drift_min_path_m_ = 100.0;
  double prior_error_rate_ = 0.0;  // the largest measured error of the anchored prior per metre of path
  bool anchor_deferred_ = false;
  double anchor_fallback_after_m_ = 0.0;
  bool anchor_fallback_at_end_ = false;
  bool anchor_prior_rescaled_ = false;
  loop::RescaledOdometry rescaled_odometry_;  // every keyframe's (anchor_prior_rescaled)
  std::vector<DeferredLoop> deferred_;        // candidates waiting for an anchor (anchor_deferred)
  std::size_t anchors_judged_ = 0;            // anchors_ the deferred candidates were judged again under
  std::set<std::int64_t> queries_with_loop_;  // queries this node gave a loop (at most one each)
  bool reanchor_opposite_ = false;
  bool reanchor_on_estimate_ = false;
  double moved_edge_min_change_m_ = 0.5;
  loop::LoopConsistencyConfig consistency_;     // consistency_window_m and its companions
  std::vector<loop::AnchorLoop> recent_loops_;  // this node's loops within consistency_window_m of the newest query
  std::vector<Contender> contenders_;           // rejected by the check alone (consistency_contenders)
  std::set<std::size_t> supported_;             // contenders_ counted as support by an accepted candidate of this query
  bool estimate_changed_ = false;               // an estimate arrived since the edges were last placed
  std::vector<MovableLoop> movable_;            // accepted loops resting on a prior along an axis
  std::map<StampNs, Eigen::Isometry3d> estimates_;  // the fed-back estimate, by keyframe stamp
  std::map<StampNs, const Keyframe*> by_stamp_;     // keyframes_ by stamp (they live there)
};

}  // namespace

RSLAM_PLUGIN(TbvLoopNode, "loop.tbv", "1.6.0",
             "TBV loop closure: descriptor + odometry retrieval, registration, introspective verification")
