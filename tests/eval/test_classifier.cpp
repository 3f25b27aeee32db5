// ROC / AUROC, precision–recall / average precision (rslam_io), and loop outcome classes (rslam_eval).
#include <gtest/gtest.h>
#include <rslam/eval/metrics.hpp>
#include <rslam/io/roc.hpp>

#include <cmath>
#include <random>

namespace rslam::io {
namespace {

TEST(Roc, AurocOfAKnownRankingIsTheFractionOfCorrectlyOrderedPairs) {
  // Positives at 0.9 and 0.7, negatives at 0.8 and 0.6: 3 of the 4 (pos, neg) pairs are ordered.
  const auto roc = computeRoc({0.9, 0.8, 0.7, 0.6}, {true, false, true, false});
  EXPECT_DOUBLE_EQ(roc.auroc, 0.75);
  EXPECT_EQ(roc.positives, 2u);
  EXPECT_EQ(roc.negatives, 2u);
  ASSERT_EQ(roc.points.size(), 5u);
  EXPECT_TRUE(std::isinf(roc.points.front().threshold));
  EXPECT_EQ(roc.points.front().false_positive_rate, 0.0);
  EXPECT_EQ(roc.points.front().true_positive_rate, 0.0);
  EXPECT_EQ(roc.points[1].threshold, 0.9);
  EXPECT_EQ(roc.points[1].true_positive_rate, 0.5);
  EXPECT_EQ(roc.points.back().false_positive_rate, 1.0);
  EXPECT_EQ(roc.points.back().true_positive_rate, 1.0);
}

TEST(Roc, PerfectAndReversedRankingsGiveOneAndZero) {
  EXPECT_DOUBLE_EQ(computeRoc({3, 2, 1}, {true, true, false}).auroc, 1.0);
  EXPECT_DOUBLE_EQ(computeRoc({3, 2, 1}, {false, true, true}).auroc, 0.0);
}

TEST(Roc, TiedScoresMoveTogetherAndCountHalf) {
  // One positive and one negative with the same score: a single diagonal step, AUROC 0.5.
  const auto roc = computeRoc({0.5, 0.5}, {true, false});
  ASSERT_EQ(roc.points.size(), 2u);
  EXPECT_DOUBLE_EQ(roc.auroc, 0.5);
  // The positive ties one negative (½) and beats the other (1): 1.5 of 2 pairs.
  EXPECT_DOUBLE_EQ(computeRoc({0.9, 0.9, 0.1}, {true, false, false}).auroc, 0.75);
}

TEST(Roc, AurocIsUndefinedWithoutBothClasses) {
  EXPECT_TRUE(std::isnan(computeRoc({0.1, 0.2}, {true, true}).auroc));
  EXPECT_TRUE(std::isnan(aurocMannWhitney({0.1, 0.2}, {false, false})));
  EXPECT_TRUE(computeRoc({}, {}).points.empty());
}

TEST(Roc, BadInputIsRejected) {
  EXPECT_THROW(computeRoc({0.1, 0.2}, {true}), std::invalid_argument);
  EXPECT_THROW(computeRoc({0.1, std::nan("")}, {true, false}), std::invalid_argument);
}

TEST(Roc, TrapezoidAurocEqualsTheMannWhitneyStatisticOnRandomData) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 20 + trial * 7;
    std::vector<double> scores;
    std::vector<bool> labels;
    for (int i = 0; i < n; ++i) {
      const bool positive = uniform(rng) < 0.4;
      // Rounded to 0.05 so that ties across classes are common; positives score a bit higher.
      scores.push_back(std::round((uniform(rng) + (positive ? 0.3 : 0.0)) * 20.0) / 20.0);
      labels.push_back(positive);
    }
    // Brute force over all (positive, negative) pairs: 1 if ordered, ½ if tied.
    double wins = 0.0, pairs = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (labels[static_cast<std::size_t>(i)] && !labels[static_cast<std::size_t>(j)]) {
          pairs += 1.0;
          const double a = scores[static_cast<std::size_t>(i)], b = scores[static_cast<std::size_t>(j)];
          wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
        }
    if (pairs == 0.0) continue;
    const double trapezoid = computeRoc(scores, labels).auroc;
    EXPECT_NEAR(trapezoid, aurocMannWhitney(scores, labels), 1e-12) << "trial " << trial;
    EXPECT_NEAR(trapezoid, wins / pairs, 1e-12) << "trial " << trial;
  }
}

TEST(PrecisionRecall, CurveAndAveragePrecisionOnAHandCase) {
  // Ranked: T F T F T. Precision/recall after each: 1/1 1/3, 1/2 1/3, 2/3 2/3, 2/4 2/3, 3/5 1.
  // AP = Σ ΔR·P = 1/3·1 + 1/3·2/3 + 1/3·3/5 = 34/45.
  const auto pr = computePrecisionRecall({0.9, 0.8, 0.7, 0.6, 0.5}, {true, false, true, false, true});
  ASSERT_EQ(pr.points.size(), 5u);
  EXPECT_EQ(pr.positives, 3u);
  const double precision[] = {1.0, 0.5, 2.0 / 3.0, 0.5, 0.6};
  const double recall[] = {1.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 1.0};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(pr.points[k].precision, precision[k]) << k;
    EXPECT_DOUBLE_EQ(pr.points[k].recall, recall[k]) << k;
  }
  EXPECT_NEAR(pr.average_precision, 34.0 / 45.0, 1e-15);
}

TEST(PrecisionRecall, TiesFormOneStepAndNoPositivesLeavesApUndefined) {
  const auto pr = computePrecisionRecall({0.5, 0.5, 0.1}, {true, false, true});
  ASSERT_EQ(pr.points.size(), 2u);
  EXPECT_DOUBLE_EQ(pr.points[0].precision, 0.5);
  EXPECT_DOUBLE_EQ(pr.points[0].recall, 0.5);
  EXPECT_DOUBLE_EQ(pr.average_precision, 0.5 * 0.5 + 0.5 * (2.0 / 3.0));
  EXPECT_TRUE(std::isnan(computePrecisionRecall({0.5}, {false}).average_precision));
}

TEST(PrecisionRecall, AtAThresholdAcceptsScoresAtOrAboveIt) {
  const std::vector<double> scores = {0.9, 0.8, 0.7, 0.6, 0.5};
  const std::vector<bool> labels = {true, false, true, false, true};
  const auto at = precisionRecallAt(scores, labels, 0.7);
  EXPECT_EQ(at.true_positives, 2u);
  EXPECT_EQ(at.false_positives, 1u);
  EXPECT_EQ(at.false_negatives, 1u);
  EXPECT_EQ(at.true_negatives, 1u);
  EXPECT_DOUBLE_EQ(at.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(at.recall, 2.0 / 3.0);

  // Recall over ground-truth loop opportunities: 2 found of 8 opportunities.
  const auto loops = precisionRecallAt(scores, labels, 0.7, std::size_t{8});
  EXPECT_EQ(loops.false_negatives, 6u);
  EXPECT_DOUBLE_EQ(loops.recall, 0.25);

  EXPECT_TRUE(std::isnan(precisionRecallAt(scores, labels, 0.95).precision));  // nothing accepted
}

}  // namespace
}  // namespace rslam::io

namespace rslam::eval {
namespace {

TEST(LoopOutcome, ClassesFollowTruthAndDecision) {
  EXPECT_EQ(classifyLoop(false, true), LoopOutcome::DangerousFailure);
  EXPECT_EQ(classifyLoop(false, false), LoopOutcome::SafeFailureFalseRejected);
  EXPECT_EQ(classifyLoop(true, false), LoopOutcome::SafeFailureTrueRejected);
  EXPECT_EQ(classifyLoop(true, true), LoopOutcome::Success);
  EXPECT_EQ(toString(LoopOutcome::DangerousFailure), "dangerous_failure");
  EXPECT_EQ(toString(LoopOutcome::Success), "success");
}

TEST(LoopOutcome, CountsAddUpPerClass) {
  const auto counts =
      countLoopOutcomes({true, true, false, false, false, true}, {true, false, true, false, true, true});
  EXPECT_EQ(counts.success, 2u);
  EXPECT_EQ(counts.safe_failure_true_rejected, 1u);
  EXPECT_EQ(counts.dangerous_failure, 2u);
  EXPECT_EQ(counts.safe_failure_false_rejected, 1u);
  EXPECT_EQ(counts.total(), 6u);
  EXPECT_EQ(counts.count(LoopOutcome::DangerousFailure), 2u);
  EXPECT_THROW(countLoopOutcomes({true}, {}), std::invalid_argument);
}

TEST(LoopGroundTruth, DistanceRuleAcceptsPosesWithinSixMetres) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  b.translation() = Eigen::Vector3d(3, 4, 0);  // 5 m
  EXPECT_TRUE(isTrueLoopByDistance(a, b));
  b.translation() = Eigen::Vector3d(6, 0, 0);  // exactly 6 m: inclusive
  EXPECT_TRUE(isTrueLoopByDistance(a, b));
  b.translation() = Eigen::Vector3d(6, 0.1, 0);
  EXPECT_FALSE(isTrueLoopByDistance(a, b));
  EXPECT_TRUE(isTrueLoopByDistance(a, b, 10.0));
}

TEST(LoopGroundTruth, OverlapIsTheFractionOfQueryPointsNearTheMatchCloud) {
  const std::vector<Eigen::Vector3d> match = {{0, 0, 0}, {10, 0, 0}, {-3.2, 7.9, 1}};
  const std::vector<Eigen::Vector3d> query = {{0.4, 0.4, 0.4},   // 0.69 m from (0,0,0): within 0.75 m
                                              {10.5, 0.5, 0.0},  // 0.71 m from (10,0,0), across a cell boundary
                                              {-3.0, 8.4, 1.2},  // 0.57 m from the third
                                              {5, 5, 5}};        // far from everything
  EXPECT_DOUBLE_EQ(overlapFraction(query, match, 0.75), 0.75);
  EXPECT_DOUBLE_EQ(overlapFraction(query, match, 0.6), 0.25);
  EXPECT_DOUBLE_EQ(overlapFraction({}, match, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(overlapFraction(query, {}, 1.0), 0.0);
  EXPECT_THROW(overlapFraction(query, match, 0.0), std::invalid_argument);
}

TEST(LoopGroundTruth, OverlapMatchesABruteForceCountOnRandomClouds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  std::vector<Eigen::Vector3d> a(400), b(300);
  for (auto& p : a) p = Eigen::Vector3d(coordinate(rng), coordinate(rng), 0.1 * coordinate(rng));
  for (auto& p : b) p = Eigen::Vector3d(coordinate(rng), coordinate(rng), 0.1 * coordinate(rng));
  for (const double radius_m : {0.5, 1.3, 4.0}) {
    std::size_t covered = 0;
    for (const auto& p : a) {
      bool near = false;
      for (const auto& q : b) near = near || (p - q).norm() <= radius_m;
      covered += near ? 1 : 0;
    }
    EXPECT_DOUBLE_EQ(overlapFraction(a, b, radius_m), static_cast<double>(covered) / 400.0) << radius_m;
  }
}

}  // namespace
}  // namespace rslam::eval
