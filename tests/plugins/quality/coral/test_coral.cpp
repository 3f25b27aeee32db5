#include <gtest/gtest.h>

#include <cmath>

#include "rslam/testing/quality_test_support.hpp"
#include "rslam/quality/coral.hpp"
#include "rslam/quality/entropy.hpp"
#include <rslam/testing.hpp>

using namespace rslam;
using namespace rslam::quality;
using rslam::quality::testing::makeScanPair;
using rslam::quality::testing::planarPose;

namespace {

double differential(const QualityMeasures& m) { return m.values.at("H_j") - m.values.at("H_s"); }

void expectFinite(const QualityMeasures& m) {
  for (const auto& name : coralMeasureNames()) {
    ASSERT_TRUE(m.values.count(name)) << name;
    EXPECT_TRUE(std::isfinite(m.values.at(name))) << name;
  }
}

CoralQuality configured(const std::map<std::string, ParamValue>& overrides = {}) {
  CoralQuality q;
  rslam::testing::TestContext ctx;
  q.configure(rslam::testing::paramsFrom(CoralQuality::schema(), overrides), ctx);
  return q;
}

}  // namespace

TEST(Coral, SchemaDefaultsMatchThePublishedSettings) {
  const auto s = CoralQuality::schema();
  EXPECT_EQ(std::get<double>(s.find("radius_m")->default_value), 1.0);
  EXPECT_EQ(std::get<std::int64_t>(s.find("min_points")->default_value), 3);
  EXPECT_EQ(std::get<double>(s.find("min_overlap")->default_value), 0.1);
  EXPECT_EQ(configured().measureNames(), (std::vector<std::string>{"H_j", "H_s", "H_o"}));
}

TEST(Coral, AlignedPairScoresBetterThanShifted) {
  const auto pair = makeScanPair(3000, 11, planarPose(1.5, -0.8, 0.1), 0.03, false);
  for (int dim : {2, 3}) {
    const CoralQuality q = configured({{"dimension", std::int64_t{dim}}});
    const QualityMeasures aligned = q.evaluate(pair.source, pair.target, pair.T_target_source);
    expectFinite(aligned);
    EXPECT_TRUE(aligned.valid);
    EXPECT_GT(aligned.values.at("H_o"), 0.8) << "dim " << dim;
    double previous = differential(aligned);
    for (double shift_m : {0.25, 0.5, 1.0}) {
      const Eigen::Isometry3d T = pair.T_target_source * planarPose(shift_m, shift_m, 0.0);
      const QualityMeasures shifted = q.evaluate(pair.source, pair.target, T);
      expectFinite(shifted);
      EXPECT_GT(differential(shifted), previous) << "dim " << dim << " shift " << shift_m;
      previous = differential(shifted);
    }
    // A rotation about the source sensor misaligns as well.
    const QualityMeasures rotated = q.evaluate(pair.source, pair.target, pair.T_target_source * planarPose(0, 0, 0.05));
    EXPECT_GT(differential(rotated), differential(aligned)) << "dim " << dim;
  }
}

TEST(Coral, TwoDimensionalIgnoresHeight) {
  const auto pair = makeScanPair(1500, 12, planarPose(0.5, 0.5, 0.0), 0.03, false);
  const CoralQuality q2 = configured({{"dimension", std::int64_t{2}}});
  Eigen::Isometry3d lifted = pair.T_target_source;
  lifted.translation().z() += 0.7;
  const auto a = q2.evaluate(pair.source, pair.target, pair.T_target_source);
  const auto b = q2.evaluate(pair.source, pair.target, lifted);
  for (const auto& name : coralMeasureNames()) EXPECT_NEAR(a.values.at(name), b.values.at(name), 1e-9) << name;
}

TEST(Coral, DegenerateInputIsInvalidAndFinite) {
  const CoralQuality q = configured();
  const auto pair = makeScanPair(500, 13, planarPose(0, 0, 0), 0.03, false);
  AlignmentInput empty;
  empty.cloud = std::make_shared<RadarCloud>();
  AlignmentInput null_cloud;

  for (const auto& [src, tgt] : {std::pair<const AlignmentInput*, const AlignmentInput*>{&empty, &pair.target},
                                 {&pair.source, &empty},
                                 {&null_cloud, &pair.target},
                                 {&pair.source, &null_cloud}}) {
    const auto m = q.evaluate(*src, *tgt, Eigen::Isometry3d::Identity());
    EXPECT_FALSE(m.valid);
    expectFinite(m);
    EXPECT_EQ(m.values.at("H_j"), 0.0);
    EXPECT_EQ(m.values.at("H_s"), 0.0);
    EXPECT_EQ(m.values.at("H_o"), 0.0);
  }

  // No overlap: the source is 1 km away.
  const auto far = q.evaluate(pair.source, pair.target, planarPose(1000.0, 0.0, 0.0));
  EXPECT_FALSE(far.valid);
  expectFinite(far);
  EXPECT_EQ(far.values.at("H_o"), 0.0);

  // Too few points for any covariance.
  AlignmentInput tiny;
  auto c = std::make_shared<RadarCloud>();
  c->push_back(Eigen::Vector3f(0, 0, 0), 0, 0);
  c->push_back(Eigen::Vector3f(0.1f, 0, 0), 0, 0);
  tiny.cloud = c;
  const auto few = q.evaluate(tiny, tiny, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(few.valid);
  expectFinite(few);

  // Invalid returns (NaN coordinates) take no part.
  auto with_nan = std::make_shared<RadarCloud>(*pair.source.cloud);
  with_nan->push_back(Eigen::Vector3f(std::nanf(""), 0, 0), 0, 0);
  AlignmentInput nan_input;
  nan_input.cloud = with_nan;
  const auto nan_m = q.evaluate(nan_input, pair.target, Eigen::Isometry3d::Identity());
  expectFinite(nan_m);
  EXPECT_TRUE(nan_m.valid);

  // Identical points (zero covariance): finite thanks to epsilon.
  AlignmentInput stacked;
  auto s = std::make_shared<RadarCloud>();
  for (int i = 0; i < 5; ++i) s->push_back(Eigen::Vector3f(1, 2, 3), 0, 0);
  stacked.cloud = s;
  const auto same = q.evaluate(stacked, stacked, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(same.valid);
  expectFinite(same);
}

TEST(Coral, SmallOverlapFlagsThePairInvalid) {
  const CoralQuality q = configured();
  const auto pair = makeScanPair(2000, 14, planarPose(0, 0, 0), 0.03, false);
  // Keep only a sliver of the source near the target: most source points are far away.
  auto src = std::make_shared<RadarCloud>(*pair.source.cloud);
  for (auto& p : src->xyz_m)
    if (!(p.x() < -19.0f && p.y() > 8.0f)) p.x() += 500.0f;
  AlignmentInput sliver;
  sliver.cloud = src;
  const auto m = q.evaluate(sliver, pair.target, Eigen::Isometry3d::Identity());
  expectFinite(m);
  EXPECT_GT(m.values.at("H_o"), 0.0);
  EXPECT_LT(m.values.at("H_o"), 0.1);
  EXPECT_FALSE(m.valid);
}

namespace {

// O(n²) reference of the CorAl definition, independent of the grid search in the library.
QualityMeasures bruteForceCoral(const RadarCloud& source, const RadarCloud& target, const Eigen::Isometry3d& T,
                                const CoralOptions& o) {
  std::vector<Eigen::VectorXd> pts;
  std::vector<bool> from_target;
  for (const auto& p : target.xyz_m) {
    pts.push_back(p.cast<double>().head(o.dimension));
    from_target.push_back(true);
  }
  for (const auto& p : source.xyz_m) {
    pts.push_back((T * p.cast<double>()).head(o.dimension));
    from_target.push_back(false);
  }
  double hs = 0, hj = 0;
  int valid = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::vector<Eigen::VectorXd> own, joint;
    int other = 0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if ((pts[k] - pts[i]).squaredNorm() >= o.radius_m * o.radius_m) continue;
      joint.push_back(pts[k]);
      if (from_target[k] == from_target[i])
        own.push_back(pts[k]);
      else
        ++other;
    }
    if (static_cast<int>(own.size()) < o.min_points || other < o.min_other_neighbours) continue;
    auto toMatrix = [&](const std::vector<Eigen::VectorXd>& v) {
      Eigen::MatrixXd m(o.dimension, static_cast<Eigen::Index>(v.size()));
      for (std::size_t k = 0; k < v.size(); ++k) m.col(static_cast<Eigen::Index>(k)) = v[k];
      return m;
    };
    hs += gaussianEntropy(sampleCovariance(toMatrix(own)), o.epsilon_m2);
    hj += gaussianEntropy(sampleCovariance(toMatrix(joint)), o.epsilon_m2);
    ++valid;
  }
  QualityMeasures m;
  m.values = {{"H_j", valid ? hj / valid : 0.0},
              {"H_s", valid ? hs / valid : 0.0},
              {"H_o", static_cast<double>(valid) / static_cast<double>(pts.size())}};
  return m;
}

}  // namespace

TEST(Coral, MatchesBruteForceDefinition) {
  const auto pair = makeScanPair(600, 15, planarPose(0.7, -0.3, 0.2), 0.05, false);
  // One far outlier stretches the extent to ~10'000 km: the grid must widen its cells, not break.
  auto far_target = std::make_shared<RadarCloud>(*pair.target.cloud);
  far_target->push_back(Eigen::Vector3f(1e7f, -3e6f, 10.0f), 0, 0);
  for (const auto& target : {pair.target.cloud, std::shared_ptr<const RadarCloud>(far_target)})
    for (int dim : {2, 3})
      for (double radius : {0.5, 1.0, 2.5}) {
        CoralOptions o;
        o.dimension = dim;
        o.radius_m = radius;
        const auto fast =
            evaluateCoral(pair.source.cloud.get(), target.get(), pair.T_target_source * planarPose(0.2, 0.1, 0.01), o);
        const auto ref =
            bruteForceCoral(*pair.source.cloud, *target, pair.T_target_source * planarPose(0.2, 0.1, 0.01), o);
        for (const auto& name : coralMeasureNames())
          EXPECT_NEAR(fast.values.at(name), ref.values.at(name), 1e-9) << name << " dim " << dim << " r " << radius;
      }
}
