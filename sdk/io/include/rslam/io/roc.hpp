// Classifier quality of scored binary decisions, as the loop-closure papers report it: ROC with
// AUROC (trapezoid rule, and the Mann–Whitney statistic that equals it), precision–recall with
// average precision, and precision/recall at one operating threshold. Plain std types in and out.
//
// Scores are "higher = more likely positive"; a candidate is accepted at threshold y when
// score ≥ y. Equal scores form one threshold step (ties are never split).
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

namespace rslam::io {

struct RocPoint {
  double threshold = 0.0;  // +inf for the first point (nothing accepted)
  double false_positive_rate = 0.0;
  double true_positive_rate = 0.0;
};

struct RocCurve {
  // From (0, 0) at threshold +inf to (1, 1) at the lowest score, one point per distinct score.
  std::vector<RocPoint> points;
  double auroc = 0.0;  // trapezoid rule over points; NaN (and no points) without both classes
  std::size_t positives = 0;
  std::size_t negatives = 0;
};

// Throws std::invalid_argument when the sizes differ or a score is NaN.
RocCurve computeRoc(const std::vector<double>& scores, const std::vector<bool>& is_positive);
// The Mann–Whitney U statistic / (P·N) with mid-ranks for ties: equal to the trapezoid AUROC.
// NaN without both classes.
double aurocMannWhitney(const std::vector<double>& scores, const std::vector<bool>& is_positive);

struct PrPoint {
  double threshold = 0.0;
  double precision = 0.0;  // TP / (TP + FP)
  double recall = 0.0;     // TP / P
};

struct PrCurve {
  std::vector<PrPoint> points;  // one per distinct score, decreasing threshold
  // AP = Σ_k (R_k − R_{k−1}) · P_k over the points, R_0 = 0 (the step-wise sum, no
  // interpolation, as scikit-learn's average_precision_score). NaN without positives.
  double average_precision = 0.0;
  std::size_t positives = 0;
};

PrCurve computePrecisionRecall(const std::vector<double>& scores, const std::vector<bool>& is_positive);

struct PrecisionRecallAt {
  double threshold = 0.0;
  std::size_t true_positives = 0;   // accepted, positive
  std::size_t false_positives = 0;  // accepted, negative
  std::size_t false_negatives = 0;  // positives (or loop opportunities) not accepted
  std::size_t true_negatives = 0;   // rejected, negative
  double precision = 0.0;           // NaN when nothing is accepted
  double recall = 0.0;              // NaN when there is nothing to find
};

// Precision and recall at the operating threshold y_th.
// Without loop_opportunities, every positive candidate is one opportunity: FN = positives
// rejected. For loop closure pass the number of ground-truth loop opportunities instead: the
// query keyframes that have at least one earlier keyframe satisfying the ground-truth loop rule
// (outside the caller's exclusion window). With one candidate per query keyframe, an accepted
// true candidate covers exactly one opportunity, so FN = opportunities − TP (never below 0).
PrecisionRecallAt precisionRecallAt(const std::vector<double>& scores, const std::vector<bool>& is_positive,
                                    double threshold, std::optional<std::size_t> loop_opportunities = std::nullopt);

}  // namespace rslam::io
