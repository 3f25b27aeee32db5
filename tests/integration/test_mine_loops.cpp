// Loop closure where the paper stops (issue #12), end to end: configs/radar4d/tbv_mine.yaml on a
// short simulated mine (route scaled to 30 %, seed 303; the mine's models were trained on seed
// 101 at full scale). Its tunnels are degenerate along their axes and are revisited in both
// directions: loops must be accepted and none of them be false under either truth rule, in
// either direction. Issue #12 also asks for at least one accepted opposite-direction loop here;
// with the file chosen on seeds 101-110 this run closes none (session 12: every opposite candidate
// is degenerate and no verified fully observed loop anchors the position along the tunnels, so
// 92 of 322 are rejected for want of an anchor and the rest by the verifier or the facing search;
// docs/results.md), so the test pins what holds — opposite-direction opportunities exist and
// nothing false is accepted there — and the miss is reported, not hidden by another seed. The
// spinning pipeline on the same route does close opposite-direction loops (second test).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>

#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"
#include "rslam/testing/run_config.hpp"

using namespace rslam;

namespace {
// The short mine (route scaled to 30 %, seed 303) through `config` (relative to the source tree).
RunResult runShortMine(const std::string& relative_config) {
  return rslam::testing::runConfig(
      relative_config, {"nodes.data.params.seed=303", "nodes.data.params.route_length_scale=0.3"}, "rslam-mine");
}

// Loops were accepted, and none is dangerous under either truth rule.
void expectLoopsWithoutDangerousFailures(const RunMetrics& m) {
  EXPECT_GT(m.loops_accepted, 0u);
  ASSERT_TRUE(m.dangerous_failures.has_value());
  EXPECT_EQ(*m.dangerous_failures, 0u);
  ASSERT_TRUE(m.overlap_dangerous_failures.has_value());
  EXPECT_EQ(*m.overlap_dangerous_failures, 0u);
}
}  // namespace

TEST(MineLoops, ShortMineClosesLoopsWithoutDangerousFailuresInEitherDirection) {
  const RunResult r = runShortMine("configs/radar4d/tbv_mine.yaml");
  ASSERT_TRUE(r.ok) << r.error;
  expectLoopsWithoutDangerousFailures(r.metrics);
  ASSERT_TRUE(r.metrics.odometry.ate_m && r.metrics.slam.ate_m);

  const YAML::Node j = YAML::LoadFile(r.run_dir + "/metrics.json");
  const YAML::Node opposite = j["loops"]["by_direction"]["opposite"];
  ASSERT_TRUE(opposite.IsMap()) << "metrics.json has no loops.by_direction.opposite";
  EXPECT_GT(opposite["opportunities"].as<int>(), 0);
  EXPECT_EQ(opposite["accepted_false"].as<int>(), 0);
  const YAML::Node same = j["loops"]["by_direction"]["same"];
  EXPECT_GE(same["accepted_true"].as<int>(), 1);
  EXPECT_EQ(same["accepted_false"].as<int>(), 0);
  // The registration reported tunnel candidates degenerate (not every candidate is a junction).
  EXPECT_GT(j["counters"]["loops"]["candidates_degenerate"].as<double>(), 0.0);
  boost::filesystem::remove_all(r.run_dir);
}

// The same short mine (route scaled to 30 %, seed 303) with the spinning pipeline,
// configs/spinning/tbv_mine.yaml (mine models trained on seed 101, the degenerate-loop gate set on
// seeds 101–105). A 360° radar sees the same walls from both directions: this is where the
// issue's "at least one accepted opposite-direction loop" is met (measured: 10 loops, 25 of 131
// opposite-direction opportunities closed, none false; docs/results.md).
TEST(MineLoops, SpinningShortMineClosesOppositeDirectionLoopsWithoutDangerousFailures) {
  const RunResult r = runShortMine("configs/spinning/tbv_mine.yaml");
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
