// The paper's system end to end on the simulated small world (a ~100 m forest loop driven
// twice), with the shipped forest models (trained on seed 101; this test uses seed 303).
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <algorithm>
#include <fstream>
#include <cmath>
#include <map>

#include "rslam/framework/config.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"
#include "rslam/testing/run_config.hpp"

using namespace rslam;

namespace {
const std::string kConfig = std::string(RSLAM_SOURCE_DIR) + "/configs/radar4d/tbv.yaml";

RunResult runConfig(const std::string& config, const std::vector<std::string>& overrides) {
  return rslam::testing::runConfig(config, overrides, "rslam-loop");
}

RunResult runSmall(const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = {"nodes.data.params.world=small", "nodes.data.params.seed=303"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return runConfig(kConfig, overrides);
}
}  // namespace

TEST(LoopClosure, SlamBeatsOdometryOnTheSmallWorldWithoutDangerousFailures) {
  const RunResult r = runSmall({});
  ASSERT_TRUE(r.ok) << r.error;
  const RunMetrics& m = r.metrics;
  ASSERT_TRUE(m.odometry.ate_m && m.slam.ate_m);
  EXPECT_GE(m.loops_accepted, 1u);
  EXPECT_LT(*m.slam.ate_m, *m.odometry.ate_m) << "odometry ATE " << *m.odometry.ate_m << " m, SLAM " << *m.slam.ate_m;
  ASSERT_TRUE(m.dangerous_failures.has_value());
  EXPECT_EQ(*m.dangerous_failures, 0u);
  EXPECT_GT(m.loop_candidates, m.loops_accepted);  // candidates were judged, not all believed
  // Judged by scan overlap instead of distance, the accepted loops are also true.
  ASSERT_TRUE(m.overlap_dangerous_failures.has_value());
  EXPECT_EQ(*m.overlap_dangerous_failures, 0u);
  EXPECT_GT(*m.overlap_true_positive, 0u);
}

TEST(LoopClosure, VerifierThatRejectsEverythingLeavesTheOdometry) {
  const RunResult r = runSmall({"nodes.loops.params.threshold=1.0"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.metrics.loops_accepted, 0u);
  EXPECT_GT(r.metrics.loop_candidates, 0u);
  // With no loop edge the optimised keyframes are the odometry keyframes.
  std::map<StampNs, Eigen::Isometry3d> odom;
  for (const auto& p : r.odometry) odom[p.stamp_ns] = p.T_world_base;
  ASSERT_FALSE(r.slam.empty());
  for (const auto& p : r.slam) {
    auto it = odom.find(p.stamp_ns);
    ASSERT_NE(it, odom.end());
    EXPECT_LT((it->second.translation() - p.T_world_base.translation()).norm(), 1e-6);
  }
}

// The odometry consistency gate: true loops agree with the odometry's yaw within the drift, so a
// generous gate keeps every accepted loop; a gate of zero tolerance rejects them all.
TEST(LoopClosure, OdometryYawGateKeepsConsistentLoopsAndRejectsTheRest) {
  const RunResult open = runSmall({});
  const RunResult gated = runSmall({"nodes.loops.params.max_yaw_disagreement_deg=20"});
  const RunResult strict =
      runSmall({"nodes.loops.params.max_yaw_disagreement_deg=1e-9", "nodes.loops.params.yaw_drift_deg_per_100m=0"});
  ASSERT_TRUE(open.ok && gated.ok && strict.ok) << open.error << gated.error << strict.error;
  ASSERT_GE(open.metrics.loops_accepted, 1u);
  EXPECT_EQ(gated.metrics.loops_accepted, open.metrics.loops_accepted);
  EXPECT_EQ(strict.metrics.loops_accepted, 0u);
  EXPECT_EQ(strict.metrics.loop_candidates, open.metrics.loop_candidates);
}

// The degenerate-loop gate (issue #12): a loop whose registration could not observe a
// translation direction rests on the odometry along it, and is rejected beyond
// degenerate_max_travelled_m of path; every other decision is left as it was. A high
// registration degeneracy threshold makes many of the forest's candidates "degenerate" so that
// the gate has something to reject.
TEST(LoopClosure, DegenerateLoopGateRejectsOnlyLoopsThatRestOnTheOdometry) {
  const std::string flag_many = "nodes.loops.params.registration.params.degeneracy_threshold=0.3";
  const RunResult open = runSmall({flag_many});
  const RunResult gated = runSmall({flag_many, "nodes.loops.params.degenerate_max_travelled_m=1e-6"});
  ASSERT_TRUE(open.ok && gated.ok) << open.error << gated.error;
  auto feature = [](const LoopCandidate& c, const std::string& name) {
    for (const auto& [k, v] : c.features)
      if (k == name) return v;
    return -1.0;
  };
  std::map<std::pair<std::int64_t, std::int64_t>, bool> accepted_open;
  std::size_t degenerate_accepted_open = 0;
  for (const auto& [node, c] : open.loop_candidates) {
    accepted_open[{c.query_id, c.candidate_id}] = c.accepted;
    degenerate_accepted_open += c.accepted && feature(c, "reg_unobservable") > 0.0;
  }
  ASSERT_GT(degenerate_accepted_open, 0u) << "no accepted degenerate loop to gate: the test checks nothing";
  ASSERT_EQ(gated.loop_candidates.size(), open.loop_candidates.size());
  std::size_t degenerate = 0;
  for (const auto& [node, c] : gated.loop_candidates) {
    const auto it = accepted_open.find({c.query_id, c.candidate_id});
    ASSERT_NE(it, accepted_open.end());
    if (feature(c, "reg_unobservable") > 0.0) {
      ++degenerate;
      EXPECT_FALSE(c.accepted) << c.query_id << " -> " << c.candidate_id;
    } else {
      EXPECT_EQ(c.accepted, it->second) << c.query_id << " -> " << c.candidate_id;
    }
  }
  EXPECT_GT(degenerate, 0u);
  EXPECT_EQ(gated.metrics.loops_accepted + degenerate_accepted_open, open.metrics.loops_accepted);
  EXPECT_GE(gated.counters.at("loops").at("candidates_degenerate_beyond_odometry"), double(degenerate_accepted_open));
}

// Any descriptor plugin in the loop node (issue #14): descriptor.polar_fourier replaces
// ScanContext through the `descriptor` component, retrieval and judging run unchanged, and the
// candidates are its own (its d_sc, its retrieval), with the same safety.
TEST(LoopClosure, ADescriptorPluginReplacesScanContextInTheLoopNode) {
  const RunResult sc = runSmall({});
  const RunResult pf = runSmall({"nodes.loops.params.descriptor=descriptor.polar_fourier"});
  ASSERT_TRUE(sc.ok && pf.ok) << sc.error << pf.error;
  ASSERT_GT(pf.metrics.loop_candidates, 0u);
  double differ = 0.0;
  std::map<std::pair<std::int64_t, std::int64_t>, double> d_sc;
  for (const auto& [node, c] : sc.loop_candidates)
    for (const auto& [k, v] : c.features)
      if (k == "d_sc") d_sc[{c.query_id, c.candidate_id}] = v;
  for (const auto& [node, c] : pf.loop_candidates)
    for (const auto& [k, v] : c.features)
      if (k == "d_sc") {
        auto it = d_sc.find({c.query_id, c.candidate_id});
        if (it == d_sc.end() || std::abs(it->second - v) > 1e-6) differ += 1.0;
      }
  EXPECT_GT(differ, 0.5 * static_cast<double>(pf.metrics.loop_candidates))
      << "the polar Fourier run judged ScanContext's candidates with ScanContext's distances";
  ASSERT_TRUE(pf.metrics.dangerous_failures.has_value());
  EXPECT_EQ(*pf.metrics.dangerous_failures, 0u);
}

// Feedback (issue #12): an incremental pose graph feeds its current estimate back to the loop
// node (`feedback: [graph.estimate]`, a cycle the pipeline accepts only when declared so), which
// takes the relative pose along unobservable directions and its reanchoring from it. The
// registration guesses and measures stay the odometry's, so every candidate is judged exactly as
// without feedback; the estimate reached the node (its counter), the graph optimised while
// running, and the run stays as safe.
TEST(LoopClosure, FedBackEstimateChangesWhereLoopsPointNotHowCandidatesAreJudged) {
  const std::string flag_many = "nodes.loops.params.registration.params.degeneracy_threshold=0.3";
  const std::vector<std::string> feedback = {
      flag_many, "nodes.graph.params.mode=incremental", "nodes.loops.feedback=[graph.estimate]",
      "nodes.loops.params.along_axis_from_odometry=true", "nodes.loops.params.along_axis_prior=estimate"};
  {
    ConfigNode root = loadConfigFile(kConfig);
    for (const auto& o : feedback) applyOverride(root, o);
    PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, kConfig)));
    const PipelineSpec spec = buildPipeline(root, kConfig, registry);
    const auto fed = std::count_if(spec.edges.begin(), spec.edges.end(), [&](const PipelineEdge& e) {
      return e.feedback && spec.nodes[e.producer].name == "graph" && spec.nodes[e.consumer].name == "loops";
    });
    EXPECT_EQ(fed, 1);
    // Without the declaration the same edge is a cycle.
    ConfigNode cyclic = loadConfigFile(kConfig);
    applyOverride(cyclic, "nodes.loops.inputs=[odom.keyframe, graph.estimate]");
    EXPECT_THROW(buildPipeline(cyclic, kConfig, registry), ConfigError);
  }
  const RunResult plain = runSmall({flag_many, "nodes.loops.params.along_axis_from_odometry=true"});
  const RunResult fed = runSmall(feedback);
  ASSERT_TRUE(plain.ok && fed.ok) << plain.error << fed.error;
  ASSERT_GT(plain.metrics.loops_accepted, 0u);
  ASSERT_EQ(fed.loop_candidates.size(), plain.loop_candidates.size());
  std::size_t moved = 0;  // loop poses the estimate changed (along an unobservable direction)
  for (std::size_t i = 0; i < fed.loop_candidates.size(); ++i) {
    const LoopCandidate &a = plain.loop_candidates[i].second, &b = fed.loop_candidates[i].second;
    EXPECT_EQ(a.query_id, b.query_id);
    EXPECT_EQ(a.rank, b.rank);
    EXPECT_EQ(a.accepted, b.accepted) << a.query_id;
    EXPECT_DOUBLE_EQ(a.probability, b.probability) << a.query_id;
    moved += (a.T_query_candidate.translation() - b.T_query_candidate.translation()).norm() > 1e-3;
  }
  EXPECT_GT(moved, 0u) << "the fed-back estimate changed no loop pose: it was not used";
  EXPECT_GT(fed.counters.at("loops").at("priors_from_estimate"), 0.0);
  EXPECT_GT(fed.counters.at("graph").at("optimisations"), 1.0);
  EXPECT_EQ(plain.counters.at("loops").count("priors_from_estimate"), 0u);
  ASSERT_TRUE(fed.metrics.slam.ate_m && fed.metrics.odometry.ate_m && fed.metrics.dangerous_failures);
  EXPECT_LT(*fed.metrics.slam.ate_m, *fed.metrics.odometry.ate_m);
  EXPECT_EQ(*fed.metrics.dangerous_failures, 0u);
}

// reanchor_on_estimate: accepted degenerate loops are placed again under each new estimate; a loop
// whose edge lands on another keyframe goes out again replacing its old edge. Same candidates and
// decisions as without; the run's loops and records are where each loop ended (the graph moved the
// same edges), the replaced records are kept in loop_revisions.csv and counted in metrics.json.
// On the short mine (configs/radar4d/tbv_mine.yaml, seed 303, route 0.3), whose tunnels leave
// loops degenerate along their axes, with the odometry as it was before session 10 (no online
// calibration, radar mount at the base origin): its metres of drift are what the graph's estimate
// corrects mid-run, so edges move (3 here). The calibrated odometry drifts too little on this short
// route for an edge to land on another keyframe, and the small world's estimate moves pairs by
// centimetres: neither would show the mechanism.
TEST(LoopClosure, MovedEdgesReplaceTheLoopsTheyMoveInTheGraphAndTheRecords) {
  const std::string mine = std::string(RSLAM_SOURCE_DIR) + "/configs/radar4d/tbv_mine.yaml";
  const std::vector<std::string> short_mine = {
      "nodes.data.params.seed=303", "nodes.data.params.route_length_scale=0.3",
      "nodes.odom.params.calibrate_scale=false", "nodes.odom.params.calibrate_mount_yaw=false",
      "nodes.odom.params.T_base_radar=[0,0,0,0,0,0,1]",
      // The file's loop weight before session 26: under the observed-directions weight the estimate
      // moves no edge here (the full mine's seed 202: 2 moved edges, 53 before), and this test is
      // about moving them.
      "nodes.graph.params.loop_information=measured", "nodes.graph.params.loop_information_scale=1e-2"};
  std::vector<std::string> fed = short_mine;
  for (const char* node : {"loops", "loops_opposite"})
    fed.push_back(std::string("nodes.") + node + ".params.reanchor_on_estimate=false");
  const RunResult still = runConfig(mine, fed);
  const RunResult moved = runConfig(mine, short_mine);
  ASSERT_TRUE(still.ok && moved.ok) << still.error << moved.error;
  ASSERT_GT(still.metrics.loops_accepted, 0u);
  // The same candidates judged the same way, in the same order (moved records take their place).
  ASSERT_EQ(moved.loop_candidates.size(), still.loop_candidates.size());
  ASSERT_EQ(moved.loops.size(), still.loops.size());
  for (std::size_t i = 0; i < still.loop_candidates.size(); ++i) {
    const LoopCandidate &a = still.loop_candidates[i].second, &b = moved.loop_candidates[i].second;
    EXPECT_EQ(a.query_id, b.query_id);
    EXPECT_EQ(a.rank, b.rank);
    EXPECT_EQ(a.accepted, b.accepted);
    EXPECT_DOUBLE_EQ(a.probability, b.probability);
  }
  double moved_edges = 0.0;  // both loop nodes may move edges
  for (const char* node : {"loops", "loops_opposite"}) {
    const auto& counters = moved.counters.at(node);
    if (counters.count("moved_edges")) moved_edges += counters.at("moved_edges");
  }
  ASSERT_GT(moved_edges, 0.0) << "no edge moved: the test shows nothing";
  EXPECT_EQ(moved.moved_loop_candidates.size(), static_cast<std::size_t>(moved_edges));
  EXPECT_EQ(moved.metrics.moved_records, moved.moved_loop_candidates.size());
  // Every replaced record was accepted, and its loop now ends elsewhere.
  for (const auto& [node, old] : moved.moved_loop_candidates) {
    EXPECT_TRUE(old.accepted);
    const auto final_record =
        std::find_if(moved.loop_candidates.begin(), moved.loop_candidates.end(), [&](const auto& x) {
          return x.first == node && x.second.query_id == old.query_id && x.second.rank == old.rank;
        });
    ASSERT_NE(final_record, moved.loop_candidates.end());
    EXPECT_TRUE(final_record->second.accepted);
  }
  // The run's loop constraints are where the records say: each has its accepted record.
  for (const LoopConstraint& l : moved.loops) {
    const bool recorded = std::any_of(moved.loop_candidates.begin(), moved.loop_candidates.end(), [&](const auto& x) {
      return x.second.accepted && x.second.query_id == l.from_id && x.second.candidate_id == l.to_id;
    });
    EXPECT_TRUE(recorded) << "loop " << l.from_id << " -> " << l.to_id << " has no record";
  }
  // The graph moved edges too (no extra loop edges, none it could not find).
  const auto& graph = moved.counters.at("graph");
  EXPECT_EQ(graph.at("loop_edges"), still.counters.at("graph").at("loop_edges"));
  EXPECT_GT(graph.count("moved_loop_edges"), 0u);
  EXPECT_EQ(graph.count("moved_loop_edges_not_found"), 0u);
  // What is written: the replaced records, and the figures had nothing moved.
  ASSERT_FALSE(moved.run_dir.empty());
  std::ifstream revisions(moved.run_dir + "/loop_revisions.csv");
  ASSERT_TRUE(revisions.good());
  std::size_t lines = 0;
  for (std::string line; std::getline(revisions, line);) ++lines;
  EXPECT_EQ(lines, moved.moved_loop_candidates.size() + 1);  // + header
  EXPECT_NE(moved.metrics_json.find("\"moved_edges\""), std::string::npos);
  ASSERT_TRUE(moved.metrics.dangerous_as_first_accepted && still.metrics.dangerous_failures);
  EXPECT_FALSE(boost::filesystem::exists(still.run_dir + "/loop_revisions.csv"));
}

// An incremental pose graph optimises while running (for feedback) but, by default, solves the
// final problem from the odometry like batch mode: with the same loops it ends where batch ends.
TEST(LoopClosure, IncrementalGraphEndsWhereBatchEndsForTheSameLoops) {
  const RunResult batch = runSmall({});
  const RunResult incremental = runSmall({"nodes.graph.params.mode=incremental"});
  ASSERT_TRUE(batch.ok && incremental.ok) << batch.error << incremental.error;
  ASSERT_GT(batch.metrics.loops_accepted, 0u);
  EXPECT_GT(incremental.counters.at("graph").at("optimisations"), 1.0);
  ASSERT_EQ(incremental.slam.size(), batch.slam.size());
  for (std::size_t i = 0; i < batch.slam.size(); ++i) {
    EXPECT_EQ(incremental.slam[i].stamp_ns, batch.slam[i].stamp_ns);
    EXPECT_LT((incremental.slam[i].T_world_base.translation() - batch.slam[i].T_world_base.translation()).norm(), 1e-9);
  }
}

TEST(Odometry, DopplerImuDriftOnTheSmallWorldStaysWithinABound) {
  const std::string config = std::string(RSLAM_SOURCE_DIR) + "/configs/radar4d/odometry.yaml";
  std::vector<double> drift_pct;
  for (int seed : {303, 404, 505}) {
    ConfigNode root = loadConfigFile(config);
    applyOverride(root, "nodes.data.params.world=small");
    applyOverride(root, "nodes.data.params.seed=" + std::to_string(seed));
    PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, config)));
    PipelineSpec spec = buildPipeline(root, config, registry);
    RunOptions options;
    options.quiet = true;
    const RunResult r = runPipeline(spec, registry, options);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.metrics.odometry.t_rel_pct.has_value());
    drift_pct.push_back(*r.metrics.odometry.t_rel_pct);
  }
  std::sort(drift_pct.begin(), drift_pct.end());
  // ~200 m, two laps. The paper's real-data drift is ~1 %. Typical seeds stay near it; seed 303
  // drifts 4.7 % (a planar scale error, yaw drift normal: see docs/results.md), so the bound is
  // on the median with a looser cap on the worst seed.
  EXPECT_LT(drift_pct[1], 2.0) << drift_pct[0] << " " << drift_pct[1] << " " << drift_pct[2];
  EXPECT_LT(drift_pct[2], 6.0);
  EXPECT_GT(drift_pct[0], 0.0);
}
