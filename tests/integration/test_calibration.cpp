// Odometry that calibrates itself (issue #16), end to end: configs/radar4d/odometry.yaml (which
// estimates the radar's mounting yaw and Doppler scale online) on the small world (seed 303),
// with the simulator's defaults (Doppler 0.5 % fast, mount 0.5 deg off) and with other true values
// (1 % slow, −1 deg): the estimates follow the truth, whatever it is, and are written where the
// docs say (metrics.json odometry.calibration, calibration.csv per keyframe, calibration_pairs.csv per
// scale pair). On this short,
// twisty route the scale comes out ~0.3 % low in both cases (docs/results.md): the bound is 0.5 %.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "rslam/testing/run_config.hpp"

using namespace rslam;

namespace {
RunResult runSmall(double scale_error, double yaw_misalignment_deg) {
  return rslam::testing::runConfig(
      "configs/radar4d/odometry.yaml",
      {"nodes.data.params.world=small", "nodes.data.params.seed=303",
       "nodes.data.params.radar_doppler_scale_error=" + std::to_string(scale_error),
       "nodes.data.params.radar_yaw_misalignment_deg=" + std::to_string(yaw_misalignment_deg)},
      "rslam-cal");
}

void expectEstimatesFollow(double scale_error, double yaw_misalignment_deg) {
  SCOPED_TRACE("true scale error " + std::to_string(scale_error) + ", mount yaw " +
               std::to_string(yaw_misalignment_deg) + " deg");
  const RunResult r = runSmall(scale_error, yaw_misalignment_deg);
  ASSERT_TRUE(r.ok) << r.error;
  const YAML::Node c = YAML::LoadFile(r.run_dir + "/metrics.json")["odometry"]["calibration"];
  ASSERT_TRUE(c.IsMap()) << "metrics.json has no odometry.calibration";
  EXPECT_NEAR(c["mount_yaw_deg"].as<double>(), yaw_misalignment_deg, 0.1);
  EXPECT_NEAR(c["scale"].as<double>(), 1.0 + scale_error, 0.005);
  EXPECT_GT(c["scale_pairs"].as<int>(), 50);
  EXPECT_GT(c["yaw_observations"].as<int>(), 500);
  EXPECT_GT(c["scale_sigma"].as<double>(), 0.0);
  // One row per keyframe (+ header), the last one the final estimates.
  std::ifstream csv(r.run_dir + "/calibration.csv");
  ASSERT_TRUE(csv.good());
  std::size_t rows = 0;
  std::string line, last;
  for (std::getline(csv, line); std::getline(csv, line); ++rows) last = line;
  EXPECT_EQ(rows, static_cast<std::size_t>(r.counters.at("odom").at("keyframes")));
  EXPECT_NE(last.find(std::to_string(c["scale_pairs"].as<int>())), std::string::npos);
  // calibration_pairs.csv: one row per pair registration, its outcome agreeing with the counters
  // (used: the scale pairs; disagreement: the refused ones; the rest: unusable registrations).
  std::ifstream pairs(r.run_dir + "/calibration_pairs.csv");
  ASSERT_TRUE(pairs.good());
  std::getline(pairs, line);
  ASSERT_EQ(line.rfind("stamp_s,distance_m,anchor_distance_m,doppler_length_m,registered_length_m,pair_scale,", 0), 0u)
      << line;
  std::map<std::string, int> outcomes;
  int pair_rows = 0;
  while (std::getline(pairs, line)) {
    ++pair_rows;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 16u) << line;
    ++outcomes[cells[11]];
  }
  const auto& counters = r.counters.at("odom");
  const auto counter = [&](const std::string& name) {  // a counter never incremented is absent
    const auto it = counters.find(name);
    return it == counters.end() ? 0 : static_cast<int>(it->second);
  };
  EXPECT_GT(pair_rows, 50);
  EXPECT_EQ(pair_rows, counter("calibration_registrations"));
  EXPECT_EQ(outcomes["used"], c["scale_pairs"].as<int>());
  EXPECT_EQ(outcomes["disagreement"], c["rejected_pairs"].as<int>());
  EXPECT_EQ(outcomes["not_converged"] + outcomes["unobservable"] + outcomes["weak_along_motion"],
            counter("calibration_unusable_registrations"));
  boost::filesystem::remove_all(r.run_dir);
}
}  // namespace

TEST(OnlineCalibration, EstimatesFollowTheSimulatorsTrueScaleAndMountYaw) {
  expectEstimatesFollow(0.005, 0.5);  // the simulator's defaults
  expectEstimatesFollow(-0.01, -1.0);
}

// calibration_min_along_motion_fraction (off by default): a scale pair whose registration holds
// less than this fraction of its translation information along the pair's own displacement is
// not used and counted. At 1 every pair falls short of it (the information along the motion is
// never all of the largest direction's unless the two coincide exactly): no scale pair is used and
// the scale stays at its configured value, while the mount yaw, which needs no registration, is
// still estimated.
TEST(OnlineCalibration, ScalePairsWeakAlongTheirMotionAreNotUsed) {
  const RunResult r = rslam::testing::runConfig("configs/radar4d/odometry.yaml",
                                                {"nodes.data.params.world=small", "nodes.data.params.seed=303",
                                                 "nodes.odom.params.calibration_min_along_motion_fraction=1.0"},
                                                "rslam-cal-along");
  ASSERT_TRUE(r.ok) << r.error;
  const YAML::Node c = YAML::LoadFile(r.run_dir + "/metrics.json")["odometry"]["calibration"];
  ASSERT_TRUE(c.IsMap());
  EXPECT_EQ(c["scale_pairs"].as<int>(), 0);
  EXPECT_DOUBLE_EQ(c["scale"].as<double>(), 1.0);
  EXPECT_GT(r.counters.at("odom").at("calibration_pairs_weak_along_motion"), 50.0);
  EXPECT_NEAR(c["mount_yaw_deg"].as<double>(), 0.5, 0.1);
  boost::filesystem::remove_all(r.run_dir);
}
