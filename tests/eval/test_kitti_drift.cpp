// KITTI relative drift: segment selection, the t_rel / r_rel formulas, SE(2) mode, and the
// "too short" case. Paths are laid out at 1 m per frame so every number can be counted by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rslam/eval/metrics.hpp>

#include "eval_test_support.hpp"

namespace rslam::eval {
namespace {

using test::pose;
using ::testing::HasSubstr;

constexpr double kRadToDeg = 180.0 / EIGEN_PI;

// Ground truth: frames 0..frames-1 along x, 1 m apart, no rotation. The estimate is
// est_at(i) for frame i.
template <typename EstAt>
std::vector<PosePair> straightRun(int frames, EstAt est_at) {
  std::vector<PosePair> pairs;
  for (int i = 0; i < frames; ++i) pairs.push_back({i, pose(i, 0, 0), est_at(i)});
  return pairs;
}

// Hand count for a 1000 m run (frames 0..1000): a segment of length L from frame f ends at
// l = f + L + 1 (dist[f + L] equals dist[f] + L, which is not "greater"), so it fits when
// f ≤ 999 − L; with f = 0, 10, 20, … that is floor((999 − L) / 10) + 1 segments.
std::size_t handCount(int length_m) { return static_cast<std::size_t>((999 - length_m) / 10 + 1); }

TEST(KittiDrift, SegmentCountOnA1kmPathMatchesAHandCount) {
  const auto pairs = straightRun(1001, [](int i) { return pose(i, 0, 0); });
  const auto drift = computeKittiDrift(pairs);
  ASSERT_EQ(drift.per_length.size(), 8u);
  std::size_t total = 0;
  for (int k = 0; k < 8; ++k) {
    const int length_m = 100 * (k + 1);
    EXPECT_EQ(drift.per_length[static_cast<std::size_t>(k)].length_m, length_m);
    EXPECT_EQ(drift.per_length[static_cast<std::size_t>(k)].segments, handCount(length_m)) << length_m;
    total += handCount(length_m);
  }
  EXPECT_EQ(total, 90u + 80 + 70 + 60 + 50 + 40 + 30 + 20);
  EXPECT_EQ(drift.segment_count, total);
  EXPECT_DOUBLE_EQ(drift.path_length_m, 1000.0);
}

TEST(KittiDrift, IdenticalTrajectoriesHaveZeroDrift) {
  const auto pairs = straightRun(1001, [](int i) { return pose(i, 0, 0); });
  const auto drift = computeKittiDrift(pairs);
  ASSERT_TRUE(drift.available());
  EXPECT_NEAR(*drift.t_rel_percent, 0.0, 1e-12);
  EXPECT_NEAR(*drift.r_rel_deg_per_100m, 0.0, 1e-12);
}

TEST(KittiDrift, StraightPathWithAHeadingErrorGivesTheHandComputedTranslationDrift) {
  // The estimate travels at the right speed but θ off the true heading (orientation kept), so a
  // segment of d frames ends d·(cos θ, sin θ) instead of (d, 0): ‖t_E‖ = 2 d sin(θ/2), no
  // rotation error. With d = L + 1 and the nominal length L as divisor:
  const double theta_rad = 0.02;
  const auto pairs =
      straightRun(1001, [&](int i) { return pose(i * std::cos(theta_rad), i * std::sin(theta_rad), 0); });
  const auto drift = computeKittiDrift(pairs);
  double sum = 0.0;
  for (int length_m = 100; length_m <= 800; length_m += 100) {
    const double per_segment = 2.0 * std::sin(theta_rad / 2.0) * (length_m + 1.0) / length_m;
    sum += static_cast<double>(handCount(length_m)) * per_segment;
    const auto& stats = drift.per_length[static_cast<std::size_t>(length_m / 100 - 1)];
    ASSERT_TRUE(stats.t_rel_percent.has_value());
    EXPECT_NEAR(*stats.t_rel_percent, 100.0 * per_segment, 1e-9) << length_m;
  }
  ASSERT_TRUE(drift.available());
  EXPECT_NEAR(*drift.t_rel_percent, 100.0 * sum / 440.0, 1e-9);  // pooled, not a mean of means
  EXPECT_NEAR(*drift.r_rel_deg_per_100m, 0.0, 1e-9);
  EXPECT_NEAR(*drift.t_rel_percent, 2.0, 0.05);  // ≈ θ × 100 %, as intuition says
}

TEST(KittiDrift, ConstantYawRateErrorGivesTheHandComputedRotationDrift) {
  // The estimate's yaw grows by ω per frame: the rotation error of a d-frame segment is ω·d.
  const double omega_rad = 0.001;
  const auto pairs = straightRun(1001, [&](int i) { return pose(i, 0, 0, omega_rad * i); });
  const auto drift = computeKittiDrift(pairs);
  double sum = 0.0;
  for (int length_m = 100; length_m <= 800; length_m += 100)
    sum += static_cast<double>(handCount(length_m)) * omega_rad * (length_m + 1.0) / length_m;
  ASSERT_TRUE(drift.available());
  EXPECT_NEAR(*drift.r_rel_deg_per_100m, sum / 440.0 * kRadToDeg * 100.0, 1e-9);
}

TEST(KittiDrift, PathShorterThan100mReportsNoDriftRatherThanZero) {
  for (const int frames : {0, 1, 51, 101}) {  // 101 frames = exactly 100 m: no frame goes beyond it
    const auto drift = computeKittiDrift(straightRun(frames, [](int i) { return pose(i, 1, 0); }));
    EXPECT_FALSE(drift.available()) << frames;
    EXPECT_EQ(drift.segment_count, 0u);
    EXPECT_FALSE(drift.t_rel_percent.has_value());
    EXPECT_FALSE(drift.r_rel_deg_per_100m.has_value());
    EXPECT_THAT(drift.summary(), HasSubstr("too short (<100 m"));
    EXPECT_THAT(drift.summary(), HasSubstr("no KITTI drift"));
  }
  EXPECT_TRUE(computeKittiDrift(straightRun(102, [](int i) { return pose(i, 0, 0); })).available());
}

TEST(KittiDrift, Se2ModeIgnoresHeightAndTilt) {
  // Ground truth climbs and rolls; the planar estimate is right in x, y and yaw.
  std::vector<PosePair> pairs;
  for (int i = 0; i <= 400; ++i)
    pairs.push_back({i, pose(i, 0, 5.0 * std::sin(0.05 * i), 0.0, 0.1 * std::sin(0.1 * i)), pose(i, 0, 0)});
  DriftOptions planar;
  planar.planar = true;
  const auto se2 = computeKittiDrift(pairs, planar);
  const auto se3 = computeKittiDrift(pairs);
  ASSERT_TRUE(se2.available());
  ASSERT_TRUE(se3.available());
  EXPECT_TRUE(se2.planar);
  EXPECT_NEAR(*se2.t_rel_percent, 0.0, 1e-9);
  EXPECT_NEAR(*se2.r_rel_deg_per_100m, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(se2.path_length_m, 400.0);  // measured in the plane
  EXPECT_GT(*se3.r_rel_deg_per_100m, 0.1);
  EXPECT_GT(se3.path_length_m, 400.0);
}

TEST(KittiDrift, StepAndLengthsAreOptionsAndInvalidOnesAreRejected) {
  const auto pairs = straightRun(1001, [](int i) { return pose(i, 0, 0); });
  DriftOptions every_frame;
  every_frame.step_frames = 1;
  every_frame.segment_lengths_m = {100};
  EXPECT_EQ(computeKittiDrift(pairs, every_frame).segment_count, 899u + 1);  // f = 0..899

  DriftOptions bad = every_frame;
  bad.step_frames = 0;
  EXPECT_THROW(computeKittiDrift(pairs, bad), std::invalid_argument);
  bad = every_frame;
  bad.segment_lengths_m = {};
  EXPECT_THROW(computeKittiDrift(pairs, bad), std::invalid_argument);
  bad.segment_lengths_m = {-5};
  EXPECT_THROW(computeKittiDrift(pairs, bad), std::invalid_argument);
}

}  // namespace
}  // namespace rslam::eval
