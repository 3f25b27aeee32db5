#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"
#include "test_util.hpp"

using namespace rslam;

namespace {
struct RunOutcome {
  RunResult result;
  std::string dir;
};
RunOutcome runFixture(const std::string& fixture, const std::vector<std::string>& overrides = {}) {
  test::setTestEnvironment();
  const std::string path = test::configPath(fixture);
  ConfigNode root = loadConfigFile(path);
  for (const auto& o : overrides) applyOverride(root, o);
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, path)));
  PipelineSpec spec = buildPipeline(root, path, registry);
  RunOptions options;
  options.out_dir = test::tempDir("run");
  options.quiet = true;
  RunOutcome r{runPipeline(spec, registry, options), options.out_dir};
  return r;
}
}  // namespace

TEST(Executor, RunWritesASelfDescribingRunFolder) {
  const RunOutcome r = runFixture("good.yaml");
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (const char* f :
       {"config.resolved.yaml", "trajectory_odom.tum", "ground_truth.tum", "loops.csv", "metrics.json", "log.txt"})
    EXPECT_TRUE(boost::filesystem::exists(r.dir + "/" + f)) << f;
  EXPECT_EQ(test::countLines(test::readFile(r.dir + "/trajectory_odom.tum")), 60);
  EXPECT_EQ(test::countLines(test::readFile(r.dir + "/ground_truth.tum")), 60);
  // The resolved config is a valid pipeline file again, with the plugin path expanded.
  const ConfigNode resolved = parseYaml(test::readFile(r.dir + "/config.resolved.yaml"), "resolved");
  EXPECT_EQ(resolved.find("plugin_paths")->items[0].scalar, RSLAM_TEST_PLUGIN_DIR);

  const YAML::Node m = YAML::LoadFile(r.dir + "/metrics.json");
  EXPECT_EQ(m["status"].as<std::string>(), "ok");
  EXPECT_EQ(m["data"]["scans"].as<int>(), 60);
  EXPECT_NEAR(m["data"]["duration_s"].as<double>(), 5.9, 1e-9);
  EXPECT_NEAR(m["data"]["distance_m"].as<double>(), 1.5 * 5.9, 0.05);
  // The heading bias makes the odometry drift: ATE is positive; a 9 m path has no KITTI drift.
  EXPECT_GT(m["odometry"]["ate_m"].as<double>(), 0.001);
  EXPECT_TRUE(m["odometry"]["t_rel_pct"].IsNull());
  EXPECT_NE(m["odometry"]["note"].as<std::string>().find("100"), std::string::npos);
  EXPECT_TRUE(m["slam"]["ate_m"].IsNull());
  EXPECT_EQ(m["loops"]["accepted"].as<int>(), 0);
  EXPECT_GT(m["timing"]["total_s"].as<double>(), 0.0);
  EXPECT_TRUE(m["timing"]["per_node_ms"]["data"].IsDefined());
  EXPECT_TRUE(m["timing"]["per_node_ms"]["odom"].IsDefined());
  EXPECT_EQ(m["timing"]["per_node_calls"]["odom"].as<int>(), 60 * 2 + 2);  // radar + gt messages, configure, finish
  EXPECT_EQ(m["counters"]["odom"]["scans"].as<int>(), 60);
}

// An odometry that turns NaN is not a silent NaN ATE: the run warns, naming the first stamp, and
// counts the poses; the trajectory keeps what the odometry said.
TEST(Executor, NonFiniteOdometryPosesAreReportedNotSilent) {
  const RunOutcome r = runFixture("good.yaml", {"nodes.odom.params.nan_from_scan=40"});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const YAML::Node m = YAML::LoadFile(r.dir + "/metrics.json");
  EXPECT_EQ(m["counters"]["runtime"]["nonfinite_odometry_poses"].as<int>(), 20);  // scans 41..60
  const std::string log = test::readFile(r.dir + "/log.txt");
  EXPECT_NE(log.find("the odometry emitted 20 non-finite poses, the first at"), std::string::npos) << log;
  EXPECT_EQ(test::countLines(test::readFile(r.dir + "/trajectory_odom.tum")), 60);
  const RunOutcome clean = runFixture("good.yaml");
  const YAML::Node mc = YAML::LoadFile(clean.dir + "/metrics.json");
  EXPECT_FALSE(mc["counters"]["runtime"].IsDefined() &&
               mc["counters"]["runtime"]["nonfinite_odometry_poses"].IsDefined());
}

TEST(Executor, SameConfigAndSeedGiveIdenticalOutputs) {
  const RunOutcome a = runFixture("good.yaml");
  const RunOutcome b = runFixture("good.yaml");
  ASSERT_TRUE(a.result.ok && b.result.ok);
  EXPECT_EQ(test::readFile(a.dir + "/trajectory_odom.tum"), test::readFile(b.dir + "/trajectory_odom.tum"));
  const RunOutcome c = runFixture("good.yaml", {"seed=8"});
  EXPECT_NE(test::readFile(a.dir + "/trajectory_odom.tum"), test::readFile(c.dir + "/trajectory_odom.tum"));
}

TEST(Executor, FailingPluginStopsTheRunNamingNodeAndPluginAndKeepsWhatWasWritten) {
  const RunOutcome r = runFixture("throws.yaml");
  ASSERT_FALSE(r.result.ok);
  EXPECT_EQ(r.result.failed_node, "odom");
  EXPECT_NE(r.result.error.find("node 'odom' (plugin test.drift_odometry 1.0.0) failed while processing a radar_cloud"),
            std::string::npos)
      << r.result.error;
  EXPECT_NE(r.result.error.find("injected failure at scan 25"), std::string::npos) << r.result.error;
  // The 25 poses before the failure are on disk, and metrics.json says what happened.
  EXPECT_EQ(test::countLines(test::readFile(r.dir + "/trajectory_odom.tum")), 25);
  const YAML::Node m = YAML::LoadFile(r.dir + "/metrics.json");
  EXPECT_EQ(m["status"].as<std::string>(), "failed");
  EXPECT_EQ(m["failed_node"].as<std::string>(), "odom");
  EXPECT_NE(m["error"].as<std::string>().find("injected failure"), std::string::npos);
}

TEST(Executor, PluginThatThrowsInConfigureIsReported) {
  test::setTestEnvironment();
  const std::string dir = test::tempDir("cfg");
  std::ofstream(dir + "/p.yaml")
      << "rslam: 1\nplugin_paths: [" << RSLAM_TEST_PLUGIN_DIR
      << "]\nnodes:\n  - {name: d, plugin: test.circle_source}\n"
         "  - {name: t, plugin: test.thrower, inputs: [d.radar], params: {throw_in_configure: true}}\n";
  ConfigNode root = loadConfigFile(dir + "/p.yaml");
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, dir + "/p.yaml")));
  PipelineSpec spec = buildPipeline(root, dir + "/p.yaml", registry);
  RunOptions o;
  o.out_dir = dir + "/run";
  o.quiet = true;
  const RunResult r = runPipeline(spec, registry, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("node 't' (plugin test.thrower 1.0.0) failed while configuring: configure refused"),
            std::string::npos)
      << r.error;
}

TEST(Executor, NodeCreatesItsComponentWithTheConfiguredParameters) {
  const RunOutcome r = runFixture("component.yaml");
  ASSERT_TRUE(r.result.ok) << r.result.error;
  // 10 scans, each registration returns the 0.5 m offset configured for the component.
  EXPECT_DOUBLE_EQ(r.result.counters.at("user").at("offset_x_m_sum"), 5.0);
}
