// The real TI bag's loop pipeline on its simulated twin, with ground truth (issue #20 item 4):
// configs/radar4d/ti_indoor_tbv.yaml (world indoor, hand-carried, radar_profile ti_iwr6843 fitted to
// the bag; models/radar4d/ti_indoor/, trained on seeds 101-110) on held-out seed 201, the whole
// two-lap walk (one lap has no revisit). Measured (docs/results.md, "Loop closure on the TI
// profile with ground truth"): 89 loops, none false under either truth rule; the suite
// configs/bench/ti_indoor_loops_seeds.yaml has seeds 201-210. It fails if the file stops loading the
// TI models (their training.data must name the run's sensor, and the run must not warn of a
// mismatch), if a loop is false or dangerous under either rule, or if an accepted loop's yaw
// contradicts the odometry by more than 15 deg (the real bag's failure: 19-58 deg).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rslam/testing/run_config.hpp"

using namespace rslam;

namespace {
const std::string kConfig = "configs/radar4d/ti_indoor_tbv.yaml";

// The loop node's model file for `key` (alignment_classifier or verifier), as the run resolved it.
std::string modelPath(const YAML::Node& resolved, const std::string& key) {
  for (const auto& node : resolved["nodes"])
    if (node["name"].as<std::string>() == "loops") return node["params"][key]["params"]["model"].as<std::string>();
  return {};
}

// Column `name` of a CSV header line.
std::size_t column(const std::string& header, const std::string& name) {
  std::stringstream ss(header);
  std::string cell;
  for (std::size_t i = 0; std::getline(ss, cell, ','); ++i)
    if (cell == name) return i;
  return std::string::npos;
}
}  // namespace

TEST(TiIndoorLoops, HeldOutSeedClosesLoopsWithTiModelsAndNoneFalse) {
  const RunResult r = rslam::testing::runConfig(kConfig, {"nodes.data.params.seed=201"}, "rslam-ti-indoor");
  ASSERT_TRUE(r.ok) << r.error;

  // The models are the TI profile's, trained on the simulated indoor world.
  const YAML::Node resolved = YAML::LoadFile(r.run_dir + "/config.resolved.yaml");
  for (const std::string key : {"alignment_classifier", "verifier"}) {
    const std::string path = modelPath(resolved, key);
    ASSERT_FALSE(path.empty()) << key;
    const YAML::Node data = YAML::LoadFile(path)["training"]["data"];
    ASSERT_TRUE(data.IsMap()) << path << " has no training.data";
    EXPECT_EQ(data["radar_profile"].as<std::string>(), "ti_iwr6843") << path;
    EXPECT_EQ(data["world"].as<std::string>(), "indoor") << path;
    for (const auto& s : data["seeds"]) EXPECT_LT(s.as<int>(), 200) << path << ": trained on a held-out seed";
  }
  const auto loops = r.counters.find("loops");
  ASSERT_NE(loops, r.counters.end());
  EXPECT_EQ(loops->second.count("model_profile_mismatches"), 0u) << "the run warned that a model's data differs";

  // Loops closed, none false or dangerous under either truth rule.
  const RunMetrics& m = r.metrics;
  EXPECT_GT(m.loops_accepted, 20u);
  ASSERT_TRUE(m.dangerous_failures.has_value());
  EXPECT_EQ(*m.dangerous_failures, 0u);
  ASSERT_TRUE(m.overlap_dangerous_failures.has_value());
  EXPECT_EQ(*m.overlap_dangerous_failures, 0u);
  const YAML::Node j = YAML::LoadFile(r.run_dir + "/metrics.json");
  EXPECT_EQ(j["loops"]["false_positive"].as<int>(), 0);
  EXPECT_EQ(j["loops"]["overlap_rule"]["false_positive"].as<int>(), 0);

  // No accepted candidate contradicts the odometry's yaw by more than 15 deg.
  std::ifstream csv(r.run_dir + "/loops.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const std::size_t accepted = column(line, "accepted"), yaw = column(line, "yaw_disagreement_deg");
  ASSERT_NE(accepted, std::string::npos);
  ASSERT_NE(yaw, std::string::npos);
  std::size_t n_accepted = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    ASSERT_GT(cells.size(), std::max(accepted, yaw)) << line;
    if (cells[accepted] != "1") continue;
    ++n_accepted;
    EXPECT_LE(std::abs(std::stod(cells[yaw])), 15.0) << line;
  }
  EXPECT_GT(n_accepted, 0u);
}
