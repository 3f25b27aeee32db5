#include "run_metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "rslam/eval/loop_edge_error.hpp"
#include "rslam/eval/metrics.hpp"
#include "rslam/io/json.hpp"
#include "rslam/io/trajectory_io.hpp"

namespace rslam {
namespace {

TrajectoryMetrics trajectoryMetrics(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& gt) {
  TrajectoryMetrics m;
  m.poses = estimate.size();
  if (estimate.empty()) return m;
  if (gt.empty()) {
    m.note = "no ground truth";
    return m;
  }
  eval::AssociationOptions assoc;
  assoc.method = eval::AssociationMethod::Interpolate;
  const auto pairs = eval::associate(gt, estimate, assoc);
  m.matched = pairs.pairs.size();
  if (pairs.pairs.size() < 3) {
    m.note = "fewer than 3 poses matched ground truth";
    return m;
  }
  m.ate_m = eval::computeAte(pairs.pairs, eval::Alignment::SE3).rmse_m;
  const auto drift = eval::computeKittiDrift(pairs.pairs);
  if (drift.available()) {
    m.t_rel_pct = drift.t_rel_percent;
    m.r_rel_deg_per_100m = drift.r_rel_deg_per_100m;
  } else {
    m.note = drift.summary();
  }
  return m;
}

double pathLength(const std::vector<StampedPose>& poses) {
  double d = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    d += (poses[i].T_world_base.translation() - poses[i - 1].T_world_base.translation()).norm();
  return d;
}

// Ground-truth pose at a stamp (nearest sample within 0.1 s), if known.
const StampedPose* gtNearest(const std::vector<StampedPose>& gt, StampNs t) {
  if (gt.empty()) return nullptr;
  auto it = std::lower_bound(gt.begin(), gt.end(), t, [](const StampedPose& p, StampNs s) { return p.stamp_ns < s; });
  const StampedPose* best = nullptr;
  if (it != gt.end()) best = &*it;
  if (it != gt.begin() && (!best || t - std::prev(it)->stamp_ns < best->stamp_ns - t)) best = &*std::prev(it);
  if (!best || std::llabs(best->stamp_ns - t) > 100'000'000) return nullptr;
  return best;
}

// Ground-truth position at a stamp (nearest sample within 0.1 s), if known.
std::optional<Eigen::Vector3d> gtPositionAt(const std::vector<StampedPose>& gt, StampNs t) {
  if (const StampedPose* p = gtNearest(gt, t)) return p->T_world_base.translation();
  return std::nullopt;
}

std::vector<StampedPose> sortedGroundTruth(const RunResult& r) {
  std::vector<StampedPose> gt = r.ground_truth;
  std::sort(gt.begin(), gt.end(), [](const auto& a, const auto& b) { return a.stamp_ns < b.stamp_ns; });
  return gt;
}

// Ground-truth distance between the two keyframes of a candidate, if both are covered.
std::optional<double> gtDistance(const std::vector<StampedPose>& gt, StampNs a, StampNs b) {
  const auto pa = gtPositionAt(gt, a), pb = gtPositionAt(gt, b);
  if (!pa || !pb) return std::nullopt;
  return (*pa - *pb).norm();
}

// The overlap rule's match side: the keyframe's whole cloud, or without one its subsample; moved by
// T (the candidate's frame into the query's). Empty when the keyframe has no points at all.
std::vector<Eigen::Vector3d> matchPoints(const RunResult& r, std::int64_t id, const Eigen::Isometry3d& T) {
  std::vector<Eigen::Vector3d> out;
  if (auto c = r.keyframe_clouds.find(id); c != r.keyframe_clouds.end() && c->second && !c->second->empty()) {
    out.reserve(c->second->size());
    for (const auto& p : c->second->xyz_m) out.push_back(T * p.cast<double>());
  } else if (auto k = r.keyframe_points.find(id); k != r.keyframe_points.end()) {
    out.reserve(k->second.size());
    for (const auto& p : k->second) out.push_back(T * p);
  }
  return out;
}

// Fraction of the query keyframe's points (its subsample: an estimate of the fraction) within the
// radius of the candidate's points (all of them), under the true relative pose.
std::optional<double> gtOverlap(const RunResult& r, const std::vector<StampedPose>& gt, std::int64_t query_id,
                                StampNs query_stamp_ns, std::int64_t candidate_id, StampNs candidate_stamp_ns) {
  auto q = r.keyframe_points.find(query_id);
  const StampedPose* gq = gtNearest(gt, query_stamp_ns);
  const StampedPose* gc = gtNearest(gt, candidate_stamp_ns);
  if (q == r.keyframe_points.end() || !r.keyframe_points.count(candidate_id) || !gq || !gc) return std::nullopt;
  const Eigen::Isometry3d T = gq->T_world_base.inverse() * gc->T_world_base;
  return eval::overlapFraction(q->second, matchPoints(r, candidate_id, T), kOverlapRadiusM);
}

std::optional<double> gtOverlap(const RunResult& r, const std::vector<StampedPose>& gt, const LoopCandidate& c) {
  return gtOverlap(r, gt, c.query_id, c.query_stamp_ns, c.candidate_id, c.candidate_stamp_ns);
}

// Yaw (degrees) of the true relative pose T_query_candidate: ≈0° same direction, ≈±180° opposite.
double yawDeg(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)) * 180.0 / M_PI; }

LoopDirection directionOf(const Eigen::Isometry3d& T_query_candidate_gt) {
  return std::abs(yawDeg(T_query_candidate_gt)) > kOppositeDirectionYawDeg ? LoopDirection::Opposite
                                                                           : LoopDirection::Same;
}

// Direction of a pair from ground truth at the two stamps; empty when either is not covered.
std::optional<LoopDirection> gtDirection(const std::vector<StampedPose>& gt, StampNs query, StampNs candidate) {
  const StampedPose* gq = gtNearest(gt, query);
  const StampedPose* gc = gtNearest(gt, candidate);
  if (!gq || !gc) return std::nullopt;
  return directionOf(gq->T_world_base.inverse() * gc->T_world_base);
}

// The distance rule's truth for a pair d metres apart in ground truth: d < 6 m, and for an
// opposite-direction pair also true when the overlap rule says true (the 6 m rule is meaningless
// for opposite views: facing away at one spot they see disjoint scenes, facing each other 20-40 m
// apart they see one scene). Same-direction pairs (and pairs of unknown direction or overlap) keep
// the pure 6 m rule. `overlap` is evaluated only when needed.
template <class Overlap>
bool distanceRuleTruth(double d, std::optional<LoopDirection> direction, Overlap&& overlap) {
  if (d < kLoopTruthDistanceM) return true;
  if (direction != LoopDirection::Opposite) return false;
  const std::optional<double> o = overlap();
  return o && *o >= kOverlapThreshold;
}

bool distanceRuleTruth(const RunResult& r, const std::vector<StampedPose>& gt, const LoopCandidate& c, double d) {
  return distanceRuleTruth(d, gtDirection(gt, c.query_stamp_ns, c.candidate_stamp_ns),
                           [&] { return gtOverlap(r, gt, c); });
}

// `extra`: more keys of the object (odometry.calibration), written before it closes.
void writeTrajectory(io::JsonWriter& j, const char* key, const TrajectoryMetrics& m,
                     const std::function<void()>& extra = {}) {
  j.key(key).beginObject();
  j.key("poses").value(static_cast<double>(m.poses));
  j.key("matched").value(static_cast<double>(m.matched));
  j.key("alignment").value(m.alignment);
  j.key("ate_m").value(m.ate_m);
  j.key("t_rel_pct").value(m.t_rel_pct);
  j.key("r_rel_deg_per_100m").value(m.r_rel_deg_per_100m);
  if (!m.note.empty()) j.key("note").value(m.note);
  if (extra) extra();
  j.endObject();
}

// Outcome classes of every judged candidate under the distance rule; the queries of the accepted
// candidates within 6 m go to found_queries.
void judgeCandidatesByDistance(const RunResult& r, const std::vector<StampedPose>& gt, RunMetrics& m,
                               std::set<std::int64_t>& found_queries) {
  eval::LoopOutcomeCounts counts;
  bool all_known = true;
  for (const auto& [node, c] : r.loop_candidates) {
    const auto d = gtDistance(gt, c.query_stamp_ns, c.candidate_stamp_ns);
    if (!d) {
      all_known = false;
      continue;
    }
    const bool truth = distanceRuleTruth(r, gt, c, *d);
    counts.add(eval::classifyLoop(truth, c.accepted));
    // Recall stays the pure 6 m rule in numerator and denominator (the opportunities below);
    // loops.by_direction has the direction-aware recall.
    if (*d < kLoopTruthDistanceM && c.accepted) found_queries.insert(c.query_id);
  }
  if (all_known) {
    m.dangerous_failures = counts.dangerous_failure;
    m.safe_failures_false_rejected = counts.safe_failure_false_rejected;
    m.safe_failures_true_rejected = counts.safe_failure_true_rejected;
    m.successes = counts.success;
  }
}

void judgeCandidatesByOverlap(const RunResult& r, const std::vector<StampedPose>& gt, RunMetrics& m) {
  std::size_t otp = 0, ofp = 0, odanger = 0;
  for (const auto& [node, c] : r.loop_candidates) {
    const auto o = gtOverlap(r, gt, c);
    if (!o) return;  // unknown for one: no overlap-rule figures at all
    const bool truth = *o >= kOverlapThreshold;
    if (c.accepted) (truth ? otp : ofp)++;
    if (c.accepted && !truth) ++odanger;
  }
  m.overlap_true_positive = otp;
  m.overlap_false_positive = ofp;
  m.overlap_dangerous_failures = odanger;
  if (otp + ofp > 0) m.overlap_precision = static_cast<double>(otp) / static_cast<double>(otp + ofp);
}

// A loop opportunity: a keyframe with an earlier keyframe, at least 10 m back along the odometry
// path, within 6 m in ground truth.
std::size_t loopOpportunities(const RunResult& r, const std::vector<StampedPose>& gt) {
  std::vector<std::pair<const Keyframe*, Eigen::Vector3d>> kfs;
  for (const auto& kf : r.keyframes)
    if (auto p = gtPositionAt(gt, kf.stamp_ns)) kfs.emplace_back(&kf, *p);
  std::size_t opportunities = 0;
  for (std::size_t q = 0; q < kfs.size(); ++q) {
    for (std::size_t c = 0; c < q; ++c) {
      if (kfs[q].first->distance_travelled_m - kfs[c].first->distance_travelled_m < kLoopOpportunityMinTravelM) break;
      if ((kfs[q].second - kfs[c].second).norm() < kLoopTruthDistanceM) {
        ++opportunities;
        break;
      }
    }
  }
  return opportunities;
}

void judgeAcceptedLoops(const RunResult& r, const std::vector<StampedPose>& gt, RunMetrics& m) {
  std::map<std::int64_t, StampNs> kf_stamp;
  for (const auto& kf : r.keyframes) kf_stamp[kf.id] = kf.stamp_ns;
  std::size_t tp = 0, fp = 0;
  for (const auto& l : r.loops) {
    // from = the query keyframe, to = the candidate.
    auto a = kf_stamp.find(l.from_id), b = kf_stamp.find(l.to_id);
    std::optional<Eigen::Vector3d> pa, pb;
    if (a != kf_stamp.end()) pa = gtPositionAt(gt, a->second);
    if (b != kf_stamp.end()) pb = gtPositionAt(gt, b->second);
    if (!pa || !pb) return;  // unknown for one: no precision at all
    const bool truth = distanceRuleTruth((*pa - *pb).norm(), gtDirection(gt, a->second, b->second),
                                         [&] { return gtOverlap(r, gt, l.from_id, a->second, l.to_id, b->second); });
    (truth ? tp : fp)++;
  }
  m.loops_true_positive = tp;
  m.loops_false_positive = fp;
  m.loop_precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
}

// Moved edges: what the dangerous failures would have been had every loop stayed where it was
// first accepted (its first replaced record), so that moving edges cannot hide a wrong acceptance.
void judgeMovedLoops(const RunResult& r, const std::vector<StampedPose>& gt, RunMetrics& m) {
  m.moved_records = r.moved_loop_candidates.size();
  if (r.moved_loop_candidates.empty()) return;
  std::map<std::pair<std::string, std::int64_t>, const LoopCandidate*> first;
  for (const auto& [node, c] : r.moved_loop_candidates) first.emplace(std::make_pair(node, c.query_id), &c);
  m.moved_loops = first.size();
  if (gt.empty()) return;
  std::size_t by_distance = 0, by_overlap = 0;
  for (const auto& [node, final_record] : r.loop_candidates) {
    if (!final_record.accepted) continue;
    const auto it = first.find({node, final_record.query_id});
    const LoopCandidate& c = it == first.end() ? final_record : *it->second;
    const auto d = gtDistance(gt, c.query_stamp_ns, c.candidate_stamp_ns);
    const auto o = gtOverlap(r, gt, c);
    if (!d || !o) return;  // unknown for one: no figures at all
    if (!distanceRuleTruth(r, gt, c, *d)) ++by_distance;
    if (*o < kOverlapThreshold) ++by_overlap;
  }
  m.dangerous_as_first_accepted = by_distance;
  m.overlap_dangerous_as_first_accepted = by_overlap;
}

}  // namespace

RunMetrics computeRunMetrics(const RunResult& r) {
  RunMetrics m;
  const std::vector<StampedPose> gt = sortedGroundTruth(r);
  m.odometry = trajectoryMetrics(r.odometry, gt);
  m.slam = trajectoryMetrics(r.slam, gt);
  if (!gt.empty())
    m.distance_m = pathLength(gt);
  else if (!r.odometry.empty())
    m.distance_m = pathLength(r.odometry);
  if (r.total_s > 0 && r.data_duration_s > 0) m.realtime_factor = r.data_duration_s / r.total_s;

  m.loops_accepted = r.loops.size();
  m.loop_candidates = r.loop_candidates.empty() ? r.loops.size() : r.loop_candidates.size();

  // Outcome classes of every judged candidate, and recall over loop opportunities.
  if (!gt.empty() && !r.loop_candidates.empty()) {
    std::set<std::int64_t> found_queries;
    judgeCandidatesByDistance(r, gt, m, found_queries);
    judgeCandidatesByOverlap(r, gt, m);
    const std::size_t opportunities = loopOpportunities(r, gt);
    m.loop_opportunities = opportunities;
    if (opportunities > 0)
      m.loop_recall = static_cast<double>(found_queries.size()) / static_cast<double>(opportunities);
  }
  if (!gt.empty() && !r.loops.empty()) judgeAcceptedLoops(r, gt, m);
  judgeMovedLoops(r, gt, m);
  return m;
}

const char* toString(LoopDirection direction) { return direction == LoopDirection::Same ? "same" : "opposite"; }

LoopDirectionMetrics computeLoopDirectionMetrics(const RunResult& r) {
  LoopDirectionMetrics m;
  const std::vector<StampedPose> gt = sortedGroundTruth(r);
  if (gt.empty()) return m;
  m.available = true;
  const auto index = [](LoopDirection d) { return d == LoopDirection::Same ? 0 : 1; };

  // The judged candidates by direction, accepted ones judged by the overlap rule.
  std::set<std::int64_t> accepted_true_queries[2];
  for (const auto& [node, c] : r.loop_candidates) {
    const auto direction = gtDirection(gt, c.query_stamp_ns, c.candidate_stamp_ns);
    if (!direction) continue;
    LoopDirectionStats& s = m.of(*direction);
    ++s.candidates;
    if (!c.accepted) continue;
    const auto o = gtOverlap(r, gt, c);
    if (!o) continue;
    if (*o >= kOverlapThreshold) {
      ++s.accepted_true;
      accepted_true_queries[index(*direction)].insert(c.query_id);
    } else {
      ++s.accepted_false;
    }
  }

  // Opportunities. Keyframes with a ground-truth pose and points (the overlap rule needs both),
  // in odometry order; their points' bounding box in the world under ground truth.
  struct Kf {
    const Keyframe* kf;
    const StampedPose* gt;
    const std::vector<Eigen::Vector3d>* points;  // the query side: the subsample
    Eigen::AlignedBox3d world_box;               // of those points
    Eigen::AlignedBox3d match_box;               // of the match side, the whole cloud
  };
  std::vector<Kf> kfs;
  double max_range = 0.0;
  for (const auto& kf : r.keyframes) {
    const StampedPose* g = gtNearest(gt, kf.stamp_ns);
    auto pts = r.keyframe_points.find(kf.id);
    if (!g || pts == r.keyframe_points.end() || pts->second.empty()) continue;
    Kf k{&kf, g, &pts->second, {}, {}};
    for (const auto& p : pts->second) k.world_box.extend(g->T_world_base * p);
    for (const auto& p : matchPoints(r, kf.id, Eigen::Isometry3d::Identity())) {
      max_range = std::max(max_range, p.norm());
      k.match_box.extend(g->T_world_base * p);
    }
    kfs.push_back(k);
  }
  // A query point within the radius of a candidate point lies within max_range + radius of the
  // candidate's origin and within max_range of the query's, so pairs farther apart than this
  // cannot overlap at all.
  m.pair_bound_m = 2.0 * max_range + kOverlapRadiusM;
  // A revisit, not the stretch just driven: on one pass a forward-looking radar still sees, up to
  // its range, what it saw from a keyframe behind it (measured: 26 of 101 "opportunities" of the
  // small world and 248 of 826 in the forest were such same-pass pairs 10–50 m back). So the
  // earlier keyframe must lie at least the largest point range further back than the 10 m rule.
  m.min_travel_m = kLoopOpportunityMinTravelM + max_range;
  // Candidate by candidate, so that one whole-cloud index lives at a time (the opportunity of a
  // query needs any one earlier keyframe; the order does not change which queries have one).
  std::vector<std::array<bool, 2>> found(kfs.size(), {false, false});
  std::set<std::int64_t> opportunity[2];
  std::size_t first_query = 0;  // the first keyframe far enough along the path from candidate c
  for (std::size_t c = 0; c < kfs.size(); ++c) {
    while (first_query < kfs.size() &&
           kfs[first_query].kf->distance_travelled_m - kfs[c].kf->distance_travelled_m < m.min_travel_m)
      ++first_query;
    const Eigen::Isometry3d& T_world_c = kfs[c].gt->T_world_base;
    // No query point can be within the radius of a candidate point outside the candidate's box
    // grown by the radius.
    Eigen::AlignedBox3d grown = kfs[c].match_box;
    grown.min().array() -= kOverlapRadiusM;
    grown.max().array() += kOverlapRadiusM;
    std::unique_ptr<eval::OverlapIndex> grid;  // built when a pair first needs it
    for (std::size_t q = std::max(first_query, c + 1); q < kfs.size(); ++q) {
      if (found[q][0] && found[q][1]) continue;
      const Eigen::Isometry3d& T_world_q = kfs[q].gt->T_world_base;
      if ((T_world_q.translation() - T_world_c.translation()).norm() > m.pair_bound_m) continue;
      const LoopDirection direction = directionOf(T_world_q.inverse() * T_world_c);
      if (found[q][index(direction)]) continue;
      if (!grown.intersects(kfs[q].world_box)) continue;
      if (!grid)
        grid = std::make_unique<eval::OverlapIndex>(matchPoints(r, kfs[c].kf->id, Eigen::Isometry3d::Identity()),
                                                    kOverlapRadiusM);
      ++m.pairs_tested;
      // The overlap rule's fraction with the query's points moved into the candidate's frame
      // (distances are the same in either frame).
      if (grid->fractionAtLeast(*kfs[q].points, T_world_c.inverse() * T_world_q, kOverlapThreshold)) {
        found[q][index(direction)] = true;
        opportunity[index(direction)].insert(kfs[q].kf->id);
      }
    }
  }
  for (const LoopDirection d : {LoopDirection::Same, LoopDirection::Opposite}) {
    LoopDirectionStats& s = m.of(d);
    s.opportunities = opportunity[index(d)].size();
    for (const std::int64_t id : accepted_true_queries[index(d)]) s.found += opportunity[index(d)].count(id);
    if (s.opportunities > 0) s.recall = static_cast<double>(s.found) / static_cast<double>(s.opportunities);
  }
  return m;
}

namespace {

void writePlugins(io::JsonWriter& j, const PipelineSpec& spec) {
  j.key("plugins").beginObject();  // which library ran each plugin
  for (const auto& p : spec.plugins) {
    j.key(p.name).beginObject();
    j.key("version").value(p.version);
    j.key("sdk_version").value(p.sdk_version);
    j.key("library").value(p.library_path);
    j.key("library_fnv1a64").value(p.library_fnv1a64);
    j.key("shadowed").beginArray();
    for (const auto& s : p.shadowed) j.value(s);
    j.endArray();
    j.endObject();
  }
  j.endObject();
}

void writeCount(io::JsonWriter& j, const char* key, const std::optional<std::size_t>& v) {
  if (v)
    j.key(key).value(static_cast<double>(*v));
  else
    j.key(key).value(std::optional<double>());
}

void writeLoopsByDirection(io::JsonWriter& j, const RunResult& r) {
  const LoopDirectionMetrics dm = computeLoopDirectionMetrics(r);
  j.key("by_direction").beginObject();
  for (const LoopDirection d : {LoopDirection::Same, LoopDirection::Opposite}) {
    const LoopDirectionStats& s = dm.of(d);
    auto count = [&](const char* k, std::size_t v) {
      if (dm.available)
        j.key(k).value(static_cast<double>(v));
      else
        j.key(k).value(std::optional<double>());
    };
    j.key(toString(d)).beginObject();
    count("candidates", s.candidates);
    count("opportunities", s.opportunities);
    count("accepted_true", s.accepted_true);
    count("accepted_false", s.accepted_false);
    j.key("recall").value(s.recall);
    j.endObject();
  }
  j.key("definition")
      .value(
          "direction: opposite when |ground-truth relative yaw| > 90 deg, else same; truth: the overlap rule; "
          "opportunity: a keyframe with an earlier keyframe >= 10 m + the largest point range back along the path (a "
          "revisit, not the same pass), of that direction, "
          "overlapping under the overlap rule; recall: opportunity keyframes with an accepted true loop of "
          "that direction / opportunities");
  j.endObject();
}

// loops.edge_error: every accepted loop edge's relative pose against ground truth, by
// direction — in the directions its information constrains (what the pose graph takes from it),
// which the pair truth rules above do not judge.
constexpr double kEdgeConstrainedMinFraction = 0.05;  // the shipped mine registrations' degeneracy threshold
constexpr double kEdgeWrongTranslationM = 2.0;
constexpr double kEdgeWrongRotationDeg = 5.0;

void writeSpread(io::JsonWriter& j, const char* key, std::vector<double> v) {
  j.key(key).beginObject();
  if (v.empty()) {
    for (const char* k : {"median", "p95", "max"}) j.key(k).value(std::optional<double>());
  } else {
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) {
      return v[static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)))];
    };
    j.key("median").value(at(0.5));
    j.key("p95").value(at(0.95));
    j.key("max").value(v.back());
  }
  j.endObject();
}

void writeLoopEdgeErrors(io::JsonWriter& j, const RunResult& r) {
  const std::vector<StampedPose> gt = sortedGroundTruth(r);
  if (gt.empty() || r.loops.empty()) return;
  std::map<std::int64_t, StampNs> kf_stamp;
  for (const auto& kf : r.keyframes) kf_stamp[kf.id] = kf.stamp_ns;
  struct Errors {
    std::vector<double> constrained_m, translation_m, rotation_deg;
    std::size_t wrong = 0;
  } by[2];
  for (const auto& l : r.loops) {
    const auto a = kf_stamp.find(l.from_id), b = kf_stamp.find(l.to_id);
    if (a == kf_stamp.end() || b == kf_stamp.end()) return;
    const StampedPose* ga = gtNearest(gt, a->second);
    const StampedPose* gb = gtNearest(gt, b->second);
    if (!ga || !gb) return;  // unknown for one: no figures at all
    const Eigen::Isometry3d T_true = ga->T_world_base.inverse() * gb->T_world_base;
    const eval::LoopEdgeError e = eval::loopEdgeError(l.T_from_to, T_true, l.information, kEdgeConstrainedMinFraction);
    Errors& s = by[directionOf(T_true) == LoopDirection::Same ? 0 : 1];
    s.constrained_m.push_back(e.constrained_translation_m);
    s.translation_m.push_back(e.translation_m);
    s.rotation_deg.push_back(e.rotation_deg);
    if (e.constrained_translation_m > kEdgeWrongTranslationM || e.rotation_deg > kEdgeWrongRotationDeg) ++s.wrong;
  }
  j.key("edge_error").beginObject();
  for (const LoopDirection d : {LoopDirection::Same, LoopDirection::Opposite}) {
    const Errors& s = by[d == LoopDirection::Same ? 0 : 1];
    j.key(toString(d)).beginObject();
    j.key("edges").value(static_cast<double>(s.translation_m.size()));
    j.key("wrong").value(static_cast<double>(s.wrong));
    writeSpread(j, "constrained_translation_m", s.constrained_m);
    writeSpread(j, "translation_m", s.translation_m);
    writeSpread(j, "rotation_deg", s.rotation_deg);
    j.endObject();
  }
  j.key("definition")
      .value(
          "each accepted loop edge (where it ended) against the ground-truth relative pose of its two keyframes; "
          "direction by ground-truth relative yaw; constrained_translation_m: the translation error along the "
          "directions the edge's information constrains (eigenvalues of its translation block >= 0.05 of the "
          "largest; all three for an isotropic weight); wrong: constrained translation error > 2 m or rotation "
          "error > 5 deg");
  j.endObject();
}

void writeLoops(io::JsonWriter& j, const RunResult& r) {
  const RunMetrics& m = r.metrics;
  j.key("loops").beginObject();
  j.key("candidates").value(static_cast<double>(m.loop_candidates));
  j.key("accepted").value(static_cast<double>(m.loops_accepted));
  writeCount(j, "true_positive", m.loops_true_positive);
  writeCount(j, "false_positive", m.loops_false_positive);
  j.key("precision").value(m.loop_precision);
  j.key("recall").value(m.loop_recall);
  writeCount(j, "opportunities", m.loop_opportunities);
  writeCount(j, "dangerous_failures", m.dangerous_failures);
  writeCount(j, "safe_failures_false_rejected", m.safe_failures_false_rejected);
  writeCount(j, "safe_failures_true_rejected", m.safe_failures_true_rejected);
  writeCount(j, "successes", m.successes);
  j.key("truth_rule")
      .value(
          "ground-truth distance < 6 m; an opposite-direction pair (|ground-truth relative yaw| > 90 deg) is "
          "also true when the overlap rule says true");
  j.key("overlap_rule").beginObject();
  writeCount(j, "true_positive", m.overlap_true_positive);
  writeCount(j, "false_positive", m.overlap_false_positive);
  writeCount(j, "dangerous_failures", m.overlap_dangerous_failures);
  j.key("precision").value(m.overlap_precision);
  j.key("definition")
      .value(
          "true loop when >= 30 % of the query keyframe's points (its thinned cloud, <= ~800 points) have a "
          "point of the candidate keyframe's whole cloud within 1 m under the ground-truth relative pose");
  j.endObject();
  j.key("recall_rule")
      .value(
          "accepted true loops (distinct query keyframes) / keyframes with an earlier keyframe >= 10 m back "
          "along the path within 6 m in ground truth");
  if (m.moved_records > 0) {
    j.key("moved_edges").beginObject();
    j.key("records_replaced").value(static_cast<double>(m.moved_records));
    j.key("loops_moved").value(static_cast<double>(m.moved_loops));
    writeCount(j, "dangerous_failures_as_first_accepted", m.dangerous_as_first_accepted);
    writeCount(j, "overlap_dangerous_failures_as_first_accepted", m.overlap_dangerous_as_first_accepted);
    j.key("definition")
        .value(
            "a loop detector moved these loops' edges after accepting them (loop_revisions.csv has the replaced "
            "records); every other loop figure judges where each loop ended, these two where it was first accepted");
    j.endObject();
  }
  writeLoopsByDirection(j, r);
  writeLoopEdgeErrors(j, r);
  j.endObject();
}

void writeTiming(io::JsonWriter& j, const RunResult& r, const PipelineSpec& spec) {
  j.key("timing").beginObject();
  j.key("total_s").value(r.total_s);
  j.key("realtime_factor").value(r.metrics.realtime_factor);
  j.key("per_node_ms").beginObject();
  for (const auto& n : spec.nodes) {
    auto it = r.timing.find(n.name);
    j.key(n.name).value(it == r.timing.end() ? 0.0 : it->second.total_ms);
  }
  j.endObject();
  j.key("per_node_calls").beginObject();
  for (const auto& n : spec.nodes) {
    auto it = r.timing.find(n.name);
    j.key(n.name).value(it == r.timing.end() ? 0.0 : static_cast<double>(it->second.calls));
  }
  j.endObject();
  j.endObject();
}

void writeDataAndCounters(io::JsonWriter& j, const RunResult& r) {
  j.key("data").beginObject();
  j.key("duration_s").value(r.data_duration_s);
  j.key("distance_m").value(r.metrics.distance_m);
  j.key("scans").value(static_cast<double>(r.scans));
  j.key("messages").value(static_cast<double>(r.messages));
  j.endObject();
  j.key("counters").beginObject();
  for (const auto& [node, counters] : r.counters) {
    j.key(node).beginObject();
    for (const auto& [k, v] : counters) j.key(k).value(v);
    j.endObject();
  }
  j.endObject();
}

}  // namespace

std::string metricsToJson(const RunResult& r, const PipelineSpec& spec, const std::string& status) {
  io::JsonWriter j(2);
  j.beginObject();
  j.key("status").value(status);
  if (!r.signal_name.empty()) j.key("signal").value(r.signal_name);
  if (!r.ok && !r.error.empty()) {
    j.key("error").value(r.error);
    if (!r.failed_node.empty()) j.key("failed_node").value(r.failed_node);
  }
  j.key("pipeline").value(spec.name);
  j.key("config").value(spec.config_path);
  j.key("seed").value(static_cast<double>(spec.seed));
  writePlugins(j, spec);
  // odometry.calibration: an odometry that calibrates itself online counts its final estimates as
  // calibration_<name> (odometry.doppler_imu: scale, scale_sigma, mount_yaw_deg, ...).
  std::map<std::string, double> calibration;
  for (const auto& node : spec.nodes) {
    if (!node.descriptor || node.descriptor->role != Role::Odometry) continue;
    const auto c = r.counters.find(node.name);
    if (c != r.counters.end())
      for (const auto& [name, value] : c->second)
        if (name.rfind("calibration_", 0) == 0) calibration[name.substr(12)] = value;
    break;  // the first odometry node, whose trajectory this is
  }
  writeTrajectory(j, "odometry", r.metrics.odometry, [&] {
    if (calibration.empty()) return;
    j.key("calibration").beginObject();
    for (const auto& [name, value] : calibration) j.key(name).value(value);
    j.endObject();
  });
  writeTrajectory(j, "slam", r.metrics.slam);
  writeLoops(j, r);
  writeTiming(j, r, spec);
  writeDataAndCounters(j, r);
  j.endObject();
  return j.str() + "\n";
}

std::string loopsCsv(const RunResult& r) { return loopsCsv(r, r.loop_candidates); }

std::string loopsCsv(const RunResult& r, const std::vector<std::pair<std::string, LoopCandidate>>& records) {
  const std::vector<StampedPose> gt = sortedGroundTruth(r);
  std::vector<std::string> feature_names;
  for (const auto& [node, c] : records)
    for (const auto& [name, value] : c.features)
      if (std::find(feature_names.begin(), feature_names.end(), name) == feature_names.end())
        feature_names.push_back(name);
  std::ostringstream os;
  os << "node,query_id,candidate_id,query_stamp_s,candidate_stamp_s,rank";
  for (const auto& f : feature_names) os << "," << f;
  os << ",probability,accepted,registration_converged,tx_m,ty_m,tz_m,yaw_deg,gt_distance_m,gt_yaw_deg,direction,"
        "label_distance,outcome,gt_overlap,label_overlap,outcome_overlap\n";
  os << std::setprecision(10);
  for (const auto& [node, c] : records) {
    os << node << "," << c.query_id << "," << c.candidate_id << "," << io::formatStampSeconds(c.query_stamp_ns) << ","
       << io::formatStampSeconds(c.candidate_stamp_ns) << "," << c.rank;
    for (const auto& f : feature_names) {
      auto it = std::find_if(c.features.begin(), c.features.end(), [&](const auto& kv) { return kv.first == f; });
      os << ",";
      if (it != c.features.end()) os << it->second;
    }
    const Eigen::Vector3d t = c.T_query_candidate.translation();
    const double yaw = std::atan2(c.T_query_candidate.linear()(1, 0), c.T_query_candidate.linear()(0, 0));
    os << "," << c.probability << "," << (c.accepted ? 1 : 0) << "," << (c.registration_converged ? 1 : 0) << ","
       << t.x() << "," << t.y() << "," << t.z() << "," << yaw * 180.0 / M_PI << ",";
    const StampedPose* gq = gtNearest(gt, c.query_stamp_ns);
    const StampedPose* gc = gtNearest(gt, c.candidate_stamp_ns);
    if (gq && gc) {
      // The true relative pose: its yaw tells same-direction (≈0°) from opposite-direction (≈180°) revisits.
      const Eigen::Isometry3d T = gq->T_world_base.inverse() * gc->T_world_base;
      const double d = T.translation().norm();
      const LoopDirection direction = directionOf(T);
      const bool truth = distanceRuleTruth(d, direction, [&] { return gtOverlap(r, gt, c); });
      os << d << "," << yawDeg(T) << "," << toString(direction) << "," << (truth ? 1 : 0) << ","
         << eval::toString(eval::classifyLoop(truth, c.accepted));
    } else {
      os << ",,,,";
    }
    if (const auto o = gtOverlap(r, gt, c)) {
      const bool truth = *o >= kOverlapThreshold;
      os << "," << *o << "," << (truth ? 1 : 0) << "," << eval::toString(eval::classifyLoop(truth, c.accepted));
    } else {
      os << ",,,";
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace rslam
