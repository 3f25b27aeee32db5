#include "rslam/logreg/logistic_regression_classifier.hpp"

#include <stdexcept>

namespace rslam::logreg {

ParamSchema LogisticRegressionClassifier::schema() {
  const TrainingOptions d;
  ParamSchema s;
  s.add("model", "", "path",
        "Trained model file (YAML, relative to the config file). Empty: untrained until train() is called.");
  s.add("features", std::vector<std::string>{"C_f", "C_o", "C_a"}, "",
        "Expected feature names in order, e.g. [C_f, C_o, C_a], [H_j, H_s, H_o, C_f, C_o, C_a] or "
        "[d_odom, d_sc, d_align]; a model file with other features is refused.");
  s.add("l2", d.l2, "", "L2 penalty on the standardised coefficients (not the intercept); keeps separable data finite.")
      .range(0.0, 1e6);
  s.add("max_iterations", d.max_iterations, "", "Newton (IRLS) iterations at most.").range(1, 100000);
  s.add("tolerance", d.tolerance, "", "Training stops when the largest Newton step (standardised units) is below this.")
      .range(0.0, 1.0);
  s.add("balance_classes", d.balance_classes, "",
        "Weight samples by n/(2 n_class) so both classes count equally (1 aligned per 12 perturbed samples).");
  return s;
}

void LogisticRegressionClassifier::configure(const Params& p, Context& context) {
  context_ = &context;
  features_ = p.get<std::vector<std::string>>("features");
  if (features_.empty()) throw std::invalid_argument("classifier.logistic_regression: 'features' must not be empty");
  options_.l2 = p.getDouble("l2");
  options_.max_iterations = p.getInt("max_iterations");
  options_.tolerance = p.getDouble("tolerance");
  options_.balance_classes = p.getBool("balance_classes");
  model_ = LogisticRegressionModel();
  const std::string model = p.getString("model");
  if (!model.empty()) model_ = LogisticRegressionModel::load(context.resolvePath(model), features_);
}

const LogisticRegressionModel& LogisticRegressionClassifier::requireModel() const {
  if (!model_.trained())
    throw std::logic_error(
        "classifier.logistic_regression: untrained: set the 'model' parameter to a trained model "
        "file or call train() first");
  return model_;
}

double LogisticRegressionClassifier::score(const std::vector<double>& x) const { return requireModel().score(x); }

double LogisticRegressionClassifier::probability(const std::vector<double>& x) const {
  return requireModel().probability(x);
}

void LogisticRegressionClassifier::train(const std::vector<std::vector<double>>& X, const std::vector<int>& labels) {
  if (features_.empty())
    throw std::logic_error("classifier.logistic_regression: configure() must run before train() (no feature names)");
  model_ = LogisticRegressionModel::train(features_, X, labels, options_, &report_);
  if (!report_.converged && context_)
    context_->log(LogLevel::Warn, "classifier.logistic_regression: training did not converge in " +
                                      std::to_string(report_.iterations) + " iterations");
}

void LogisticRegressionClassifier::save(const std::string& path, const std::string& provenance) const {
  LogisticRegressionModel copy = requireModel();
  if (!provenance.empty()) copy.setOrigin(provenance);
  copy.save(path);
}

}  // namespace rslam::logreg
