// `rslam sim` writes a bag in the Mine-and-Forest layout; reading it back with source.rosbag
// (Hugin axes and the rotated IMU undone by the extrinsics) must give the same odometry as the
// simulator feeding the pipeline directly.
#include <gtest/gtest.h>

#include <array>
#include <boost/filesystem.hpp>
#include <cstdio>
#include <fstream>

#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"

using namespace rslam;

namespace {
RunResult runText(const std::string& dir, const std::string& name, const std::string& yaml) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << yaml;
  ConfigNode root = loadConfigFile(path);
  PluginRegistry registry(PluginRegistry::defaultSearchPath());
  PipelineSpec spec = buildPipeline(root, path, registry);
  RunOptions o;
  o.quiet = true;
  return runPipeline(spec, registry, o);
}
}  // namespace

TEST(SimBag, BagRoundTripGivesTheSameOdometryAsTheInMemoryStream) {
  namespace fs = boost::filesystem;
  const std::string dir = (fs::temp_directory_path() / fs::unique_path("rslam-simbag-%%%%-%%%%-%%%%")).string();
  const std::string cmd = std::string(RSLAM_BINARY_DIR) + "/bin/rslam sim small --out " + dir +
                          " --seed 5 --quiet --set duration_s=15 > " + dir + ".log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ASSERT_TRUE(fs::exists(dir + "/small.bag"));
  ASSERT_TRUE(fs::exists(dir + "/ground_truth.csv"));
  const std::string odom = "  - {name: odom, plugin: odometry.doppler_imu, inputs: [data.radar, data.imu]}\n";
  const RunResult direct =
      runText(dir, "direct.yaml",
              "rslam: 1\nnodes:\n  - {name: data, plugin: source.sim, params: {world: small, seed: 5, "
              "duration_s: 15}}\n" +
                  odom);
  const RunResult bag =
      runText(dir, "bag.yaml",
              "rslam: 1\nnodes:\n  - name: data\n    plugin: source.rosbag\n    params:\n      path: small.bag\n"
              "      ground_truth: ground_truth.csv\n"
              "      T_base_radar: [0, 0, 0, 0, 0, -0.7071067811865476, 0.7071067811865476]\n"
              "      T_base_imu: [0, 0, 0, 0, 0, -0.7071067811865476, 0.7071067811865476]\n" +
                  odom);
  ASSERT_TRUE(direct.ok) << direct.error;
  ASSERT_TRUE(bag.ok) << bag.error;
  EXPECT_EQ(direct.scans, bag.scans);
  ASSERT_EQ(direct.odometry.size(), bag.odometry.size());
  ASSERT_FALSE(direct.odometry.empty());
  for (std::size_t i = 0; i < direct.odometry.size(); ++i) {
    EXPECT_EQ(direct.odometry[i].stamp_ns, bag.odometry[i].stamp_ns);
    // float32 storage in the bag: centimetre agreement after 15 s.
    EXPECT_LT((direct.odometry[i].T_world_base.translation() - bag.odometry[i].T_world_base.translation()).norm(), 0.05)
        << "pose " << i;
  }
  // The dataset CSV ground truth read back equals the simulator's own.
  ASSERT_FALSE(bag.ground_truth.empty());
  EXPECT_EQ(bag.ground_truth.front().stamp_ns, direct.ground_truth.front().stamp_ns);
}
