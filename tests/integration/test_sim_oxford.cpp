// End to end through the command line: `rslam sim small --spinning` writes an Oxford Radar
// RobotCar folder beside the bag, and configs/spinning/oxford.yaml (CFEAR odometry + TBV) runs on
// it with the ground truth it carries — the same ground truth as the simulator's own.
#include <gtest/gtest.h>
#include <rslam/io/trajectory_io.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace {
namespace fs = std::filesystem;
int rslamCli(const std::string& args, const std::string& log) {
  const std::string cmd = std::string(RSLAM_BINARY_DIR) + "/bin/rslam " + args + " > " + log + " 2>&1";
  return std::system(cmd.c_str());
}
}  // namespace

TEST(OxfordSimEndToEnd, SimSpinningWritesAFolderThatTheOxfordConfigRunsOn) {
  const fs::path dir = fs::path(::testing::TempDir()) / "rslam_oxford_sim_e2e";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string sim =
      "sim small --out " + (dir / "sim").string() + " --spinning --seed 3 --quiet --set duration_s=30";
  ASSERT_EQ(rslamCli(sim, (dir / "sim.log").string()), 0) << "rslam " << sim << "; see " << (dir / "sim.log");
  const fs::path oxford = dir / "sim" / "oxford";
  EXPECT_TRUE(fs::exists(dir / "sim" / "small.bag"));  // the bag output is unchanged
  EXPECT_TRUE(fs::exists(dir / "sim" / "ground_truth.csv"));
  ASSERT_TRUE(fs::exists(oxford / "radar.timestamps"));
  ASSERT_TRUE(fs::exists(oxford / "gt" / "radar_odometry.csv"));
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(oxford / "radar")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 120u);  // 30 s at 4 Hz

  const std::string run = "run " + std::string(RSLAM_SOURCE_DIR) +
                          "/configs/spinning/oxford.yaml --set nodes.data.params.folder=" + oxford.string() +
                          " --out " + (dir / "run").string() + " --quiet --no-plot";
  ASSERT_EQ(rslamCli(run, (dir / "run.log").string()), 0) << "rslam " << run << "; see " << (dir / "run.log");
  const YAML::Node m = YAML::LoadFile((dir / "run" / "metrics.json").string());
  EXPECT_EQ(m["status"].as<std::string>(), "ok");
  EXPECT_EQ(m["odometry"]["poses"].as<int>(), 120);
  EXPECT_EQ(m["odometry"]["matched"].as<int>(), 120);
  const double ate_odom = m["odometry"]["ate_m"].as<double>();
  EXPECT_TRUE(std::isfinite(ate_odom));
  EXPECT_LT(ate_odom, 0.5);  // ~0.1 m over the 40 m driven
  EXPECT_GT(m["slam"]["poses"].as<int>(), 0);
  EXPECT_TRUE(std::isfinite(m["slam"]["ate_m"].as<double>()));
  EXPECT_EQ(m["counters"]["data"]["scans"].as<double>(), 120.0);

  // The Oxford ground truth (relative poses in Oxford axes, chained from identity) is the
  // simulator's truth seen from the first scan.
  const auto chained = rslam::io::readTum((dir / "run" / "ground_truth.tum").string());
  const auto truth = rslam::io::readTum((dir / "sim" / "ground_truth.tum").string());
  std::map<rslam::StampNs, Eigen::Isometry3d> by_stamp;
  for (const auto& p : truth) by_stamp[p.stamp_ns] = p.T_world_base;
  ASSERT_EQ(chained.size(), 120u);
  const Eigen::Isometry3d T0 = by_stamp.at(chained.front().stamp_ns);
  for (const auto& p : chained) {
    ASSERT_TRUE(by_stamp.count(p.stamp_ns)) << p.stamp_ns;
    const Eigen::Isometry3d want = T0.inverse() * by_stamp.at(p.stamp_ns);
    EXPECT_LT((p.T_world_base.matrix() - want.matrix()).cwiseAbs().maxCoeff(), 1e-6) << p.stamp_ns;
  }
  fs::remove_all(dir);  // ~130 MB of PNGs
}
