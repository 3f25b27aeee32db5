#include "rslam/io/roc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace rslam::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void checkInputs(const char* what, const std::vector<double>& scores, const std::vector<bool>& is_positive) {
  if (scores.size() != is_positive.size())
    throw std::invalid_argument(std::string(what) + ": expected one label per score (" + std::to_string(scores.size()) +
                                " scores), found " + std::to_string(is_positive.size()) + " labels");
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (std::isnan(scores[i]))
      throw std::invalid_argument(std::string(what) + ": expected numeric scores, found NaN at index " +
                                  std::to_string(i));
}

std::vector<std::size_t> indicesByDecreasingScore(const std::vector<double>& scores) {
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  return order;
}

// Walks the thresholds from high to low; calls step(threshold, tp, fp) once per distinct score,
// after every candidate with that score has been accepted (ties move together).
template <typename Step>
void sweepThresholds(const std::vector<double>& scores, const std::vector<bool>& is_positive, Step step) {
  const auto order = indicesByDecreasingScore(scores);
  std::size_t tp = 0, fp = 0;
  for (std::size_t i = 0; i < order.size();) {
    const double threshold = scores[order[i]];
    for (; i < order.size() && scores[order[i]] == threshold; ++i) (is_positive[order[i]] ? tp : fp) += 1;
    step(threshold, tp, fp);
  }
}

std::size_t countPositives(const std::vector<bool>& is_positive) {
  return static_cast<std::size_t>(std::count(is_positive.begin(), is_positive.end(), true));
}

}  // namespace

RocCurve computeRoc(const std::vector<double>& scores, const std::vector<bool>& is_positive) {
  checkInputs("ROC", scores, is_positive);
  RocCurve curve;
  curve.positives = countPositives(is_positive);
  curve.negatives = scores.size() - curve.positives;
  if (curve.positives == 0 || curve.negatives == 0) {
    curve.auroc = kNaN;  // a rate over an empty class is undefined
    return curve;
  }
  const double p = static_cast<double>(curve.positives);
  const double n = static_cast<double>(curve.negatives);
  curve.points.push_back({std::numeric_limits<double>::infinity(), 0.0, 0.0});
  sweepThresholds(scores, is_positive, [&](double threshold, std::size_t tp, std::size_t fp) {
    curve.points.push_back({threshold, static_cast<double>(fp) / n, static_cast<double>(tp) / p});
  });
  curve.auroc = 0.0;
  for (std::size_t k = 1; k < curve.points.size(); ++k) {
    const auto& a = curve.points[k - 1];
    const auto& b = curve.points[k];
    curve.auroc +=
        (b.false_positive_rate - a.false_positive_rate) * 0.5 * (a.true_positive_rate + b.true_positive_rate);
  }
  return curve;
}

double aurocMannWhitney(const std::vector<double>& scores, const std::vector<bool>& is_positive) {
  checkInputs("Mann-Whitney AUROC", scores, is_positive);
  const std::size_t positives = countPositives(is_positive);
  const std::size_t negatives = scores.size() - positives;
  if (positives == 0 || negatives == 0) return kNaN;
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
  // Ranks 1..N in increasing score; a run of equal scores shares the mean of its ranks.
  double positive_rank_sum = 0.0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && scores[order[j]] == scores[order[i]]) ++j;
    const double mid_rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (is_positive[order[k]]) positive_rank_sum += mid_rank;
    i = j;
  }
  const double p = static_cast<double>(positives);
  const double u = positive_rank_sum - p * (p + 1.0) / 2.0;
  return u / (p * static_cast<double>(negatives));
}

PrCurve computePrecisionRecall(const std::vector<double>& scores, const std::vector<bool>& is_positive) {
  checkInputs("precision-recall", scores, is_positive);
  PrCurve curve;
  curve.positives = countPositives(is_positive);
  if (curve.positives == 0) {
    curve.average_precision = kNaN;  // recall is undefined with nothing to find
    return curve;
  }
  const double p = static_cast<double>(curve.positives);
  double previous_recall = 0.0;
  curve.average_precision = 0.0;
  sweepThresholds(scores, is_positive, [&](double threshold, std::size_t tp, std::size_t fp) {
    const double precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
    const double recall = static_cast<double>(tp) / p;
    curve.points.push_back({threshold, precision, recall});
    curve.average_precision += (recall - previous_recall) * precision;
    previous_recall = recall;
  });
  return curve;
}

PrecisionRecallAt precisionRecallAt(const std::vector<double>& scores, const std::vector<bool>& is_positive,
                                    double threshold, std::optional<std::size_t> loop_opportunities) {
  checkInputs("precision/recall at threshold", scores, is_positive);
  PrecisionRecallAt r;
  r.threshold = threshold;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const bool accepted = scores[i] >= threshold;
    if (accepted)
      (is_positive[i] ? r.true_positives : r.false_positives) += 1;
    else
      (is_positive[i] ? r.false_negatives : r.true_negatives) += 1;
  }
  if (loop_opportunities)
    r.false_negatives = *loop_opportunities > r.true_positives ? *loop_opportunities - r.true_positives : 0;
  const std::size_t accepted = r.true_positives + r.false_positives;
  const std::size_t to_find = r.true_positives + r.false_negatives;
  r.precision = accepted > 0 ? static_cast<double>(r.true_positives) / static_cast<double>(accepted) : kNaN;
  r.recall = to_find > 0 ? static_cast<double>(r.true_positives) / static_cast<double>(to_find) : kNaN;
  return r;
}

}  // namespace rslam::io
