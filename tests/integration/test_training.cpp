// The training commands as users call them: `rslam train alignment` and `rslam train loops` on
// the simulated small world, producing model files the classifier plugin loads back.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace {
namespace fs = boost::filesystem;
int rslamCli(const std::string& args, const std::string& log) {
  const std::string cmd = std::string(RSLAM_BINARY_DIR) + "/bin/rslam " + args + " > " + log + " 2>&1";
  return std::system(cmd.c_str());
}
std::string tmp(const std::string& tag) {
  return (fs::temp_directory_path() / fs::unique_path("rslam-" + tag + "-%%%%")).string();
}
const std::string kSrc = RSLAM_SOURCE_DIR;
}  // namespace

TEST(Training, AlignmentClassifiersAreTrainedAndEvaluatedOnAHeldOutSeed) {
  const std::string dir = tmp("train-align");
  const std::string common =
      " --quiet --quality quality.cfear,quality.coral --feature-set cfear=C_f,C_o,C_a "
      "--feature-set coral=H_j,H_s,H_o --set nodes.data.params.world=small "
      "--set nodes.data.params.duration_s=40";
  ASSERT_EQ(rslamCli("train alignment " + kSrc + "/configs/radar4d/odometry.yaml" + common +
                         " --set nodes.data.params.seed=11 --out " + dir + "/models --samples " + dir + "/samples.csv",
                     dir + ".train.log"),
            0);
  const YAML::Node model = YAML::LoadFile(dir + "/models/alignment_cfear.yaml");
  EXPECT_EQ(model["kind"].as<std::string>(), "logistic_regression");
  EXPECT_EQ(model["features"].size(), 3u);
  EXPECT_GT(model["training"]["samples"].as<int>(), 100);
  EXPECT_NE(model["training"]["origin"].as<std::string>().find("rslam train alignment"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/samples.csv"));
  ASSERT_EQ(rslamCli("train alignment " + kSrc + "/configs/radar4d/odometry.yaml" + common +
                         " --set nodes.data.params.seed=12 --evaluate " + dir + "/models --out " + dir + "/roc",
                     dir + ".eval.log"),
            0);
  for (const char* set : {"cfear", "coral"}) {
    const YAML::Node roc = YAML::LoadFile(dir + "/roc/roc_" + std::string(set) + ".json");
    // Aligned vs disturbed keyframe pairs of another seed are told apart far better than chance.
    EXPECT_GT(roc["auroc"].as<double>(), 0.8) << set;
    EXPECT_GT(roc["roc"].size(), 2u);
  }
}

TEST(Training, LoopVerifierIsLearnedFromGroundTruthLabelledCandidates) {
  const std::string dir = tmp("train-loops");
  const int rc = rslamCli("train loops " + kSrc +
                              "/configs/radar4d/tbv.yaml --quiet --set nodes.data.params.world=small "
                              "--set nodes.data.params.seed=13 --out " +
                              dir + "/verifier.yaml",
                          dir + ".log");
  ASSERT_EQ(rc, 0);
  const YAML::Node model = YAML::LoadFile(dir + "/verifier.yaml");
  ASSERT_EQ(model["features"].size(), 3u);
  EXPECT_EQ(model["features"][0].as<std::string>(), "d_odom");
  EXPECT_GT(model["training"]["positives"].as<int>(), 0);
  EXPECT_GT(model["training"]["negatives"].as<int>(), 0);
}

namespace {
std::size_t csvRows(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n > 0 ? n - 1 : 0;  // header
}
}  // namespace

// --seeds: one collection run per seed (its own run folder, the source's seed set), candidates
// pooled into one model whose provenance names the seeds.
TEST(Training, LoopVerifierPoolsTheCandidatesOfSeveralSeeds) {
  const std::string dir = tmp("train-loops-seeds");
  const int rc = rslamCli("train loops " + kSrc +
                              "/configs/radar4d/tbv.yaml --quiet --set nodes.data.params.world=small "
                              "--node loops --features d_odom --features d_sc --seeds 13,14 --out " +
                              dir + "/verifier.yaml --run-dir " + dir + "/runs",
                          dir + ".log");
  ASSERT_EQ(rc, 0);
  const YAML::Node model = YAML::LoadFile(dir + "/verifier.yaml");
  // The recorded command remakes the model: node and features are part of it.
  const std::string origin = model["training"]["origin"].as<std::string>();
  EXPECT_NE(origin.find("--seeds 13,14"), std::string::npos) << origin;
  EXPECT_NE(origin.find("--node loops --features d_odom --features d_sc"), std::string::npos) << origin;
  std::size_t rows[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::string run = dir + "/runs/seed-" + std::to_string(13 + k);
    const YAML::Node resolved = YAML::LoadFile(run + "/config.resolved.yaml");
    EXPECT_EQ(resolved["nodes"][0]["params"]["seed"].as<int>(), 13 + k);
    rows[k] = csvRows(run + "/loops.csv");
    EXPECT_GT(rows[k], 0u);
  }
  // Every sample is a labelled candidate of one of the two runs, and both runs contributed.
  const auto samples = model["training"]["samples"].as<std::size_t>();
  EXPECT_LE(samples, rows[0] + rows[1]);
  EXPECT_GT(samples, std::max(rows[0], rows[1]));
}

TEST(Training, SeedsNeedASourceThatTakesASeed) {
  const std::string dir = tmp("train-loops-noseed");
  const std::string log = dir + ".log";
  const int rc = rslamCli(
      "train loops " + kSrc + "/configs/real/ti_mmwave_tbv.yaml --quiet --seeds 1,2 --out " + dir + "/verifier.yaml",
      log);
  EXPECT_NE(rc, 0);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("--seeds needs a source node with a 'seed' parameter"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir + "/verifier.yaml"));
}

// --label across_axis: in a tunnel the registration reports the axis unobservable and the loop
// takes its position there from a prior, so a candidate along the tunnel from the query, registered
// right across it, is true — the TBV rule (within 6 m) calls it false. The same collection run
// labelled both ways (the short mine's opposite-direction node): more true candidates across the
// axis, the label in the model's provenance, and an unknown label refused by name.
TEST(Training, AcrossAxisLabelsJudgeTunnelCandidatesOnlyAcrossTheAxis) {
  const std::string dir = tmp("train-loops-axis");
  const std::string common = "train loops " + kSrc +
                             "/configs/radar4d/tbv_mine.yaml --quiet --node loops_opposite "
                             "--set nodes.data.params.seed=303 --set nodes.data.params.route_length_scale=0.3 "
                             "--set nodes.loops_opposite.params.opposite_edge=candidate "
                             "--set nodes.loops.params.verifier=none";
  ASSERT_EQ(rslamCli(common + " --out " + dir + "/distance.yaml --run-dir " + dir + "/distance", dir + ".d.log"), 0);
  ASSERT_EQ(
      rslamCli(common + " --label across_axis --out " + dir + "/axis.yaml --run-dir " + dir + "/axis", dir + ".a.log"),
      0);
  const YAML::Node distance = YAML::LoadFile(dir + "/distance.yaml");
  const YAML::Node axis = YAML::LoadFile(dir + "/axis.yaml");
  EXPECT_EQ(distance["training"]["origin"].as<std::string>().find("--label"), std::string::npos);
  EXPECT_NE(axis["training"]["origin"].as<std::string>().find("--label across_axis"), std::string::npos);
  // Measured: 211 true / 70 false by distance, 215 / 39 across the axis (some candidates turned
  // true are dropped: their registration is > 4 m or 2.5 deg off where it observes).
  EXPECT_GT(axis["training"]["positives"].as<int>(), distance["training"]["positives"].as<int>());
  EXPECT_LT(axis["training"]["negatives"].as<int>(), distance["training"]["negatives"].as<int>());
  EXPECT_GT(axis["training"]["negatives"].as<int>(), 0);

  const std::string log = dir + ".bad.log";
  EXPECT_NE(rslamCli(common + " --label nearest --out " + dir + "/bad.yaml", log), 0);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("across_axis"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir + "/bad.yaml"));
  fs::remove_all(dir);
}
