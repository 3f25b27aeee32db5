#include <gtest/gtest.h>

#include <rslam/io/roc.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "rslam/logreg/logistic_regression.hpp"
#include "rslam/logreg/logistic_regression_classifier.hpp"
#include <rslam/testing.hpp>

using namespace rslam;
using namespace rslam::logreg;

namespace {

struct Data {
  std::vector<std::vector<double>> X;
  std::vector<int> y;
};

// Features with very different scales and offsets (like C_f, C_o, C_a); labels drawn from the
// true logistic model z = b + βᵀx.
Data generate(std::size_t n, const std::vector<double>& beta, double b, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> f0(5.0, 2.0), f1(100.0, 30.0), f2(-1.0, 0.1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Data d;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> x = {f0(rng), f1(rng), f2(rng)};
    const double z = b + beta[0] * x[0] + beta[1] * x[1] + beta[2] * x[2];
    d.X.push_back(x);
    d.y.push_back(u(rng) < sigmoid(z) ? 1 : 0);
  }
  return d;
}

const std::vector<std::string> kNames = {"C_f", "C_o", "C_a"};

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rslam_test_classifier_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

double balancedAccuracy(const LogisticRegressionModel& m, const Data& d) {
  double tp = 0, tn = 0, p = 0, n = 0;
  for (std::size_t i = 0; i < d.X.size(); ++i) {
    const bool predicted = m.probability(d.X[i]) > 0.5;
    if (d.y[i]) {
      ++p;
      tp += predicted;
    } else {
      ++n;
      tn += !predicted;
    }
  }
  return 0.5 * (tp / p + tn / n);
}

}  // namespace

TEST(LogisticRegression, RecoversKnownCoefficients) {
  const std::vector<double> beta = {-0.8, 0.03, 4.0};
  const double b = 1.5;
  const Data d = generate(100000, beta, b, 1);
  TrainingOptions opt;
  opt.l2 = 0.0;
  opt.balance_classes = false;
  TrainingReport rep;
  const auto m = LogisticRegressionModel::train(kNames, d.X, d.y, opt, &rep);
  EXPECT_TRUE(rep.converged);
  EXPECT_LT(rep.iterations, 30);
  const Eigen::VectorXd c = m.coefficients();
  // Standard errors at n = 1e5 are ~1 % of these values; 5 % is a comfortable bound.
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(c(j), beta[static_cast<std::size_t>(j)], 0.05 * std::abs(beta[static_cast<std::size_t>(j)])) << j;
  EXPECT_NEAR(m.intercept(), b, 0.25);

  // Class balancing reweights a correctly specified model: the slopes stay, the intercept moves
  // by ln(w_pos / w_neg) = ln(n_neg / n_pos).
  std::size_t pos = 0;
  for (int y : d.y) pos += static_cast<std::size_t>(y);
  opt.balance_classes = true;
  const auto mb = LogisticRegressionModel::train(kNames, d.X, d.y, opt);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(mb.coefficients()(j), c(j), 0.05 * std::abs(c(j))) << j;
  EXPECT_NEAR(mb.intercept() - m.intercept(),
              std::log(static_cast<double>(d.y.size() - pos) / static_cast<double>(pos)), 0.1);

  // The default small L2 barely changes a well-posed fit.
  const auto mr = LogisticRegressionModel::train(kNames, d.X, d.y, TrainingOptions{});
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(mr.coefficients()(j), mb.coefficients()(j), 0.03 * std::abs(c(j))) << j;
}

TEST(LogisticRegression, SeparableDataStaysFinite) {
  Data d;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double a = u(rng), c = u(rng);
    d.X.push_back({a, c, 10.0 * c});  // third column collinear with the second
    d.y.push_back(a > 0.0 ? 1 : 0);   // perfectly separable by the first feature
  }
  TrainingReport rep;
  const auto m = LogisticRegressionModel::train(kNames, d.X, d.y, TrainingOptions{}, &rep);
  EXPECT_TRUE(rep.converged);
  EXPECT_TRUE(m.standardizedCoefficients().allFinite());
  EXPECT_LT(m.standardizedCoefficients().norm(), 1e3);
  EXPECT_GT(m.coefficients()(0), 0.0);
  EXPECT_GT(m.probability({0.5, 0.0, 0.0}), 0.99);
  EXPECT_LT(m.probability({-0.5, 0.0, 0.0}), 0.01);
  EXPECT_EQ(m.probability({1e6, 0.0, 0.0}), 1.0);  // sigmoid saturates, never NaN
  EXPECT_EQ(m.probability({-1e6, 0.0, 0.0}), 0.0);

  // Without L2 the optimum is at infinity: training stops at max_iterations, still finite.
  TrainingOptions none;
  none.l2 = 0.0;
  none.max_iterations = 50;
  const auto m0 = LogisticRegressionModel::train(kNames, d.X, d.y, none, &rep);
  EXPECT_TRUE(m0.standardizedCoefficients().allFinite());
  EXPECT_TRUE(std::isfinite(m0.standardizedIntercept()));
  EXPECT_GT(m0.probability({0.5, 0.0, 0.0}), 0.99);
}

TEST(LogisticRegression, ClassBalancingMattersOnImbalancedData) {
  // 1 positive per ~12 negatives (as 1 aligned + 12 perturbed), overlapping classes.
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Data d;
  for (int i = 0; i < 13000; ++i) {
    const int y = u(rng) < 1.0 / 13.0 ? 1 : 0;
    d.X.push_back({g(rng) + (y ? 1.0 : 0.0), 50.0 + 10.0 * g(rng), g(rng)});
    d.y.push_back(y);
  }
  TrainingOptions unbalanced;
  unbalanced.balance_classes = false;
  const auto mu = LogisticRegressionModel::train(kNames, d.X, d.y, unbalanced);
  const auto mb = LogisticRegressionModel::train(kNames, d.X, d.y, TrainingOptions{});
  const double ba_u = balancedAccuracy(mu, d);
  const double ba_b = balancedAccuracy(mb, d);
  // Unweighted, the classifier calls nearly everything negative at p = 0.5.
  EXPECT_LT(ba_u, 0.56);
  EXPECT_GT(ba_b, 0.65);
  EXPECT_GT(mb.intercept(), mu.intercept() + 1.5);  // ≈ ln(12)
}

TEST(LogisticRegression, RejectsBadTrainingInput) {
  EXPECT_THROW(LogisticRegressionModel::train(kNames, {{1, 2, 3}, {1, 2, 3}}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(LogisticRegressionModel::train(kNames, {{1, 2, 3}, {1, 2}}, {1, 0}), std::invalid_argument);
  EXPECT_THROW(LogisticRegressionModel::train(kNames, {{1, 2, 3}, {1, 2, NAN}}, {1, 0}), std::invalid_argument);
  EXPECT_THROW(LogisticRegressionModel::train(kNames, {{1, 2, 3}, {1, 2, 4}}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(LogisticRegressionModel::train(kNames, {{1, 2, 3}}, {1, 0}), std::invalid_argument);
}

TEST(LogisticRegression, SavedModelRoundTripsExactly) {
  const Data d = generate(5000, {-0.8, 0.03, 4.0}, 1.5, 4);
  auto m = LogisticRegressionModel::train(kNames, d.X, d.y);
  m.setOrigin("rslam train --config \"alignment.yaml\": 'quoted', colon: yes");
  const std::string path = tempPath("roundtrip.yaml");
  m.save(path);
  const auto back = LogisticRegressionModel::load(path, kNames);
  EXPECT_EQ(back.featureNames(), m.featureNames());
  EXPECT_EQ(back.mean(), m.mean());
  EXPECT_EQ(back.stddev(), m.stddev());
  EXPECT_EQ(back.standardizedCoefficients(), m.standardizedCoefficients());
  EXPECT_EQ(back.standardizedIntercept(), m.standardizedIntercept());
  EXPECT_EQ(back.coefficients(), m.coefficients());
  EXPECT_EQ(back.intercept(), m.intercept());
  EXPECT_EQ(back.trainingInfo().origin, m.trainingInfo().origin);
  EXPECT_EQ(back.trainingInfo().samples, 5000u);
  EXPECT_EQ(back.trainingInfo().positives + back.trainingInfo().negatives, 5000u);
  EXPECT_EQ(back.trainingInfo().date_utc, m.trainingInfo().date_utc);
  EXPECT_EQ(back.trainingInfo().date_utc.size(), 20u);  // 2024-01-02T03:04:05Z
  for (std::size_t i = 0; i < 200; ++i) EXPECT_EQ(back.score(d.X[i]), m.score(d.X[i]));
  EXPECT_EQ(back.toYaml(), m.toYaml());

  const std::string text = m.toYaml();
  for (const char* key : {"rslam_model: 1", "kind: logistic_regression", "features: [C_f, C_o, C_a]", "coefficients:",
                          "intercept:", "mean:", "std:", "standardized:", "training:", "origin:", "samples: 5000",
                          "positives:", "negatives:", "date_utc:"})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
}

TEST(LogisticRegression, MismatchedModelIsRefusedNamingBothLists) {
  const Data d = generate(2000, {-0.8, 0.03, 4.0}, 1.5, 5);
  const std::string path = tempPath("mismatch.yaml");
  LogisticRegressionModel::train(kNames, d.X, d.y).save(path);
  try {
    LogisticRegressionModel::load(path, {"H_j", "H_s", "H_o"});
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("[C_f, C_o, C_a]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[H_j, H_s, H_o]"), std::string::npos) << msg;
  }
  // Same names in another order are a mismatch too (the vector is positional).
  EXPECT_THROW(LogisticRegressionModel::load(path, {"C_o", "C_f", "C_a"}), std::runtime_error);
}

TEST(LogisticRegression, HandWrittenAndInconsistentModelFiles) {
  // The published Oxford coefficients written by hand in original units.
  const std::string path = tempPath("published.yaml");
  {
    std::ofstream f(path);
    f << "rslam_model: 1\nkind: logistic_regression\nfeatures: [H_j, H_s, H_o, C_f, C_o, C_a]\n"
         "coefficients: [-15.23, 7.476, -0.068, -1.742, 0.0945, 0.0222]\nintercept: -8.426\n";
  }
  const auto m = LogisticRegressionModel::load(path);
  EXPECT_NEAR(m.score({0, 0, 0, 0, 0, 0}), -8.426, 1e-12);
  EXPECT_NEAR(m.score({1, 0, 0, 0, 10, 0}), -8.426 - 15.23 + 0.945, 1e-12);

  const Data d = generate(2000, {-0.8, 0.03, 4.0}, 1.5, 6);
  std::string text = LogisticRegressionModel::train(kNames, d.X, d.y).toYaml();
  const auto pos = text.find("intercept: ");
  text.replace(pos, 11, "intercept: 1000");  // edit only the original-unit intercept
  EXPECT_THROW(LogisticRegressionModel::fromYaml(text), std::runtime_error);
  EXPECT_THROW(LogisticRegressionModel::fromYaml("rslam_model: 2\nkind: logistic_regression\n"), std::runtime_error);
  EXPECT_THROW(LogisticRegressionModel::fromYaml("rslam_model: 1\nkind: svm\n"), std::runtime_error);
  EXPECT_THROW(LogisticRegressionModel::load(tempPath("does_not_exist.yaml")), std::runtime_error);
}

TEST(LogisticRegression, HeldOutAurocIsHigh) {
  const std::vector<double> beta = {-0.8, 0.03, 4.0};
  const Data train = generate(20000, beta, 1.5, 7);
  const Data test = generate(5000, beta, 1.5, 8);
  const auto m = LogisticRegressionModel::train(kNames, train.X, train.y);
  std::vector<double> scores;
  std::vector<bool> positive;
  for (std::size_t i = 0; i < test.X.size(); ++i) {
    scores.push_back(m.score(test.X[i]));
    positive.push_back(test.y[i] == 1);
  }
  const auto roc = rslam::io::computeRoc(scores, positive);
  // The true model's AUROC on this generator is ~0.88: the trained model must come close to it.
  EXPECT_GT(roc.auroc, 0.85);
  std::vector<double> true_scores;
  for (const auto& x : test.X) true_scores.push_back(1.5 + beta[0] * x[0] + beta[1] * x[1] + beta[2] * x[2]);
  EXPECT_NEAR(roc.auroc, rslam::io::computeRoc(true_scores, positive).auroc, 0.005);
}

TEST(LogisticRegressionClassifier, PluginTrainsSavesAndLoads) {
  using rslam::testing::paramsFrom;
  const auto schema = LogisticRegressionClassifier::schema();
  rslam::testing::TestContext ctx("node", std::filesystem::path(tempPath("x")).parent_path().string());

  LogisticRegressionClassifier untrained;
  untrained.configure(paramsFrom(schema), ctx);
  EXPECT_EQ(untrained.featureNames(), kNames);
  EXPECT_THROW(untrained.score({1, 2, 3}), std::logic_error);
  EXPECT_THROW(untrained.probability({1, 2, 3}), std::logic_error);
  EXPECT_THROW(untrained.save(tempPath("never.yaml"), "x"), std::logic_error);

  const Data d = generate(5000, {-0.8, 0.03, 4.0}, 1.5, 9);
  LogisticRegressionClassifier c;
  c.configure(paramsFrom(schema, {{"l2", 1e-2}, {"max_iterations", std::int64_t{50}}}), ctx);
  c.train(d.X, d.y);
  ASSERT_TRUE(c.trained());
  EXPECT_TRUE(c.lastTrainingReport().converged);
  EXPECT_NEAR(c.probability(d.X[0]), sigmoid(c.score(d.X[0])), 1e-15);
  EXPECT_THROW(c.score({1, 2}), std::invalid_argument);
  c.save(tempPath("plugin.yaml"), "test: PluginTrainsSavesAndLoads");

  // The model path is resolved against the config folder (here: the temp folder).
  LogisticRegressionClassifier loaded;
  loaded.configure(paramsFrom(schema, {{"model", std::string("plugin.yaml")}}), ctx);
  ASSERT_TRUE(loaded.trained());
  EXPECT_EQ(loaded.model().trainingInfo().origin, "test: PluginTrainsSavesAndLoads");
  for (std::size_t i = 0; i < 50; ++i) EXPECT_EQ(loaded.score(d.X[i]), c.score(d.X[i]));

  LogisticRegressionClassifier wrong;
  EXPECT_THROW(
      wrong.configure(paramsFrom(schema, {{"model", std::string("plugin.yaml")},
                                          {"features", std::vector<std::string>{"d_odom", "d_sc", "d_align"}}}),
                      ctx),
      std::runtime_error);
}

// `rslam train` appends the training data's description to the provenance after its first line
// (Classifier::save takes one string); the classifier stores it as training.data and a saved
// model loads it back. A model without the block (every file before 2026-12-24) still loads.
TEST(LogisticRegressionClassifier, TrainingDataIsRecordedFromTheProvenanceAndOptional) {
  using rslam::testing::paramsFrom;
  const auto schema = LogisticRegressionClassifier::schema();
  rslam::testing::TestContext ctx("node", std::filesystem::path(tempPath("x")).parent_path().string());
  const Data d = generate(3000, {-0.8, 0.03, 4.0}, 1.5, 21);
  LogisticRegressionClassifier c;
  c.configure(paramsFrom(schema), ctx);
  c.train(d.X, d.y);
  const std::string path = tempPath("with_data.yaml");
  c.save(path,
         "rslam train alignment odometry.yaml (3000 samples)\n"
         "data: {source: sim, world: small, radar: 4d, radar_profile: ti_iwr6843, radar_detection_model: radar_like, "
         "seeds: [3, 4]}");
  const YAML::Node file = YAML::LoadFile(path);
  EXPECT_EQ(file["training"]["origin"].as<std::string>(), "rslam train alignment odometry.yaml (3000 samples)");
  const YAML::Node data = file["training"]["data"];
  ASSERT_TRUE(data.IsMap());
  EXPECT_EQ(data["source"].as<std::string>(), "sim");
  EXPECT_EQ(data["world"].as<std::string>(), "small");
  EXPECT_EQ(data["radar_profile"].as<std::string>(), "ti_iwr6843");
  EXPECT_EQ(data["radar_detection_model"].as<std::string>(), "radar_like");
  EXPECT_EQ(data["seeds"].as<std::vector<int>>(), (std::vector<int>{3, 4}));

  LogisticRegressionClassifier loaded;
  loaded.configure(paramsFrom(schema, {{"model", std::string("with_data.yaml")}}), ctx);
  EXPECT_EQ(YAML::Load(loaded.model().trainingInfo().data)["radar_profile"].as<std::string>(), "ti_iwr6843");
  // Saved again without a provenance, the model keeps its origin and its training data.
  const std::string again = tempPath("with_data_again.yaml");
  loaded.save(again, "");
  EXPECT_EQ(LogisticRegressionModel::load(again).toYaml(), LogisticRegressionModel::load(path).toYaml());

  // Several lines of free text that are not such a map stay the origin, whole.
  c.save(tempPath("free_text.yaml"), "made by hand\nfrom notes: see the log");
  const auto free_text = LogisticRegressionModel::load(tempPath("free_text.yaml"));
  EXPECT_EQ(free_text.trainingInfo().origin, "made by hand\nfrom notes: see the log");
  EXPECT_TRUE(free_text.trainingInfo().data.empty());

  // A file without training.data loads (its data is unknown); a data block that is not a map is refused.
  std::string text = LogisticRegressionModel::load(path).toYaml();
  const auto at = text.find("  data: ");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string without = text.substr(0, at) + text.substr(text.find('\n', at) + 1);
  const auto old = LogisticRegressionModel::fromYaml(without);
  EXPECT_TRUE(old.trainingInfo().data.empty());
  EXPECT_EQ(old.score(d.X[0]), c.score(d.X[0]));
  EXPECT_THROW(
      LogisticRegressionModel::fromYaml(text.substr(0, at) + "  data: 101\n" + text.substr(text.find('\n', at) + 1)),
      std::runtime_error);
}

// Every model under models/ parses with the real loader and says what it was trained on: the
// simulator, a world, which radar, for the 4D radar the sensor profile and detection model (the
// default, hugin_a3 with independent detections, for the forest and mine models, trained before
// the profiles existed; ti_iwr6843 for models/radar4d/ti_indoor/, the real TI bag's simulated
// twin, session 15) and the seeds, which are training seeds (101-110), never evaluation seeds.
TEST(LogisticRegression, EveryShippedModelLoadsAndRecordsItsTrainingData) {
  const std::filesystem::path root = std::filesystem::path(RSLAM_SOURCE_DIR) / "models";
  std::size_t models = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().string();
    SCOPED_TRACE(file);
    const LogisticRegressionModel m = LogisticRegressionModel::load(file);
    ASSERT_TRUE(m.trained());
    ASSERT_FALSE(m.trainingInfo().data.empty());
    const YAML::Node data = YAML::Load(m.trainingInfo().data);
    EXPECT_EQ(data["source"].as<std::string>(), "sim");
    const std::string world = data["world"].as<std::string>();
    const bool ti = file.find("/models/radar4d/ti_indoor/") != std::string::npos;
    EXPECT_TRUE(ti ? world == "indoor" : (world == "forest" || world == "mine")) << world;
    if (!ti) {
      // The folder names the world: <world>/, or <world>_<variant>/ for candidate sets (spinning/mine_median/).
      EXPECT_TRUE(file.find("/" + world + "/") != std::string::npos ||
                  file.find("/" + world + "_") != std::string::npos)
          << "the folder names the world";
    }
    const bool spinning = file.find("/models/spinning/") != std::string::npos;
    EXPECT_EQ(data["radar"].as<std::string>(), spinning ? "spinning" : "4d");
    if (!spinning) {
      EXPECT_EQ(data["radar_profile"].as<std::string>(), ti ? "ti_iwr6843" : "hugin_a3");
      EXPECT_EQ(data["radar_detection_model"].as<std::string>(), "independent");
    } else {
      EXPECT_FALSE(data["radar_profile"]);
    }
    ASSERT_TRUE(data["seeds"].IsSequence());
    for (const int seed : data["seeds"].as<std::vector<int>>()) {
      EXPECT_GE(seed, 101);
      EXPECT_LE(seed, 110);
    }
    ++models;
  }
  EXPECT_GE(models, 21u);
}
