// The training commands as users call them: `rslam train alignment` and `rslam train loops` on
// the simulated small world, producing model files the classifier plugin loads back.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <cstdlib>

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
  const std::string common = " --quiet --quality quality.cfear,quality.coral --feature-set cfear=C_f,C_o,C_a "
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
  const int rc = rslamCli("train loops " + kSrc + "/configs/radar4d/tbv.yaml --quiet --set nodes.data.params.world=small "
                              "--set nodes.data.params.seed=13 --out " + dir + "/verifier.yaml",
                          dir + ".log");
  ASSERT_EQ(rc, 0);
  const YAML::Node model = YAML::LoadFile(dir + "/verifier.yaml");
  ASSERT_EQ(model["features"].size(), 3u);
  EXPECT_EQ(model["features"][0].as<std::string>(), "d_odom");
  EXPECT_GT(model["training"]["positives"].as<int>(), 0);
  EXPECT_GT(model["training"]["negatives"].as<int>(), 0);
}
