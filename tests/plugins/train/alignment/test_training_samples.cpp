// train.alignment's training-sample generator (in rslam_quality, plugins/quality/common).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "rslam/testing/quality_test_support.hpp"
#include "rslam/quality/cfear_quality.hpp"
#include "rslam/quality/coral.hpp"
#include "rslam/quality/training_samples.hpp"

using namespace rslam;
using namespace rslam::quality;
using rslam::quality::testing::planarPose;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Reports the transform it was evaluated with, so the test sees exactly what the generator asked.
class PoseEcho : public Quality {
 public:
  void configure(const Params&, Context&) override {}
  std::vector<std::string> measureNames() const override { return {"tx", "ty", "yaw"}; }
  QualityMeasures evaluate(const AlignmentInput&, const AlignmentInput&, const Eigen::Isometry3d& T) const override {
    const Eigen::Matrix3d R = T.linear();
    return {{{"tx", T.translation().x()}, {"ty", T.translation().y()}, {"yaw", std::atan2(R(1, 0), R(0, 0))}}, true};
  }
};

std::vector<TrainingKeyframe> path(const std::vector<double>& steps_m) {
  std::vector<TrainingKeyframe> kfs;
  Eigen::Isometry3d T = planarPose(3.0, -2.0, 0.4);
  kfs.push_back({0, T, {}});
  for (std::size_t k = 0; k < steps_m.size(); ++k) {
    T = T * planarPose(steps_m[k], 0.1 * steps_m[k], 0.03);
    kfs.push_back({static_cast<std::int64_t>(k + 1), T, {}});
  }
  return kfs;
}

}  // namespace

TEST(TrainingSamples, ThirteenSamplesPerPairWithLabelsAndMagnitudes) {
  // Steps 1.0, 0.3 (too short: skipped), 1.2, 0.8 m → 3 pairs.
  const auto kfs = path({1.0, 0.3, 1.2, 0.8});
  const auto set = generateAlignmentSamples(kfs, {std::make_shared<PoseEcho>()});
  EXPECT_EQ(set.feature_names, (std::vector<std::string>{"tx", "ty", "yaw"}));
  ASSERT_EQ(set.samples.size(), 3u * 13u);

  const std::map<std::string, std::pair<double, double>> levels = {
      {"small", {0.5, 0.5 * kDeg}}, {"medium", {1.0, 2.0 * kDeg}}, {"large", {2.0, 15.0 * kDeg}}};
  for (std::size_t pair = 0; pair < 3; ++pair) {
    const AlignmentSample& aligned = set.samples[pair * 13];
    EXPECT_EQ(aligned.label, 1);
    EXPECT_EQ(aligned.perturbation, "aligned");
    const TrainingKeyframe& src = kfs[static_cast<std::size_t>(aligned.source_id)];
    const TrainingKeyframe& tgt = kfs[static_cast<std::size_t>(aligned.target_id)];
    EXPECT_EQ(aligned.source_id, aligned.target_id + 1);
    EXPECT_NE(aligned.source_id, 2);  // the 0.3 m pair (1 → 2) is skipped
    const Eigen::Isometry3d T_odom = tgt.T_world_base.inverse() * src.T_world_base;
    EXPECT_TRUE(aligned.T_target_source.isApprox(T_odom, 1e-12));
    EXPECT_NEAR(aligned.features[0], T_odom.translation().x(), 1e-12);

    int positives = 0;
    std::map<std::string, int> seen;
    for (std::size_t k = 0; k < 13; ++k) {
      const AlignmentSample& s = set.samples[pair * 13 + k];
      positives += s.label;
      EXPECT_EQ(s.source_id, aligned.source_id);
      if (s.label == 1) continue;
      ++seen[s.perturbation];
      const std::string level = s.perturbation.substr(0, s.perturbation.find('_'));
      const std::string dir = s.perturbation.substr(s.perturbation.find('_') + 1);
      ASSERT_TRUE(levels.count(level)) << s.perturbation;
      const auto [m, theta] = levels.at(level);
      // The disturbance, expressed in the source frame, is exactly Δ = [Rz(s·θ) | s·m·axis].
      const Eigen::Isometry3d delta = T_odom.inverse() * s.T_target_source;
      const double sign = dir[0] == '+' ? 1.0 : -1.0;
      const Eigen::Vector3d axis = dir[1] == 'x' ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      EXPECT_TRUE(delta.translation().isApprox(sign * m * axis, 1e-9)) << s.perturbation;
      const Eigen::AngleAxisd aa(delta.linear());
      EXPECT_NEAR(aa.angle(), theta, 1e-9) << s.perturbation;
      EXPECT_NEAR(aa.axis().z() * aa.angle(), sign * theta, 1e-9) << s.perturbation;
      EXPECT_DOUBLE_EQ(std::abs(s.perturbation_translation_m), m);
      EXPECT_DOUBLE_EQ(std::abs(s.perturbation_rotation_rad), theta);
    }
    EXPECT_EQ(positives, 1);
    EXPECT_EQ(seen.size(), 12u);
  }
}

TEST(TrainingSamples, CsvHasHeaderAndOneRowPerSample) {
  const auto set = generateAlignmentSamples(path({1.0, 1.0}), {std::make_shared<PoseEcho>()});
  std::ostringstream os;
  writeSamplesCsv(os, set);
  std::istringstream is(os.str());
  std::string header;
  std::getline(is, header);
  EXPECT_EQ(header,
            "tx,ty,yaw,label,source_id,target_id,perturbation,perturbation_translation_m,"
            "perturbation_rotation_deg,valid");
  std::size_t rows = 0;
  std::string line, last;
  while (std::getline(is, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, set.samples.size());
  EXPECT_NE(last.find(",0,2,1,large_-y,-2,"), std::string::npos) << last;
}

TEST(TrainingSamples, DuplicateMeasureNamesAreRefused) {
  EXPECT_THROW(generateAlignmentSamples(path({1.0}), {std::make_shared<PoseEcho>(), std::make_shared<PoseEcho>()}),
               std::invalid_argument);
}

TEST(TrainingSamples, RealMeasuresSeparateAlignedFromLargePerturbation) {
  // Three keyframes of the synthetic world; CorAl + CFEAR features.
  std::vector<TrainingKeyframe> kfs;
  std::mt19937 rng(5);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Isometry3d T = planarPose(1.2 * k, 0.3 * k, 0.05 * k);
    AlignmentInput in;
    in.cloud = rslam::quality::testing::toCloud(rslam::quality::testing::sampleWorld(2500, 0.03, rng), T);
    in.surface_points = rslam::quality::testing::surfacePoints(*in.cloud);
    kfs.push_back({k, T, in});
  }
  const auto set = generateAlignmentSamples(kfs, {std::make_shared<CoralQuality>(), std::make_shared<CfearQuality>()});
  ASSERT_EQ(set.feature_names, (std::vector<std::string>{"H_j", "H_s", "H_o", "C_f", "C_o", "C_a"}));
  ASSERT_EQ(set.samples.size(), 26u);
  for (std::size_t p = 0; p < 2; ++p) {
    const auto& aligned = set.samples[p * 13];
    EXPECT_TRUE(aligned.valid);
    for (std::size_t k = 1; k < 13; ++k) {
      const auto& s = set.samples[p * 13 + k];
      if (s.perturbation.rfind("large", 0) != 0) continue;
      EXPECT_GT(s.features[0] - s.features[1], aligned.features[0] - aligned.features[1]) << s.perturbation;
      EXPECT_GT(s.features[3] / std::max(1.0, s.features[4]), aligned.features[3] / aligned.features[4])
          << s.perturbation;
    }
  }
}
