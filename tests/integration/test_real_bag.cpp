// The paper's odometry on a real recording no one here made (../shared/data/real): the TI
// IWR6843AOP bag, hand-carried, no ground truth. Bounds are what a walking person can do.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <cmath>

#include "rslam/io/trajectory_io.hpp"
#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"

using namespace rslam;

namespace {
const std::string kBag = std::string(RSLAM_SHARED_DIR) + "/data/real/ti_mmwave_rospkg_demo.bag";
const std::string kConfig = std::string(RSLAM_SOURCE_DIR) + "/configs/real/ti_mmwave_doppler_imu.yaml";

RunResult runConfig(const std::string& config, const std::string& out_dir) {
  ConfigNode root = loadConfigFile(config);
  applyOverride(root, "nodes.data.params.path=" + kBag);
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, config)));
  PipelineSpec spec = buildPipeline(root, config, registry);
  RunOptions options;
  options.out_dir = out_dir;
  options.quiet = true;
  return runPipeline(spec, registry, options);
}
}  // namespace

TEST(RealTiBag, DopplerImuOdometryGivesAPlausibleHandCarriedTrajectory) {
  if (!boost::filesystem::exists(kBag)) GTEST_SKIP() << "real bag not found at " << kBag << " (no ../shared here)";
  const std::string out =
      (boost::filesystem::temp_directory_path() / boost::filesystem::unique_path("rslam-ti-%%%%-%%%%-%%%%")).string();
  const RunResult r = runConfig(kConfig, out);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.scans, 412u);
  ASSERT_EQ(r.odometry.size(), 412u);
  double path_m = 0.0, max_speed_mps = 0.0;
  for (std::size_t i = 1; i < r.odometry.size(); ++i) {
    const auto& a = r.odometry[i - 1];
    const auto& b = r.odometry[i];
    ASSERT_TRUE(b.T_world_base.matrix().allFinite());
    const double d = (b.T_world_base.translation() - a.T_world_base.translation()).norm();
    const double dt = nsToSeconds(b.stamp_ns - a.stamp_ns);
    ASSERT_GT(dt, 0.0);
    path_m += d;
    max_speed_mps = std::max(max_speed_mps, d / dt);
  }
  // A person walking for part of 40 s: tens of metres, never faster than a run.
  EXPECT_GT(path_m, 10.0);
  EXPECT_LT(path_m, 60.0);
  EXPECT_LT(max_speed_mps, 3.0);
  // The walk is on one floor: the height stays within a few metres (Doppler z is weakly observed).
  for (const auto& p : r.odometry) EXPECT_LT(std::abs(p.T_world_base.translation().z()), 4.0);
  const YAML::Node m = YAML::LoadFile(out + "/metrics.json");
  EXPECT_EQ(m["counters"]["data"]["points"].as<int>(), 17872);
  EXPECT_EQ(m["counters"]["data"]["imu_samples"].as<int>(), 8270);
  EXPECT_TRUE(m["odometry"]["ate_m"].IsNull());  // no ground truth: not computed, not zero
  // Most scans are usable: degraded scans (too few inliers) are a minority.
  const double degraded =
      m["counters"]["odom"]["degraded_scans"] ? m["counters"]["odom"]["degraded_scans"].as<double>() : 0.0;
  EXPECT_LT(degraded, 0.25 * 412);
}

// Loop closure on the same real walk, with the forest-trained models (no labelled real data):
// the run works without ground truth, judges candidates where the walk returns to its start,
// and the odometry consistency gate rejects what the transferred verifier would have believed.
TEST(RealTiBag, LoopClosureRunsAndRejectsLoopsThatContradictTheOdometry) {
  if (!boost::filesystem::exists(kBag)) GTEST_SKIP() << "real bag not found at " << kBag << " (no ../shared here)";
  const std::string config = std::string(RSLAM_SOURCE_DIR) + "/configs/real/ti_mmwave_tbv.yaml";
  const std::string out =
      (boost::filesystem::temp_directory_path() / boost::filesystem::unique_path("rslam-ti-%%%%-%%%%-%%%%")).string();
  const RunResult r = runConfig(config, out);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.scans, 412u);
  EXPECT_FALSE(r.slam.empty());
  EXPECT_GT(r.metrics.loop_candidates, 0u);
  const YAML::Node m = YAML::LoadFile(out + "/metrics.json");
  const double inconsistent = m["counters"]["loops"]["candidates_inconsistent_with_odometry"]
                                  ? m["counters"]["loops"]["candidates_inconsistent_with_odometry"].as<double>()
                                  : 0.0;
  // Measured: with the forest models 4 candidates passed the verifier 12–19° off the odometry's yaw
  // (19–58° with an earlier build) and the gate rejected them; the TI-profile models the config loads
  // since session 15 pass none. Either way none is accepted.
  EXPECT_GT(inconsistent, 0.0);
  EXPECT_EQ(r.metrics.loops_accepted, 0u);
  EXPECT_TRUE(boost::filesystem::exists(out + "/loops.csv"));
}
