// The training commands as users call them: `rslam train alignment` and `rslam train loops` on
// the simulated small world, producing model files the classifier plugin loads back.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <cstdlib>
#include <fstream>
#include <functional>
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
  // What the samples were made from, as the data node ran (the profile and detection model are the
  // simulator's defaults here, recorded though the command did not name them).
  const YAML::Node data = model["training"]["data"];
  ASSERT_TRUE(data.IsMap()) << YAML::Dump(model["training"]);
  EXPECT_EQ(data["source"].as<std::string>(), "sim");
  EXPECT_EQ(data["world"].as<std::string>(), "small");
  EXPECT_EQ(data["radar"].as<std::string>(), "4d");
  EXPECT_EQ(data["radar_profile"].as<std::string>(), "hugin_a3");
  EXPECT_EQ(data["radar_detection_model"].as<std::string>(), "independent");
  EXPECT_EQ(data["seeds"].as<std::vector<int>>(), std::vector<int>{11});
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

TEST(Training, AlignmentTrainerParametersAreSetThroughItsNode) {
  // The appended train.alignment sink takes --set like any node: pairs of keyframes at least 1.5 m
  // apart instead of 0.5 m leave fewer samples, and the model's origin says how it was made.
  const std::string dir = tmp("train-align-node");
  const std::string common =
      " --quiet --set nodes.data.params.world=small --set nodes.data.params.duration_s=30 "
      "--set nodes.data.params.seed=11";
  ASSERT_EQ(rslamCli("train alignment " + kSrc + "/configs/radar4d/odometry.yaml" + common + " --out " + dir +
                         "/default.yaml",
                     dir + ".default.log"),
            0);
  const std::string set = " --set nodes.train_alignment.params.min_pair_distance_m=1.5";
  ASSERT_EQ(rslamCli("train alignment " + kSrc + "/configs/radar4d/odometry.yaml" + common + set + " --out " + dir +
                         "/far.yaml",
                     dir + ".far.log"),
            0);
  const int n_default = YAML::LoadFile(dir + "/default.yaml")["training"]["samples"].as<int>();
  const YAML::Node far = YAML::LoadFile(dir + "/far.yaml");
  EXPECT_GT(n_default, 0);
  EXPECT_LT(far["training"]["samples"].as<int>(), n_default);
  EXPECT_NE(far["training"]["origin"].as<std::string>().find("min_pair_distance_m=1.5"), std::string::npos);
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
  const YAML::Node data = model["training"]["data"];
  ASSERT_TRUE(data.IsMap()) << YAML::Dump(model["training"]);
  EXPECT_EQ(data["world"].as<std::string>(), "small");
  EXPECT_EQ(data["seeds"].as<std::vector<int>>(), (std::vector<int>{13, 14}));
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

namespace {
std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
// The two shipped forest models of tbv.yaml copied to `dir`, their training.data line edited by
// `edit` (the real files, so the real loader and the runtime's check read them).
void copyForestModels(const std::string& dir, const std::function<std::string(std::string)>& edit) {
  fs::create_directories(dir);
  for (const char* name : {"alignment_cfear.yaml", "loop_verifier.yaml"}) {
    std::ofstream(dir + "/" + name) << edit(readText(kSrc + "/models/radar4d/forest/" + name));
  }
}
std::string replaceLine(std::string text, const std::string& prefix, const std::string& line) {
  const auto at = text.find(prefix);
  if (at == std::string::npos) return text;
  return text.substr(0, at) + line + text.substr(text.find('\n', at));
}
}  // namespace

// A run whose data differs from what a model was trained on warns once per node and model file,
// naming the file, what it was trained on and what the run reads, and counts it in metrics.json;
// the run itself is unchanged. A model without training.data (older files) and a model trained
// on what the run reads give no warning.
TEST(Training, ARunWarnsWhenAModelWasTrainedOnOtherData) {
  const std::string dir = tmp("model-data");
  const std::string small = "run " + kSrc +
                            "/configs/radar4d/tbv.yaml --quiet --set nodes.data.params.world=small "
                            "--set nodes.data.params.duration_s=30 --set nodes.data.params.seed=31";
  auto models = [](const std::string& folder) {
    return " --set nodes.loops.params.alignment_classifier.params.model=" + folder +
           "/alignment_cfear.yaml --set nodes.loops.params.verifier.params.model=" + folder + "/loop_verifier.yaml";
  };
  // The shipped forest models (hugin_a3, independent) on the small world with the TI profile.
  ASSERT_EQ(rslamCli(small + " --set nodes.data.params.radar_profile=ti_iwr6843 --out " + dir + "/ti", dir + ".ti.log"),
            0);
  const std::string log = readText(dir + "/ti/log.txt");
  const std::string verifier = kSrc + "/models/radar4d/forest/loop_verifier.yaml";
  EXPECT_EQ(occurrences(log, "[warn] loops: model "), 2u) << log;
  EXPECT_NE(log.find("[warn] loops: model " + verifier + " (classifier.logistic_regression parameter 'model')"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("was trained on {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, "
                     "radar_detection_model: independent}, but this run's data node 'data' gives {source: sim, "
                     "world: small, radar: 4d, radar_profile: ti_iwr6843, radar_detection_model: independent} "
                     "(differs in world, radar_profile)"),
            std::string::npos)
      << log;
  EXPECT_NE(readText(dir + ".ti.log").find("[warn] loops: model " + verifier), std::string::npos)
      << "the warning reaches the terminal even with --quiet";
  const YAML::Node metrics = YAML::LoadFile(dir + "/ti/metrics.json");
  EXPECT_EQ(metrics["status"].as<std::string>(), "ok");
  EXPECT_EQ(metrics["counters"]["loops"]["model_profile_mismatches"].as<int>(), 2);

  // The same models without training.data: they load, nothing is known, nothing is said.
  copyForestModels(dir + "/old", [](std::string t) { return replaceLine(t, "  data: ", ""); });
  ASSERT_NE(readText(dir + "/old/loop_verifier.yaml").find("date_utc"), std::string::npos);
  ASSERT_EQ(readText(dir + "/old/loop_verifier.yaml").find("  data: "), std::string::npos);
  ASSERT_EQ(rslamCli(small + models(dir + "/old") + " --out " + dir + "/old_run", dir + ".old.log"), 0);
  EXPECT_EQ(readText(dir + "/old_run/log.txt").find("[warn]"), std::string::npos) << readText(dir + "/old_run/log.txt");
  EXPECT_FALSE(YAML::LoadFile(dir + "/old_run/metrics.json")["counters"]["loops"]["model_profile_mismatches"]);

  // Models that record the small world with the default profile, on the small world: no warning.
  copyForestModels(dir + "/small", [](std::string t) {
    return replaceLine(t, "  data: ",
                       "  data: {source: sim, world: small, radar: 4d, radar_profile: hugin_a3, "
                       "radar_detection_model: independent, seeds: [101]}");
  });
  ASSERT_EQ(rslamCli(small + models(dir + "/small") + " --out " + dir + "/small_run", dir + ".small.log"), 0);
  EXPECT_EQ(readText(dir + "/small_run/log.txt").find("[warn]"), std::string::npos)
      << readText(dir + "/small_run/log.txt");
  // ... and with radar-like detections the detection model is named.
  ASSERT_EQ(rslamCli(small + models(dir + "/small") +
                         " --set nodes.data.params.radar_detection_model=radar_like --out " + dir + "/radar_like",
                     dir + ".rl.log"),
            0);
  const std::string rl = readText(dir + "/radar_like/log.txt");
  EXPECT_EQ(occurrences(rl, "(differs in radar_detection_model)"), 2u) << rl;

  // A recording instead of the simulator: the warning names the source and its file, and says
  // that its sensor profile is not known (the real TI bag with the forest models).
  if (fs::exists(std::string(RSLAM_SHARED_DIR) + "/data/real/ti_mmwave_rospkg_demo.bag")) {
    ASSERT_EQ(
        rslamCli("run " + kSrc + "/configs/real/ti_mmwave_tbv.yaml --quiet --out " + dir + "/real", dir + ".real.log"),
        0);
    const std::string real = readText(dir + "/real/log.txt");
    EXPECT_EQ(occurrences(real, "gives {source: source.rosbag, path: "), 2u) << real;
    EXPECT_EQ(occurrences(real, "(differs in source; a recording's sensor profile cannot be read from the config)"), 2u)
        << real;
  }
  fs::remove_all(dir);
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
