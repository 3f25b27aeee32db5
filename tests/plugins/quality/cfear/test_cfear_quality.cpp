#include <gtest/gtest.h>

#include <cmath>

#include "rslam/testing/quality_test_support.hpp"
#include "rslam/quality/cfear_quality.hpp"
#include <rslam/testing.hpp>

using namespace rslam;
using namespace rslam::quality;
using rslam::quality::testing::makeScanPair;
using rslam::quality::testing::planarPose;

namespace {

SurfacePoint sp(const Eigen::Vector3d& mean, const Eigen::Vector3d& normal) {
  SurfacePoint s;
  s.mean_m = mean;
  s.normal = normal.normalized();
  s.count = 10;
  return s;
}

CfearQuality configured(const std::map<std::string, ParamValue>& overrides = {}) {
  CfearQuality q;
  rslam::testing::TestContext ctx;
  q.configure(rslam::testing::paramsFrom(CfearQuality::schema(), overrides), ctx);
  return q;
}

}  // namespace

TEST(CfearQuality, HuberCost) {
  EXPECT_DOUBLE_EQ(huberCost(0.1, 0.3), 0.005);
  EXPECT_DOUBLE_EQ(huberCost(-0.3, 0.3), 0.045);
  EXPECT_DOUBLE_EQ(huberCost(1.0, 0.3), 0.3 * (1.0 - 0.15));
}

TEST(CfearQuality, HandMadeCorrespondences) {
  const CfearQuality q = configured();
  EXPECT_EQ(q.measureNames(), (std::vector<std::string>{"C_f", "C_o", "C_a"}));
  AlignmentInput src, tgt;
  tgt.surface_points = {sp({0, 0, 0}, {1, 0, 0}), sp({10, 0, 0}, {0, 1, 0}), sp({20, 0, 0}, {0, 1, 0})};
  src.surface_points = {sp({0.1, 0.5, 0}, {1, 0, 0}),  // r = 0.1 along the target normal
                        sp({11.0, 0, 0}, {0, 1, 0}),   // in-plane offset: r = 0
                        sp({20, 1.0, 0}, {0, 1, 0}),   // r = 1.0: Huber linear part
                        sp({40, 0, 0}, {1, 0, 0})};    // nothing within 2 m
  auto m = q.evaluate(src, tgt, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(m.valid);
  EXPECT_DOUBLE_EQ(m.values.at("C_o"), 3.0);
  EXPECT_NEAR(m.values.at("C_f"), 0.005 + 0.0 + 0.255, 1e-12);
  EXPECT_DOUBLE_EQ(m.values.at("C_a"), 3.5);

  // Normal check: 45° apart is rejected, 20° accepted; disabled, both count.
  AlignmentInput one, tilted45, tilted20;
  one.surface_points = {sp({0, 0, 0}, {1, 0, 0})};
  tilted45.surface_points = {sp({0.2, 0, 0}, {1, 1, 0})};
  tilted20.surface_points = {sp({0.2, 0, 0}, {std::cos(0.35), std::sin(0.35), 0})};
  EXPECT_EQ(q.evaluate(tilted45, one, Eigen::Isometry3d::Identity()).values.at("C_o"), 0.0);
  EXPECT_EQ(q.evaluate(tilted20, one, Eigen::Isometry3d::Identity()).values.at("C_o"), 1.0);
  const CfearQuality unchecked = configured({{"use_normal_check", false}});
  EXPECT_EQ(unchecked.evaluate(tilted45, one, Eigen::Isometry3d::Identity()).values.at("C_o"), 1.0);
  // The source normal is rotated with the pose: a 45° yaw brings the tilted normal onto the target's.
  EXPECT_EQ(q.evaluate(tilted45, one, planarPose(0, 0, -3.14159265358979323846 / 4)).values.at("C_o"), 1.0);
  // Opposite normals only match when the sign is ignored.
  AlignmentInput flipped;
  flipped.surface_points = {sp({0.2, 0, 0}, {-1, 0, 0})};
  EXPECT_EQ(q.evaluate(flipped, one, Eigen::Isometry3d::Identity()).values.at("C_o"), 0.0);
  EXPECT_EQ(
      configured({{"normal_ignore_sign", true}}).evaluate(flipped, one, Eigen::Isometry3d::Identity()).values.at("C_o"),
      1.0);
}

TEST(CfearQuality, MeasuresMoveTheRightWayWithMisalignment) {
  const auto pair = makeScanPair(4000, 21, planarPose(1.0, 0.5, 0.05));
  ASSERT_GT(pair.source.surface_points.size(), 100u);
  ASSERT_GT(pair.target.surface_points.size(), 100u);
  const CfearQuality q = configured();
  std::vector<double> cf, co;
  for (double shift_m : {0.0, 0.25, 0.5, 1.0, 2.0, 4.0}) {
    const auto m =
        q.evaluate(pair.source, pair.target, pair.T_target_source * planarPose(shift_m, -shift_m, 0.02 * shift_m));
    EXPECT_TRUE(std::isfinite(m.values.at("C_f")));
    cf.push_back(m.values.at("C_f"));
    co.push_back(m.values.at("C_o"));
    EXPECT_DOUBLE_EQ(m.values.at("C_a"),
                     0.5 * static_cast<double>(pair.source.surface_points.size() + pair.target.surface_points.size()));
  }
  // Cost rises while correspondences persist; correspondences fall as the shift grows.
  EXPECT_LT(cf[0], cf[1]);
  EXPECT_LT(cf[1], cf[2]);
  EXPECT_LT(cf[2], cf[3]);
  for (std::size_t k = 1; k < co.size(); ++k) EXPECT_LE(co[k], co[k - 1]) << k;
  EXPECT_LT(co.back(), 0.5 * co.front());
  // Aligned: nearly every source surface point finds its partner and the cost is small.
  EXPECT_GT(co[0], 0.8 * static_cast<double>(pair.source.surface_points.size()));
  EXPECT_LT(cf[0] / co[0], 0.01);
}

TEST(CfearQuality, DegenerateInputIsInvalidAndFinite) {
  const CfearQuality q = configured();
  AlignmentInput empty, one;
  one.surface_points = {sp({0, 0, 0}, {1, 0, 0})};
  for (const auto& [s, t] :
       {std::pair<AlignmentInput*, AlignmentInput*>{&empty, &one}, {&one, &empty}, {&empty, &empty}}) {
    const auto m = q.evaluate(*s, *t, Eigen::Isometry3d::Identity());
    EXPECT_FALSE(m.valid);
    EXPECT_EQ(m.values.at("C_f"), 0.0);
    EXPECT_EQ(m.values.at("C_o"), 0.0);
    EXPECT_TRUE(std::isfinite(m.values.at("C_a")));
  }
  EXPECT_DOUBLE_EQ(q.evaluate(one, empty, Eigen::Isometry3d::Identity()).values.at("C_a"), 0.5);
  // A zero normal cannot form a residual: skipped, never NaN.
  AlignmentInput zero;
  SurfacePoint z = sp({0, 0, 0}, {1, 0, 0});
  z.normal = Eigen::Vector3d::Zero();
  zero.surface_points = {z};
  const auto m = q.evaluate(one, zero, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(m.valid);
  EXPECT_TRUE(std::isfinite(m.values.at("C_f")));
}
