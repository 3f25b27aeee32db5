// Direction-aware loop statistics of a run (framework/src/run_metrics.cpp): loops.by_direction in
// metrics.json, the direction column of loops.csv, and the distance rule for opposite-direction
// pairs (true within 6 m or when the overlap rule says true).
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval_test_support.hpp"
#include "rslam/eval/metrics.hpp"
#include "run_metrics.hpp"

namespace rslam {
namespace {

using eval::test::Json;
using eval::test::JsonReader;
using eval::test::pose;

constexpr StampNs kSecond = 1'000'000'000;

// A wall of points in the world, x in [x0, x1], y in [-5, 5], every 0.5 m, at z = 1.
std::vector<Eigen::Vector3d> wall(double x0, double x1) {
  std::vector<Eigen::Vector3d> pts;
  for (double x = x0; x <= x1 + 1e-9; x += 0.5)
    for (double y = -5.0; y <= 5.0 + 1e-9; y += 0.5) pts.emplace_back(x, y, 1.0);
  return pts;
}

// Keyframes (id = index, stamp = index + 1 s), each seeing one world scene:
//   0 (0, 0) facing +x, sees wall 10..30        3 (1, 0) facing +x, the same wall: (a) same direction
//   1 (100, 0) facing +x, sees wall 105..115    4 (120, 0) facing -x, the same wall, 20 m away: (b)
//   2 (200, 0) facing +x, sees wall 205..220    5 (201, 0) facing -x, sees wall 180..195: (c) co-located,
//                                                  opposite, disjoint views
// Candidates: A = 3→0 accepted, B = 4→1 accepted, C = 5→2 accepted, D = 3→2 rejected (same
// direction, 199 m apart).
struct Scenario {
  RunResult r;
  Scenario() {
    struct Spec {
      double x, yaw, travelled, wall_x0, wall_x1;
    };
    const std::vector<Spec> specs = {{0, 0, 0, 10, 30},   {100, 0, 100, 105, 115},    {200, 0, 200, 205, 220},
                                     {1, 0, 400, 10, 30}, {120, M_PI, 500, 105, 115}, {201, M_PI, 600, 180, 195}};
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const Spec& s = specs[i];
      const Eigen::Isometry3d T = pose(s.x, 0, 0, s.yaw);
      const StampNs t = static_cast<StampNs>(i + 1) * kSecond;
      r.ground_truth.push_back({t, T});
      Keyframe kf;
      kf.id = static_cast<std::int64_t>(i);
      kf.stamp_ns = t;
      kf.T_world_base = T;
      kf.distance_travelled_m = s.travelled;
      r.keyframes.push_back(kf);
      auto& pts = r.keyframe_points[kf.id];
      for (const auto& p : wall(s.wall_x0, s.wall_x1)) pts.push_back(T.inverse() * p);
    }
    addCandidate(3, 0, true);   // A
    addCandidate(4, 1, true);   // B
    addCandidate(5, 2, true);   // C
    addCandidate(3, 2, false);  // D
  }
  void addCandidate(std::int64_t q, std::int64_t c, bool accepted) {
    LoopCandidate lc;
    lc.query_id = q;
    lc.candidate_id = c;
    lc.query_stamp_ns = (q + 1) * kSecond;
    lc.candidate_stamp_ns = (c + 1) * kSecond;
    lc.accepted = accepted;
    lc.probability = accepted ? 0.9 : 0.1;
    lc.registration_converged = true;
    r.loop_candidates.emplace_back("loops", lc);
    if (accepted) {
      LoopConstraint l;
      l.from_id = q;
      l.to_id = c;
      l.stamp_ns = lc.query_stamp_ns;
      r.loops.push_back(l);
    }
  }
};

// loops.csv as rows of cells (header first).
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(LoopDirection, OpportunitiesAndCountsByDirection) {
  const Scenario s;
  const LoopDirectionMetrics m = computeLoopDirectionMetrics(s.r);
  ASSERT_TRUE(m.available);
  // (a) keyframe 3 revisits 0 in the same direction; (b) keyframe 4 sees 1's wall from the other
  // side, 20 m away; (c) keyframe 5 is 1 m from 2 but looks the other way: no opportunity.
  EXPECT_EQ(m.same.opportunities, 1u);
  EXPECT_EQ(m.opposite.opportunities, 1u);
  EXPECT_EQ(m.same.candidates, 2u);  // A, D
  EXPECT_EQ(m.same.accepted_true, 1u);
  EXPECT_EQ(m.same.accepted_false, 0u);
  EXPECT_EQ(m.opposite.candidates, 2u);      // B, C
  EXPECT_EQ(m.opposite.accepted_true, 1u);   // B
  EXPECT_EQ(m.opposite.accepted_false, 1u);  // C: co-located, disjoint views
  ASSERT_TRUE(m.same.recall.has_value());
  ASSERT_TRUE(m.opposite.recall.has_value());
  EXPECT_DOUBLE_EQ(*m.same.recall, 1.0);
  EXPECT_DOUBLE_EQ(*m.opposite.recall, 1.0);
  // The largest point range is keyframe 0's far wall corner, (30, ±5, 1).
  EXPECT_NEAR(m.pair_bound_m, 2.0 * std::sqrt(30.0 * 30.0 + 25.0 + 1.0) + kOverlapRadiusM, 1e-9);
}

TEST(LoopDirection, RecallCountsOnlyAcceptedTrueLoopsOfThatDirection) {
  Scenario s;
  // Reject B: the opposite opportunity is missed; the same-direction numbers do not move.
  s.r.loop_candidates[1].second.accepted = false;
  const LoopDirectionMetrics m = computeLoopDirectionMetrics(s.r);
  EXPECT_EQ(m.opposite.opportunities, 1u);
  EXPECT_EQ(m.opposite.accepted_true, 0u);
  ASSERT_TRUE(m.opposite.recall.has_value());
  EXPECT_DOUBLE_EQ(*m.opposite.recall, 0.0);
  ASSERT_TRUE(m.same.recall.has_value());
  EXPECT_DOUBLE_EQ(*m.same.recall, 1.0);
}

TEST(LoopDirection, NoGroundTruthNoDirection) {
  Scenario s;
  s.r.ground_truth.clear();
  EXPECT_FALSE(computeLoopDirectionMetrics(s.r).available);
  const Json j = JsonReader::parse(metricsToJson(s.r, PipelineSpec{}, "ok"));
  const Json& same = j["loops"]["by_direction"]["same"];
  EXPECT_EQ(same["opportunities"].type, Json::Type::Null);
  EXPECT_EQ(same["recall"].type, Json::Type::Null);
  const auto rows = parseCsv(loopsCsv(s.r));
  const std::size_t dir = column(rows[0], "direction");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << "row " << i;
    EXPECT_EQ(rows[i][dir], "") << "row " << i;
  }
}

TEST(LoopDirection, DistanceRuleAcceptsOppositePairsThatOverlap) {
  const Scenario s;
  const RunMetrics m = computeRunMetrics(s.r);
  // B (opposite, 20 m, overlapping) is true under the distance rule now: a success, not a
  // dangerous failure; C (opposite, 1 m) stays true within 6 m; D is a rejected false loop.
  ASSERT_TRUE(m.dangerous_failures && m.successes && m.safe_failures_false_rejected && m.safe_failures_true_rejected);
  EXPECT_EQ(*m.dangerous_failures, 0u);
  EXPECT_EQ(*m.successes, 3u);
  EXPECT_EQ(*m.safe_failures_false_rejected, 1u);
  EXPECT_EQ(*m.safe_failures_true_rejected, 0u);
  ASSERT_TRUE(m.loops_true_positive && m.loops_false_positive && m.loop_precision);
  EXPECT_EQ(*m.loops_true_positive, 3u);
  EXPECT_EQ(*m.loops_false_positive, 0u);
  EXPECT_DOUBLE_EQ(*m.loop_precision, 1.0);
  // The overlap rule itself is unchanged: C's views are disjoint.
  ASSERT_TRUE(m.overlap_true_positive && m.overlap_false_positive);
  EXPECT_EQ(*m.overlap_true_positive, 2u);
  EXPECT_EQ(*m.overlap_false_positive, 1u);
  // Opportunities and recall keep the pure 6 m rule: keyframes 3 and 5, both found (A, C).
  ASSERT_TRUE(m.loop_opportunities && m.loop_recall);
  EXPECT_EQ(*m.loop_opportunities, 2u);
  EXPECT_DOUBLE_EQ(*m.loop_recall, 1.0);
}

TEST(LoopDirection, SameDirectionKeepsThePureDistanceRule) {
  Scenario s;
  // Move keyframe 3 to 20 m from keyframe 0, still facing +x and seeing the same wall (10..30 m
  // world, now at -10..10 m around it): the views overlap, but a same-direction pair 20 m apart
  // is not a true loop under the distance rule.
  const Eigen::Isometry3d T = pose(20, 0, 0, 0);
  s.r.ground_truth[3].T_world_base = T;
  auto& pts = s.r.keyframe_points[3];
  pts.clear();
  for (const auto& p : wall(10, 30)) pts.push_back(T.inverse() * p);
  const RunMetrics m = computeRunMetrics(s.r);
  ASSERT_TRUE(m.dangerous_failures && m.loops_false_positive);
  EXPECT_EQ(*m.dangerous_failures, 1u);  // A
  EXPECT_EQ(*m.loops_false_positive, 1u);
  ASSERT_TRUE(m.overlap_true_positive);
  EXPECT_EQ(*m.overlap_true_positive, 2u);  // A and B overlap
}

TEST(LoopDirection, MetricsJsonHasByDirection) {
  const Scenario s;
  Scenario copy = s;
  copy.r.metrics = computeRunMetrics(copy.r);
  const Json j = JsonReader::parse(metricsToJson(copy.r, PipelineSpec{}, "ok"));
  const Json& loops = j["loops"];
  for (const char* d : {"same", "opposite"}) {
    const Json& o = loops["by_direction"][d];
    for (const char* k : {"candidates", "opportunities", "accepted_true", "accepted_false", "recall"})
      EXPECT_EQ(o[k].type, Json::Type::Number) << d << "." << k;
    EXPECT_EQ(o["opportunities"].number, 1.0) << d;
    EXPECT_EQ(o["recall"].number, 1.0) << d;
  }
  EXPECT_EQ(loops["by_direction"]["opposite"]["accepted_false"].number, 1.0);
  EXPECT_EQ(loops["by_direction"]["same"]["accepted_false"].number, 0.0);
  EXPECT_EQ(loops["by_direction"]["definition"].type, Json::Type::String);
  // The existing keys are still there, with the distance rule's numbers.
  EXPECT_EQ(loops["dangerous_failures"].number, 0.0);
  EXPECT_EQ(loops["successes"].number, 3.0);
  EXPECT_EQ(loops["opportunities"].number, 2.0);
  EXPECT_EQ(loops["overlap_rule"]["false_positive"].number, 1.0);
}

TEST(LoopDirection, LoopsCsvDirectionColumn) {
  Scenario s;
  // E: a candidate whose query is not covered by ground truth (no direction).
  s.addCandidate(99, 0, false);
  const auto rows = parseCsv(loopsCsv(s.r));
  ASSERT_EQ(rows.size(), 6u);  // header + A, B, C, D, E
  const auto& h = rows[0];
  const std::size_t dir = column(h, "direction");
  EXPECT_EQ(dir, column(h, "gt_yaw_deg") + 1);
  EXPECT_EQ(dir + 1, column(h, "label_distance"));
  const std::size_t label = column(h, "label_distance"), outcome = column(h, "outcome"),
                    label_overlap = column(h, "label_overlap");
  for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_EQ(rows[i].size(), h.size()) << "row " << i;
  // A
  EXPECT_EQ(rows[1][dir], "same");
  EXPECT_EQ(rows[1][label], "1");
  EXPECT_EQ(rows[1][outcome], "success");
  // B: opposite, 20 m apart, overlapping: true under the distance rule now.
  EXPECT_EQ(rows[2][dir], "opposite");
  EXPECT_NEAR(std::stod(rows[2][column(h, "gt_distance_m")]), 20.0, 1e-9);
  EXPECT_EQ(rows[2][label], "1");
  EXPECT_EQ(rows[2][outcome], "success");
  EXPECT_EQ(rows[2][label_overlap], "1");
  // C: opposite, co-located, disjoint: true within 6 m, false under the overlap rule.
  EXPECT_EQ(rows[3][dir], "opposite");
  EXPECT_EQ(rows[3][label], "1");
  EXPECT_EQ(rows[3][label_overlap], "0");
  EXPECT_EQ(rows[3][column(h, "outcome_overlap")], "dangerous_failure");
  // D
  EXPECT_EQ(rows[4][dir], "same");
  EXPECT_EQ(rows[4][label], "0");
  EXPECT_EQ(rows[4][outcome], "safe_failure_false_rejected");
  // E: unknown ground truth, empty cells.
  EXPECT_EQ(rows[5][dir], "");
  EXPECT_EQ(rows[5][label], "");
}

// The overlap rule's query points are a subsample (keyframe_points), its match side the keyframe's
// whole cloud (keyframe_clouds): a thinned match cloud is a different test. Keyframe 4 (facing -x,
// 20 m from keyframe 1) sees a wall 0.8 m beside keyframe 1's: its points lie within 1 m of
// a match point only where one is within 0.6 m along the wall. Keyframe 1's whole cloud has a
// point every 0.1 m (every query point covered); its subsample one every 6 m (a fifth covered).
TEST(LoopDirection, OverlapRuleMatchesAgainstTheWholeCloud) {
  Scenario s;
  const Eigen::Isometry3d T1 = s.r.ground_truth[1].T_world_base, T4 = s.r.ground_truth[4].T_world_base;
  auto cloud = std::make_shared<RadarCloud>();
  std::vector<Eigen::Vector3d> thinned, query;
  for (int i = 0; i <= 600; ++i) {
    const Eigen::Vector3d p(80.0 + 0.1 * i, 4.0, 1.0);  // the wall x 80..140 at y = 4
    cloud->push_back((T1.inverse() * p).cast<float>(), 0.0F, 0.0F);
    if (i % 60 == 0) thinned.push_back(T1.inverse() * p);
    query.push_back(T4.inverse() * Eigen::Vector3d(80.0 + 0.1 * i, 4.8, 1.0));
  }
  s.r.keyframe_points[1] = thinned;
  s.r.keyframe_points[4] = query;
  // Without whole clouds the subsample is both sides, as before: B is false.
  {
    const LoopDirectionMetrics m = computeLoopDirectionMetrics(s.r);
    EXPECT_EQ(m.opposite.accepted_true, 0u);
    EXPECT_EQ(m.opposite.accepted_false, 2u);  // B and C
    EXPECT_EQ(m.opposite.opportunities, 0u);
  }
  s.r.keyframe_clouds[1] = cloud;
  const LoopDirectionMetrics m = computeLoopDirectionMetrics(s.r);
  EXPECT_EQ(m.opposite.accepted_true, 1u);   // B
  EXPECT_EQ(m.opposite.accepted_false, 1u);  // C
  EXPECT_EQ(m.opposite.opportunities, 1u);
  const auto rows = parseCsv(loopsCsv(s.r));
  const std::size_t q = column(rows[0], "query_id"), o = column(rows[0], "gt_overlap");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][q] == "4") {
      EXPECT_DOUBLE_EQ(std::stod(rows[i][o]), 1.0);
    }
  }
}

TEST(OverlapIndex, AgreesWithOverlapFraction) {
  // Two random clouds, partly overlapping; the index in the match cloud's frame with the query
  // moved by T must give overlapFraction of the query against the match cloud moved by T⁻¹.
  std::uint64_t state = 12345;
  const auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / static_cast<double>(1ULL << 53);
  };
  std::vector<Eigen::Vector3d> query, match;
  for (int i = 0; i < 300; ++i) query.emplace_back(uniform(0, 20), uniform(-5, 5), uniform(0, 2));
  for (int i = 0; i < 300; ++i) match.emplace_back(uniform(8, 28), uniform(-5, 5), uniform(0, 2));
  const Eigen::Isometry3d T_match_query = pose(1.0, -0.5, 0.1, 0.2);
  std::vector<Eigen::Vector3d> match_in_query;
  for (const auto& p : match) match_in_query.push_back(T_match_query.inverse() * p);
  const double expected = eval::overlapFraction(query, match_in_query, 1.0);
  const eval::OverlapIndex index(match, 1.0);
  EXPECT_GT(expected, 0.05);
  EXPECT_LT(expected, 0.95);
  EXPECT_NEAR(index.fraction(query, T_match_query), expected, 1e-12);
  EXPECT_DOUBLE_EQ(index.fraction(match), 1.0);
  EXPECT_DOUBLE_EQ(eval::OverlapIndex(match_in_query, 1.0).fraction(query), expected);
  for (double threshold = 0.0; threshold <= 1.0; threshold += 0.01)
    EXPECT_EQ(index.fractionAtLeast(query, T_match_query, threshold), expected >= threshold) << threshold;
  EXPECT_FALSE(index.fractionAtLeast({}, T_match_query, 0.0));
  EXPECT_THROW(eval::OverlapIndex(match, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rslam
