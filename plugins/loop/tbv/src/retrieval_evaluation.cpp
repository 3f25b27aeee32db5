#include "rslam/loop/retrieval_evaluation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace rslam::loop {

namespace {

struct Prediction {
  double score = 0.0;
  bool correct = false;
};

PrCurve prCurve(std::vector<Prediction> predictions, int positives) {
  PrCurve curve;
  std::sort(predictions.begin(), predictions.end(),
            [](const Prediction& a, const Prediction& b) { return a.score < b.score; });
  int tp = 0, fp = 0;
  double previous_recall = 0.0;
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    (predictions[i].correct ? tp : fp) += 1;
    // One point per distinct threshold: all predictions with an equal score enter together.
    if (i + 1 < predictions.size() && predictions[i + 1].score == predictions[i].score) continue;
    PrPoint p;
    p.threshold = predictions[i].score;
    p.true_positives = tp;
    p.false_positives = fp;
    p.precision = static_cast<double>(tp) / (tp + fp);
    p.recall = positives > 0 ? static_cast<double>(tp) / positives : 0.0;
    curve.average_precision += p.precision * (p.recall - previous_recall);
    previous_recall = p.recall;
    if (p.precision + p.recall > 0.0)
      curve.max_f1 = std::max(curve.max_f1, 2.0 * p.precision * p.recall / (p.precision + p.recall));
    curve.points.push_back(p);
  }
  return curve;
}

}  // namespace

EvalReport evaluateRetrieval(const std::vector<EvalQuery>& sequence, const EvalOptions& options) {
  if (options.k < 1) throw std::invalid_argument("evaluateRetrieval: k must be >= 1");
  std::unordered_map<std::int64_t, std::size_t> by_id;
  for (std::size_t i = 0; i < sequence.size(); ++i) by_id[sequence[i].keyframe_id] = i;
  const double radius_sq = options.loop_radius_m * options.loop_radius_m;

  EvalReport report;
  report.queries = static_cast<int>(sequence.size());
  std::vector<Prediction> by_sc, by_joint;
  for (std::size_t q = 0; q < sequence.size(); ++q) {
    const EvalQuery& query = sequence[q];
    bool has_loop = false;
    for (std::size_t e = 0; e < q && !has_loop; ++e)
      has_loop = query.distance_travelled_m - sequence[e].distance_travelled_m >= options.exclusion_distance_m &&
                 (sequence[e].gt_position_m - query.gt_position_m).squaredNorm() < radius_sq;
    if (has_loop) ++report.queries_with_loop;

    auto correct = [&](const LoopCandidate& c) {
      auto it = by_id.find(c.keyframe_id);
      if (it == by_id.end())
        throw std::invalid_argument("evaluateRetrieval: candidate keyframe " + std::to_string(c.keyframe_id) +
                                    " of query " + std::to_string(query.keyframe_id) + " is not in the sequence");
      return (sequence[it->second].gt_position_m - query.gt_position_m).squaredNorm() < radius_sq;
    };
    if (query.results.empty()) continue;
    if (has_loop) {
      if (correct(query.results.front())) ++report.correct_at_1;
      const std::size_t k = std::min(query.results.size(), static_cast<std::size_t>(options.k));
      for (std::size_t r = 0; r < k; ++r)
        if (correct(query.results[r])) {
          ++report.correct_at_k;
          break;
        }
    }
    const auto best_sc = std::min_element(query.results.begin(), query.results.end(),
                                          [](const auto& a, const auto& b) { return a.d_sc < b.d_sc; });
    const auto best_joint = std::min_element(query.results.begin(), query.results.end(),
                                             [](const auto& a, const auto& b) { return a.joint_cost < b.joint_cost; });
    // A match to a keyframe inside the exclusion is not a loop: only queries with one count.
    by_sc.push_back({best_sc->d_sc, has_loop && correct(*best_sc)});
    by_joint.push_back({best_joint->joint_cost, has_loop && correct(*best_joint)});
  }
  if (report.queries_with_loop > 0) {
    report.recall_at_1 = static_cast<double>(report.correct_at_1) / report.queries_with_loop;
    report.recall_at_k = static_cast<double>(report.correct_at_k) / report.queries_with_loop;
  }
  report.pr_d_sc = prCurve(std::move(by_sc), report.queries_with_loop);
  report.pr_joint = prCurve(std::move(by_joint), report.queries_with_loop);
  return report;
}

}  // namespace rslam::loop
