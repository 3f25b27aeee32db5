// Timestamp association, Umeyama alignment and the absolute trajectory error.
#include <gtest/gtest.h>
#include <rslam/eval/metrics.hpp>

#include "eval_test_support.hpp"

namespace rslam::eval {
namespace {

using test::pose;
using test::wigglyPath;

std::vector<PosePair> pairsOf(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est) {
  return associateByIndex(gt, est).pairs;
}

std::vector<StampedPose> transformed(const std::vector<StampedPose>& poses, const Eigen::Isometry3d& T,
                                     double scale = 1.0) {
  std::vector<StampedPose> out = poses;
  for (auto& p : out) {
    p.T_world_base.translation() = scale * (T.linear() * p.T_world_base.translation()) + T.translation();
    p.T_world_base.linear() = T.linear() * p.T_world_base.linear();
  }
  return out;
}

TEST(Ate, IdenticalTrajectoriesHaveZeroErrorUnderEveryAlignment) {
  const auto gt = wigglyPath(200);
  for (const auto a : {Alignment::None, Alignment::SE3, Alignment::SE2, Alignment::Sim3}) {
    const auto ate = computeAte(pairsOf(gt, gt), a);
    EXPECT_EQ(ate.alignment.method, a);
    EXPECT_EQ(ate.count, 200u);
    EXPECT_NEAR(ate.rmse_m, 0.0, 1e-9) << toString(a);
    EXPECT_NEAR(ate.max_m, 0.0, 1e-9) << toString(a);
    EXPECT_NEAR(ate.alignment.scale, 1.0, 1e-12) << toString(a);
  }
}

TEST(Ate, ConstantOffsetVanishesAfterSe3AlignmentAndIsReportedExactlyWithout) {
  const auto gt = wigglyPath(150);
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation() = Eigen::Vector3d(3.0, -4.0, 12.0);  // ‖offset‖ = 13 m
  const auto est = transformed(gt, offset);

  const auto raw = computeAte(pairsOf(gt, est), Alignment::None);
  EXPECT_NEAR(raw.rmse_m, 13.0, 1e-9);
  EXPECT_NEAR(raw.mean_m, 13.0, 1e-9);
  EXPECT_NEAR(raw.median_m, 13.0, 1e-9);
  EXPECT_NEAR(raw.max_m, 13.0, 1e-9);
  EXPECT_TRUE(raw.alignment.T_gt_est.isApprox(Eigen::Isometry3d::Identity()));

  const auto aligned = computeAte(pairsOf(gt, est), Alignment::SE3);
  EXPECT_NEAR(aligned.rmse_m, 0.0, 1e-9);
  EXPECT_TRUE(aligned.alignment.T_gt_est.translation().isApprox(-offset.translation(), 1e-9));
}

TEST(Alignment, Se3RecoversAKnownRigidTransformAndSim3AlsoTheScale) {
  const auto gt = wigglyPath(300);
  Eigen::Isometry3d T_est_gt = Eigen::Isometry3d::Identity();
  T_est_gt.linear() =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  T_est_gt.translation() = Eigen::Vector3d(5, -1, 2);

  const auto rigid = computeAte(pairsOf(gt, transformed(gt, T_est_gt)), Alignment::SE3);
  EXPECT_NEAR(rigid.rmse_m, 0.0, 1e-9);
  EXPECT_TRUE(rigid.alignment.T_gt_est.isApprox(T_est_gt.inverse(), 1e-9));

  const auto scaled = computeAte(pairsOf(gt, transformed(gt, T_est_gt, 0.5)), Alignment::Sim3);
  EXPECT_NEAR(scaled.rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(scaled.alignment.scale, 2.0, 1e-9);
  // SE(3) alone cannot absorb a scale error.
  EXPECT_GT(computeAte(pairsOf(gt, transformed(gt, T_est_gt, 0.5)), Alignment::SE3).rmse_m, 1.0);
}

TEST(Alignment, Se2FitsYawAndXyOnlyAndMeasuresErrorsInThePlane) {
  const auto gt = wigglyPath(200);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(7, 8, 25);  // the 25 m height offset is outside SE(2)
  const auto ate = computeAte(pairsOf(gt, transformed(gt, T)), Alignment::SE2);
  EXPECT_NEAR(ate.rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(ate.alignment.T_gt_est.translation().z(), 0.0, 0.0);
  const Eigen::Matrix3d R = ate.alignment.T_gt_est.linear();
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), 1.1, 1e-9);
  EXPECT_EQ(R.row(2), Eigen::RowVector3d(0, 0, 1));
}

TEST(Alignment, NamesRoundTripAndUnknownNamesAreRejected) {
  for (const auto a : {Alignment::None, Alignment::SE3, Alignment::SE2, Alignment::Sim3})
    EXPECT_EQ(parseAlignment(toString(a)), a);
  EXPECT_EQ(parseAlignment("SE3"), Alignment::SE3);
  EXPECT_THROW(parseAlignment("umeyama"), std::invalid_argument);
}

TEST(Alignment, Sim3OnCoincidentPointsAndEmptyInputAreErrors) {
  const std::vector<Eigen::Vector3d> same(5, Eigen::Vector3d(1, 2, 3));
  EXPECT_THROW(alignPositions(same, same, Alignment::Sim3), std::invalid_argument);
  EXPECT_THROW(alignPositions({}, {}, Alignment::SE3), std::invalid_argument);
  EXPECT_THROW(computeAte({}, Alignment::None), std::invalid_argument);
}

TEST(Ate, StatisticsAreRmseMeanMedianAndMaxOfThePositionErrors) {
  // Errors 1, 2, 3, 6 m along x: rmse = sqrt(50/4), mean 3, median 2.5, max 6.
  std::vector<StampedPose> gt, est;
  const double errors_m[] = {1, 2, 3, 6};
  for (int i = 0; i < 4; ++i) {
    gt.push_back({i, pose(i, 0, 0)});
    est.push_back({i, pose(i + errors_m[i], 0, 0)});
  }
  const auto ate = computeAte(pairsOf(gt, est), Alignment::None);
  EXPECT_NEAR(ate.rmse_m, std::sqrt(50.0 / 4.0), 1e-12);
  EXPECT_NEAR(ate.mean_m, 3.0, 1e-12);
  EXPECT_NEAR(ate.median_m, 2.5, 1e-12);
  EXPECT_NEAR(ate.max_m, 6.0, 1e-12);
  EXPECT_EQ(ate.errors_m, std::vector<double>({1, 2, 3, 6}));
}

TEST(Association, NearestMatchesWithinToleranceAndCountsTheDropped) {
  const StampNs ms = 1'000'000;
  std::vector<StampedPose> gt, est;
  for (int i = 0; i < 10; ++i) gt.push_back({i * 100 * ms, pose(i, 0, 0)});
  est.push_back({3 * ms, pose(0, 0, 0)});              // 3 ms after gt 0: kept
  est.push_back({100 * ms - 10 * ms, pose(1, 0, 0)});  // exactly 10 ms before gt 1: kept (inclusive)
  est.push_back({250 * ms, pose(2, 0, 0)});            // 50 ms from gt 2 and 3: dropped
  est.push_back({999 * ms, pose(9, 0, 0)});            // 99 ms after the last gt: dropped
  est.push_back({-5 * ms, pose(0, 0, 0)});             // before gt 0, but gt 0 has a closer claimant
  const auto result = associate(gt, est);
  ASSERT_EQ(result.pairs.size(), 2u);
  EXPECT_EQ(result.dropped, 3u);
  EXPECT_EQ(result.pairs[0].stamp_ns, 3 * ms);
  EXPECT_EQ(result.pairs[0].T_world_base_gt.translation().x(), 0.0);
  EXPECT_EQ(result.pairs[1].stamp_ns, 90 * ms);
  EXPECT_EQ(result.pairs[1].T_world_base_gt.translation().x(), 1.0);
}

TEST(Association, NearestIsOneToOneAndOrderIndependent) {
  std::vector<StampedPose> gt = {{1000, pose(0, 0, 0)}, {2000, pose(1, 0, 0)}};
  std::vector<StampedPose> est = {{2003, pose(9, 0, 0)}, {1001, pose(0, 0, 0)}, {2001, pose(1, 0, 0)}};
  const auto result = associate(gt, est, {AssociationMethod::Nearest, 10, 0});
  ASSERT_EQ(result.pairs.size(), 2u);
  EXPECT_EQ(result.dropped, 1u);
  EXPECT_EQ(result.pairs[0].stamp_ns, 1001);
  EXPECT_EQ(result.pairs[1].stamp_ns, 2001);  // the closer of the two claimants of gt 2000
}

TEST(Association, InterpolationIsLinearInPositionAndSlerpInRotationWithinTheSpan) {
  std::vector<StampedPose> gt = {
      {0, pose(0, 0, 0, 0.0)}, {1'000'000'000, pose(10, 0, 2, 1.0)}, {5'000'000'000, pose(20, 0, 0, 1.0)}};
  std::vector<StampedPose> est = {{250'000'000, pose(0, 0, 0)},     // inside the first gap
                                  {1'000'000'000, pose(0, 0, 0)},   // exactly on a gt pose
                                  {3'000'000'000, pose(0, 0, 0)},   // inside a 4 s gap: dropped
                                  {6'000'000'000, pose(0, 0, 0)}};  // after the end: dropped
  AssociationOptions options;
  options.method = AssociationMethod::Interpolate;
  options.max_gap_ns = 2'000'000'000;
  const auto result = associate(gt, est, options);
  ASSERT_EQ(result.pairs.size(), 2u);
  EXPECT_EQ(result.dropped, 2u);
  EXPECT_TRUE(result.pairs[0].T_world_base_gt.translation().isApprox(Eigen::Vector3d(2.5, 0, 0.5)));
  EXPECT_TRUE(result.pairs[0].T_world_base_gt.linear().isApprox(pose(0, 0, 0, 0.25).linear(), 1e-12));
  EXPECT_TRUE(result.pairs[1].T_world_base_gt.isApprox(gt[1].T_world_base));
}

TEST(Association, ByIndexNeedsEqualCounts) {
  const auto a = wigglyPath(3);
  EXPECT_EQ(associateByIndex(a, a).pairs.size(), 3u);
  EXPECT_THROW(associateByIndex(a, wigglyPath(4)), std::invalid_argument);
}

}  // namespace
}  // namespace rslam::eval
