#include "rslam/logreg/logistic_regression_classifier.hpp"

#include <rslam/param_binding.hpp>
#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace rslam::logreg {

namespace {

// Every parameter, bound once: the defaults are these initial values.
struct Options {
  std::string model;
  std::vector<std::string> features{"C_f", "C_o", "C_a"};
  TrainingOptions training;
};

const ParamBinding<Options>& binding() {
  static const ParamBinding<Options> bound = [] {
    ParamBinding<Options> b;
    b.add(
        "model", [](auto& o) -> auto& { return o.model; }, "path",
        "Trained model file (YAML, relative to the config file). Empty: untrained until train() is called.");
    b.add(
        "features", [](auto& o) -> auto& { return o.features; }, "",
        "Expected feature names in order, e.g. [C_f, C_o, C_a], [H_j, H_s, H_o, C_f, C_o, C_a] or "
        "[d_odom, d_sc, d_align]; a model file with other features is refused.");
    b.add(
         "l2", [](auto& o) -> auto& { return o.training.l2; }, "",
         "L2 penalty on the standardised coefficients (not the intercept); keeps separable data finite.")
        .range(0.0, 1e6);
    b.add(
         "max_iterations", [](auto& o) -> auto& { return o.training.max_iterations; }, "",
         "Newton (IRLS) iterations at most.")
        .range(1, 100000);
    b.add(
         "tolerance", [](auto& o) -> auto& { return o.training.tolerance; }, "",
         "Training stops when the largest Newton step (standardised units) is below this.")
        .range(0.0, 1.0);
    b.add(
        "balance_classes", [](auto& o) -> auto& { return o.training.balance_classes; }, "",
        "Weight samples by n/(2 n_class) so both classes count equally (1 aligned per 12 perturbed samples).");
    return b;
  }();
  return bound;
}

}  // namespace

ParamSchema LogisticRegressionClassifier::schema() {
  ParamSchema s;
  const Options defaults;
  binding().declare(s, defaults);
  return s;
}

void LogisticRegressionClassifier::configure(const Params& p, Context& context) {
  context_ = &context;
  Options o;
  binding().readInto(p, o);
  features_ = o.features;
  if (features_.empty()) throw std::invalid_argument("classifier.logistic_regression: 'features' must not be empty");
  options_ = o.training;
  model_ = LogisticRegressionModel();
  if (!o.model.empty()) model_ = LogisticRegressionModel::load(context.resolvePath(o.model), features_);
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
  if (!provenance.empty()) {
    // Classifier::save takes one string (the SDK's interface), so the trainer appends the data's
    // provenance as YAML after the first line; a first line alone is the origin, as before.
    const std::size_t nl = provenance.find('\n');
    std::string data;
    if (nl != std::string::npos) {
      try {
        const YAML::Node rest = YAML::Load(provenance.substr(nl + 1));
        if (rest.IsMap() && rest["data"] && rest["data"].IsMap()) data = YAML::Dump(rest["data"]);
      } catch (const YAML::Exception&) {
        // Not YAML: free text over several lines, all of it the origin.
      }
    }
    copy.setOrigin(data.empty() ? provenance : provenance.substr(0, nl));
    if (!data.empty()) copy.setData(data);
  }
  copy.save(path);
}

}  // namespace rslam::logreg
