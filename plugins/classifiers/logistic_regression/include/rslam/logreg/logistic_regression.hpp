// Binary logistic regression for introspection (alignment and loop verification):
// p = sigmoid(z), z = b + βᵀx. Trained by IRLS (Newton) on standardised features with class
// balancing and an L2 penalty, saved as a self-describing YAML model file.
#pragma once
#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace rslam::logreg {

struct TrainingOptions {
  // L2 penalty on the standardised coefficients (not the intercept). The objective is the
  // weighted mean log-loss, so l2 does not depend on the sample count:
  //   J(θ) = (1/n) Σ w_i [softplus(z_i) − y_i z_i] + (l2/2) ‖β_std‖².
  // Any l2 > 0 keeps the optimum finite on perfectly separable data.
  double l2 = 1e-3;
  int max_iterations = 100;
  // Converged when the largest Newton step component (standardised units) is below this.
  double tolerance = 1e-10;
  // Weights w_i = n / (2 n_class(i)) so both classes weigh the same in total (TBV: 1 aligned per
  // 12 perturbed samples). Shifts the intercept by ln(n_neg/n_pos) relative to unweighted fitting.
  bool balance_classes = true;
};

struct TrainingReport {
  int iterations = 0;
  bool converged = false;
  double objective = 0.0;  // J at the solution
};

// Where a model came from; written under `training:` in the model file.
struct TrainingInfo {
  std::string origin;  // free text: command, config, data set
  std::size_t samples = 0;
  std::size_t positives = 0;
  std::size_t negatives = 0;
  std::string date_utc;  // ISO 8601, set when training
  // training.data: what the samples were made from (the data node's source, world, sensor profile,
  // detection model, seeds; `rslam train` records it) as a YAML flow map. Kept as text so the
  // model carries whatever keys the trainer recorded; empty: not recorded (files before 2026-12-24).
  std::string data;
};

class LogisticRegressionModel {
 public:
  LogisticRegressionModel() = default;

  // Builds a model directly from original-unit coefficients (e.g. published ones): mean 0, std 1,
  // so the standardised and the original form coincide.
  static LogisticRegressionModel fromCoefficients(std::vector<std::string> feature_names,
                                                  const std::vector<double>& coefficients, double intercept);

  // X: one row per sample, columns in feature_names order; labels 0 or 1. Throws
  // std::invalid_argument on inconsistent sizes, non-finite values, labels other than 0/1, or a
  // single class.
  static LogisticRegressionModel train(std::vector<std::string> feature_names,
                                       const std::vector<std::vector<double>>& X, const std::vector<int>& labels,
                                       const TrainingOptions& options = {}, TrainingReport* report = nullptr);

  bool trained() const { return !feature_names_.empty(); }
  const std::vector<std::string>& featureNames() const { return feature_names_; }

  // Linear score z and p = sigmoid(z) (computed without overflow). Throws std::logic_error when
  // untrained and std::invalid_argument on a wrong length or a non-finite feature.
  double score(const std::vector<double>& x) const;
  double probability(const std::vector<double>& x) const;

  // Scoring uses the standardised form: z = b_std + Σ β_std,j (x_j − mean_j) / std_j.
  // The original-unit form (z = b + Σ β_j x_j, β_j = β_std,j / std_j) is derived from it and is
  // what one reads and compares with published coefficients.
  Eigen::VectorXd coefficients() const;
  double intercept() const;
  const Eigen::VectorXd& standardizedCoefficients() const { return beta_std_; }
  double standardizedIntercept() const { return intercept_std_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& stddev() const { return std_; }
  const TrainingInfo& trainingInfo() const { return info_; }
  void setOrigin(const std::string& origin) { info_.origin = origin; }
  // A YAML map (flow or block) for training.data; throws std::invalid_argument when it is not one.
  void setData(const std::string& data_yaml);

  // YAML model file (see docs in the source); doubles with 17 significant digits, so a saved
  // model loads back bit-identical.
  std::string toYaml() const;
  void save(const std::string& path) const;
  static LogisticRegressionModel fromYaml(const std::string& text, const std::string& what = "model");
  static LogisticRegressionModel load(const std::string& path);
  // As load(), but refuses (std::runtime_error naming both lists) a model whose features are not
  // exactly expected_features, in order.
  static LogisticRegressionModel load(const std::string& path, const std::vector<std::string>& expected_features);

 private:
  std::vector<std::string> feature_names_;
  Eigen::VectorXd mean_;
  Eigen::VectorXd std_;
  Eigen::VectorXd beta_std_;
  double intercept_std_ = 0.0;
  TrainingInfo info_;
};

// "[a, b, c]" for messages.
std::string formatNames(const std::vector<std::string>& names);

double sigmoid(double z);

}  // namespace rslam::logreg
