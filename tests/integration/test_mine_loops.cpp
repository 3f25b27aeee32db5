// Loop closure where the paper stops (issue #12), end to end, on a shortened simulated mine (seed
// 303; the mine's models were trained on seed 101, the opposite-direction verifier on seeds
// 101-110, at full scale). Its tunnels are degenerate along their axes and are revisited in both
// directions: loops must be accepted, at least one of them opposite-direction, and none of them be
// false under either truth rule, in either direction.
// The 4D test runs the recall-first file configs/radar4d/tbv_mine_reach.yaml (the anchored prior
// trusted over 800 m, no online scale calibration) on half the mine (route 0.5): an
// opposite-direction loop in a tunnel needs an anchor — an earlier verified opposite loop at a
// junction or bend that observed every translation — and on the 0.3 route of the other short-mine
// tests the revisits come before any anchor (scripts/opposite_stages.py on that run: 48 queries
// without an anchor, the rest rejected by the verifier). In session 14 the default tbv_mine.yaml
// verified no anchor on the half route either (130 of its opposite queries with a candidate within
// 15 m waited for one, 0 opposite loops; docs/results.md "Session 14"); with its 800 m reach since
// session 22 it has anchors there. Measured with tbv_mine_reach.yaml
// (anchor_deferred on): 231 opposite-direction loops, 44 of them accepted late, when an anchor
// came; none false, 0 / 0 dangerous (187 without anchor_deferred). Session 18, with the odometry's
// non-holonomic constraint and the facing gate: 235, 45 late, none false, 0 / 0 dangerous.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <optional>
#include <set>
#include <vector>
#include <string>
#include <tuple>

#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"
#include "rslam/testing/run_config.hpp"

using namespace rslam;

namespace {
// The short mine (seed 303, route scaled by `route_length_scale`) through `config` (relative to the
// source tree), with `extra` overrides.
RunResult runShortMine(const std::string& relative_config, const std::string& route_length_scale,
                       const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides = {"nodes.data.params.seed=303",
                                        "nodes.data.params.route_length_scale=" + route_length_scale};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return rslam::testing::runConfig(relative_config, overrides, "rslam-mine");
}

// Loops were accepted, and none is dangerous under either truth rule.
void expectLoopsWithoutDangerousFailures(const RunMetrics& m) {
  EXPECT_GT(m.loops_accepted, 0u);
  ASSERT_TRUE(m.dangerous_failures.has_value());
  EXPECT_EQ(*m.dangerous_failures, 0u);
  ASSERT_TRUE(m.overlap_dangerous_failures.has_value());
  EXPECT_EQ(*m.overlap_dangerous_failures, 0u);
}
// Each of `queries` has exactly one loop constraint (edges moved later, reanchor_on_estimate, replace
// it and are not counted).
void expectOneLoopPerQuery(const RunResult& r, const std::set<std::int64_t>& queries) {
  for (const std::int64_t q : queries)
    EXPECT_EQ(std::count_if(r.loops.begin(), r.loops.end(),
                            [&](const LoopConstraint& l) { return l.from_id == q && l.replaces_to_id < 0; }),
              1)
        << "query " << q;
}
}  // namespace

TEST(MineLoops, HalfMineClosesLoopsInBothDirectionsWithoutDangerousFailures) {
  const RunResult r = runShortMine("configs/radar4d/tbv_mine_reach.yaml", "0.5");
  ASSERT_TRUE(r.ok) << r.error;
  expectLoopsWithoutDangerousFailures(r.metrics);
  ASSERT_TRUE(r.metrics.odometry.ate_m && r.metrics.slam.ate_m);

  const YAML::Node j = YAML::LoadFile(r.run_dir + "/metrics.json");
  const YAML::Node opposite = j["loops"]["by_direction"]["opposite"];
  ASSERT_TRUE(opposite.IsMap()) << "metrics.json has no loops.by_direction.opposite";
  EXPECT_GT(opposite["opportunities"].as<int>(), 0);
  EXPECT_GE(opposite["accepted_true"].as<int>(), 1);
  EXPECT_EQ(opposite["accepted_false"].as<int>(), 0);
  const YAML::Node same = j["loops"]["by_direction"]["same"];
  EXPECT_GE(same["accepted_true"].as<int>(), 1);
  EXPECT_EQ(same["accepted_false"].as<int>(), 0);
  // The registration reported tunnel candidates degenerate (not every candidate is a junction).
  EXPECT_GT(j["counters"]["loops"]["candidates_degenerate"].as<double>(), 0.0);

  // anchor_deferred (set by the file): candidates that waited for an anchor were accepted when one came, each as the
  // node's revised decision on a record it had rejected — one record per query and rank, the
  // revised ones accepted and marked with how long after their query the decision came, one loop
  // per revised query.
  const YAML::Node counters = j["counters"]["loops_opposite"];
  ASSERT_TRUE(counters["deferred_accepted"]) << "no deferred candidate was accepted: the test shows nothing";
  const auto deferred_accepted = static_cast<std::size_t>(counters["deferred_accepted"].as<double>());
  EXPECT_GT(deferred_accepted, 0u);
  EXPECT_GE(counters["candidates_deferred"].as<double>(), counters["deferred_accepted"].as<double>());
  std::set<std::tuple<std::string, std::int64_t, int>> seen;
  std::set<std::int64_t> revised_queries;
  for (const auto& [node, c] : r.loop_candidates) {
    EXPECT_TRUE(seen.emplace(node, c.query_id, c.rank).second)
        << node << " query " << c.query_id << " rank " << c.rank << " recorded twice";
    const auto late =
        std::find_if(c.features.begin(), c.features.end(), [](const auto& f) { return f.first == "decided_after_s"; });
    if (late == c.features.end()) continue;
    EXPECT_EQ(node, "loops_opposite");
    EXPECT_TRUE(c.accepted);
    EXPECT_GT(late->second, 0.0);
    revised_queries.insert(c.query_id);
  }
  EXPECT_EQ(revised_queries.size(), deferred_accepted);
  expectOneLoopPerQuery(r, revised_queries);
  boost::filesystem::remove_all(r.run_dir);
}

// The same half mine through tbv_mine.yaml with the same-direction node's consistency check on
// (consistency_window_m; off in the shipped file, docs/results.md session 23), the rejected kept as
// contenders (consistency_contenders): the real node records, for every candidate it judges, how
// many of its recent loops it compared with, how many agreed and how many contenders did, and
// accepts none that the disagreeing outnumber; a contender accepted late is the node's revised
// decision on the record it had rejected (one record per query and rank, one loop per query).
TEST(MineLoops, ConsistencyCheckJudgesSameDirectionLoopsAgainstTheirRevisitsRecentLoops) {
  const RunResult r =
      runShortMine("configs/radar4d/tbv_mine.yaml", "0.5",
                   {"nodes.loops.params.consistency_window_m=20.0", "nodes.loops.params.consistency_min_loops=1",
                    "nodes.loops.params.consistency_contenders=true"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.metrics.loops_accepted, 0u);
  const auto feature = [](const LoopCandidate& c, const std::string& name) -> std::optional<double> {
    for (const auto& [k, v] : c.features)
      if (k == name) return v;
    return std::nullopt;
  };
  std::size_t judged = 0, compared = 0, accepted_compared = 0;
  std::set<std::pair<std::string, std::pair<std::int64_t, int>>> seen;
  std::set<std::int64_t> late_queries;
  for (const auto& [node, c] : r.loop_candidates) {
    EXPECT_TRUE(seen.insert({node, {c.query_id, c.rank}}).second)
        << node << " query " << c.query_id << " rank " << c.rank << " recorded twice";
    const auto comparable = feature(c, "recent_loops_comparable"), consistent = feature(c, "recent_loops_consistent");
    if (node != "loops") {
      EXPECT_FALSE(comparable) << node << " has the check off but records it";
      continue;
    }
    ASSERT_TRUE(comparable && consistent) << "query " << c.query_id << " rank " << c.rank;
    const auto contenders = feature(c, "recent_contenders_consistent");
    ASSERT_TRUE(contenders) << "query " << c.query_id << " rank " << c.rank;
    ++judged;
    EXPECT_LE(*consistent, *comparable);
    if (*comparable > 0) ++compared;
    if (feature(c, "decided_after_s")) {
      // Rejected when judged, accepted when a later candidate it agreed with passed.
      EXPECT_TRUE(c.accepted);
      EXPECT_GT(*feature(c, "decided_after_s"), 0.0);
      late_queries.insert(c.query_id);
    } else if (c.accepted && *comparable >= 1) {
      ++accepted_compared;
      EXPECT_GE(*consistent + *contenders, *comparable - *consistent)
          << "accepted against its recent loops: query " << c.query_id;
    }
  }
  EXPECT_GT(judged, 0u);
  EXPECT_GT(compared, 0u) << "no candidate had a recent loop to compare with: the test shows nothing";
  EXPECT_GT(accepted_compared, 0u);
  const YAML::Node j = YAML::LoadFile(r.run_dir + "/metrics.json");
  const YAML::Node late = j["counters"]["loops"]["contenders_accepted"];
  EXPECT_EQ(late ? static_cast<std::size_t>(late.as<double>()) : 0u, late_queries.size());
  expectOneLoopPerQuery(r, late_queries);
  boost::filesystem::remove_all(r.run_dir);
}

// The half mine through tbv_mine.yaml with no loop allowed to become an anchor
// (anchor_min_translation_fraction 1: never met), as on a route where no junction registration is
// verified (fresh seed 389, session 24): every verified opposite candidate waits for an anchor.
// With anchor_fallback_after_m each waiting candidate is judged, once it is that far behind, with the
// graph's estimate (fed back) along the axis: the real node closes opposite loops without an anchor,
// each as its revised decision on a record it had rejected, marked as placed by the fallback and
// decided after at least the wait; none false under either truth rule, none dangerous.
TEST(MineLoops, AnchorFallbackClosesOppositeLoopsOnARouteWithoutAnchors) {
  const double wait_m = 200.0;
  const RunResult r = runShortMine("configs/radar4d/tbv_mine.yaml", "0.5",
                                   {"nodes.loops_opposite.params.anchor_min_translation_fraction=1.0",
                                    "nodes.loops_opposite.feedback=[graph.estimate]",
                                    "nodes.loops_opposite.params.anchor_fallback_after_m=" + std::to_string(wait_m)});
  ASSERT_TRUE(r.ok) << r.error;
  expectLoopsWithoutDangerousFailures(r.metrics);
  const YAML::Node j = YAML::LoadFile(r.run_dir + "/metrics.json");
  const YAML::Node counters = j["counters"]["loops_opposite"];
  EXPECT_FALSE(counters["priors_from_anchor"]) << "a loop became an anchor";
  ASSERT_TRUE(counters["deferred_fallback_accepted"]) << "no opposite loop was closed by the fallback";
  const auto by_fallback = static_cast<std::size_t>(counters["deferred_fallback_accepted"].as<double>());
  EXPECT_GT(by_fallback, 0u);
  EXPECT_GE(counters["deferred_fallback_judged"].as<double>(), static_cast<double>(by_fallback));
  EXPECT_FALSE(counters["fallback_priors_from_odometry"]) << "the estimate was fed back: it must be used";
  const YAML::Node opposite = j["loops"]["by_direction"]["opposite"];
  EXPECT_GE(opposite["accepted_true"].as<int>(), 1);
  EXPECT_EQ(opposite["accepted_false"].as<int>(), 0);
  // Records: one per query and rank; the fallback's accepted, marked, decided at least the wait after
  // their query (the route's speed is below 2 m/s: 200 m take more than 100 s).
  std::set<std::tuple<std::string, std::int64_t, int>> seen;
  std::set<std::int64_t> fallback_queries;
  for (const auto& [node, c] : r.loop_candidates) {
    EXPECT_TRUE(seen.emplace(node, c.query_id, c.rank).second)
        << node << " query " << c.query_id << " rank " << c.rank << " recorded twice";
    std::optional<double> fallback, late;
    for (const auto& [k, v] : c.features) {
      if (k == "fallback_prior") fallback = v;
      if (k == "decided_after_s") late = v;
    }
    if (!fallback) continue;
    EXPECT_EQ(node, "loops_opposite");
    EXPECT_TRUE(c.accepted);
    ASSERT_TRUE(late) << "query " << c.query_id;
    EXPECT_GT(*late, wait_m / 2.0) << "query " << c.query_id;
    fallback_queries.insert(c.query_id);
  }
  EXPECT_EQ(fallback_queries.size(), by_fallback);
  expectOneLoopPerQuery(r, fallback_queries);
  boost::filesystem::remove_all(r.run_dir);
}

// The same short mine (route scaled to 30 %, seed 303) with the spinning pipeline,
// configs/spinning/tbv_mine.yaml (mine models trained on seed 101, the degenerate-loop gate set on
// seeds 101–105). A 360° radar sees the same walls from both directions: this is where the
// issue's "at least one accepted opposite-direction loop" is met (measured with the gyro yaw prior
// of session 17: 37 loops, none false, opposite-direction recall 0.135 of 133 opportunities; with
// the median speed alone, session 16, 12 loops and 0.094 of 127; before it 10 loops, 25 of 131;
// docs/results.md).
TEST(MineLoops, SpinningShortMineClosesOppositeDirectionLoopsWithoutDangerousFailures) {
  const RunResult r = runShortMine("configs/spinning/tbv_mine.yaml", "0.3");
  ASSERT_TRUE(r.ok) << r.error;
  expectLoopsWithoutDangerousFailures(r.metrics);
  const YAML::Node j = YAML::LoadFile(r.run_dir + "/metrics.json");
  const YAML::Node opposite = j["loops"]["by_direction"]["opposite"];
  ASSERT_TRUE(opposite.IsMap());
  EXPECT_GE(opposite["accepted_true"].as<int>(), 1);
  EXPECT_EQ(opposite["accepted_false"].as<int>(), 0);
  EXPECT_EQ(j["loops"]["by_direction"]["same"]["accepted_false"].as<int>(), 0);
  // The gate did reject tunnel loops that rest on the odometry.
  EXPECT_GT(j["counters"]["loops"]["candidates_degenerate_beyond_odometry"].as<double>(), 0.0);
  boost::filesystem::remove_all(r.run_dir);
}
