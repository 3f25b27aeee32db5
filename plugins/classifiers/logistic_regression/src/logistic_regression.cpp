// Model file (YAML), version 1:
//   rslam_model: 1
//   kind: logistic_regression
//   features: [C_f, C_o, C_a]          # order of the feature vector
//   coefficients: [...]                # original feature units: z = intercept + Σ coefficients_j x_j
//   intercept: ...
//   mean: [...]                        # standardisation learnt from the training data
//   std: [...]
//   standardized: {coefficients: [...], intercept: ...}   # z = b + Σ β_j (x_j − mean_j)/std_j
//   training: {origin: "...", samples: n, positives: p, negatives: q, date_utc: "...",
//              data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3,
//                     radar_detection_model: independent, seeds: [101]}}
//   `training.data` (optional: files before 2026-12-24 have none) records what the samples were
//   made from; the runtime compares it with the run's data node (docs/plugin-guide.md).
// Scoring uses the standardized block. Both forms are written; when reading, the original-unit
// form must agree with the standardized one (a hand edit of only one is refused). A hand-written
// model may give only features, coefficients and intercept (e.g. published coefficients).
#include "rslam/logreg/logistic_regression.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rslam::logreg {
namespace {

double softplus(double z) { return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z))); }

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// A YAML map as one flow-style line: training.data is short and reads best on one line.
std::string flowText(const YAML::Node& map) {
  YAML::Node copy = YAML::Clone(map);
  copy.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Emitter e;
  e << copy;
  return e.c_str();
}

// training.data must be a map (of the data node's settings); anything else is a malformed file.
YAML::Node dataMap(const std::string& text, const std::string& what) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(what + ": 'training.data' is not valid YAML: " + e.what());
  }
  if (!n.IsMap()) throw std::invalid_argument(what + ": 'training.data' must be a map (source, world, ...)");
  return n;
}

std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

Eigen::VectorXd readVector(const YAML::Node& node, const std::string& key, std::size_t expected,
                           const std::string& what) {
  const YAML::Node n = node[key];
  if (!n || !n.IsSequence())
    throw std::runtime_error(what + ": '" + key + "' must be a list of " + std::to_string(expected) + " numbers");
  if (n.size() != expected)
    throw std::runtime_error(what + ": '" + key + "' has " + std::to_string(n.size()) + " values but there are " +
                             std::to_string(expected) + " features");
  Eigen::VectorXd v(static_cast<Eigen::Index>(expected));
  for (std::size_t k = 0; k < expected; ++k) {
    v(static_cast<Eigen::Index>(k)) = n[k].as<double>();
    if (!std::isfinite(v(static_cast<Eigen::Index>(k))))
      throw std::runtime_error(what + ": '" + key + "' entry " + std::to_string(k) + " is not finite");
  }
  return v;
}

double readScalar(const YAML::Node& node, const std::string& key, const std::string& what) {
  const YAML::Node n = node[key];
  if (!n || !n.IsScalar()) throw std::runtime_error(what + ": '" + key + "' (a number) is missing");
  const double v = n.as<double>();
  if (!std::isfinite(v)) throw std::runtime_error(what + ": '" + key + "' is not finite");
  return v;
}

bool close(double a, double b, double scale) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b), scale});
}

// Throws on unusable training data; returns the number of positive samples.
std::size_t checkTrainingData(const std::vector<std::string>& feature_names, const std::vector<std::vector<double>>& X,
                              const std::vector<int>& labels, const TrainingOptions& opt) {
  const std::size_t d = feature_names.size();
  const std::size_t n = X.size();
  if (d == 0) throw std::invalid_argument("logistic regression: no feature names");
  if (labels.size() != n)
    throw std::invalid_argument("logistic regression: " + std::to_string(n) + " feature rows but " +
                                std::to_string(labels.size()) + " labels");
  if (!(opt.l2 >= 0.0) || opt.max_iterations < 1)
    throw std::invalid_argument("logistic regression: l2 must be >= 0 and max_iterations >= 1");
  std::size_t positives = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (X[i].size() != d)
      throw std::invalid_argument("logistic regression: sample " + std::to_string(i) + " has " +
                                  std::to_string(X[i].size()) + " features, expected " + std::to_string(d) + " " +
                                  formatNames(feature_names));
    for (std::size_t j = 0; j < d; ++j)
      if (!std::isfinite(X[i][j]))
        throw std::invalid_argument("logistic regression: sample " + std::to_string(i) + " feature '" +
                                    feature_names[j] + "' is not finite");
    if (labels[i] != 0 && labels[i] != 1)
      throw std::invalid_argument("logistic regression: label of sample " + std::to_string(i) + " is " +
                                  std::to_string(labels[i]) + ", expected 0 or 1");
    positives += static_cast<std::size_t>(labels[i]);
  }
  const std::size_t negatives = n - positives;
  if (positives == 0 || negatives == 0)
    throw std::invalid_argument("logistic regression: training needs both classes, got " + std::to_string(positives) +
                                " positives and " + std::to_string(negatives) + " negatives");
  return positives;
}

// The weighted, L2-penalised mean logistic loss over the standardised design matrix.
struct Problem {
  Eigen::MatrixXd A;  // [1, standardised features]
  Eigen::VectorXd y, w, penalty;
  double inv_n = 0.0;

  double objective(const Eigen::VectorXd& theta) const {
    const Eigen::VectorXd z = A * theta;
    double sum = 0.0;
    for (Eigen::Index i = 0; i < A.rows(); ++i) sum += w(i) * (softplus(z(i)) - y(i) * z(i));
    return sum * inv_n + 0.5 * (penalty.array() * theta.array().square()).sum();
  }
};

// Newton's method (IRLS) from θ = 0 with backtracking; the report gets the iterations, whether it
// converged and the final objective.
Eigen::VectorXd newtonFit(const Problem& p, const TrainingOptions& opt, TrainingReport& rep) {
  const Eigen::MatrixXd& A = p.A;
  const Eigen::Index ni = A.rows();
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(A.cols());
  double J = p.objective(theta);
  for (int it = 1; it <= opt.max_iterations; ++it) {
    rep.iterations = it;
    const Eigen::VectorXd z = A * theta;
    Eigen::VectorXd r(ni), h(ni);
    for (Eigen::Index i = 0; i < ni; ++i) {
      const double prob = sigmoid(z(i));
      r(i) = p.w(i) * (prob - p.y(i));
      h(i) = p.w(i) * prob * (1.0 - prob);
    }
    const Eigen::VectorXd g = p.inv_n * (A.transpose() * r) + p.penalty.cwiseProduct(theta);
    Eigen::MatrixXd H = p.inv_n * (A.transpose() * h.asDiagonal() * A);
    H.diagonal() += p.penalty;
    // Without L2 the Hessian becomes singular on separable data or constant features: a tiny
    // ridge keeps the solve defined without noticeably changing a well-posed problem.
    H.diagonal().array() += 1e-12;
    const Eigen::VectorXd step = H.ldlt().solve(g);
    if (!step.allFinite()) break;
    // Backtracking (Armijo) keeps every iterate finite and J non-increasing, which plain Newton
    // does not guarantee far from the optimum.
    double t = 1.0;
    const double decrease = g.dot(step);
    Eigen::VectorXd next = theta - step;
    double J_next = p.objective(next);
    for (int k = 0; k < 40 && !(J_next <= J - 1e-4 * t * decrease); ++k) {
      t *= 0.5;
      next = theta - t * step;
      J_next = p.objective(next);
    }
    if (!(J_next <= J)) {  // no descent possible any more: at the optimum within rounding
      rep.converged = step.cwiseAbs().maxCoeff() < std::sqrt(opt.tolerance);
      break;
    }
    const double moved = (t * step).cwiseAbs().maxCoeff();
    theta = next;
    J = J_next;
    if (moved < opt.tolerance) {
      rep.converged = true;
      break;
    }
  }
  rep.objective = J;
  return theta;
}

}  // namespace

double sigmoid(double z) {
  if (z >= 0.0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

std::string formatNames(const std::vector<std::string>& names) {
  std::string s = "[";
  for (std::size_t k = 0; k < names.size(); ++k) s += (k ? ", " : "") + names[k];
  return s + "]";
}

LogisticRegressionModel LogisticRegressionModel::fromCoefficients(std::vector<std::string> feature_names,
                                                                  const std::vector<double>& coefficients,
                                                                  double intercept) {
  if (feature_names.empty()) throw std::invalid_argument("logistic regression: no feature names");
  if (coefficients.size() != feature_names.size())
    throw std::invalid_argument("logistic regression: " + std::to_string(coefficients.size()) + " coefficients for " +
                                std::to_string(feature_names.size()) + " features " + formatNames(feature_names));
  LogisticRegressionModel m;
  const auto d = static_cast<Eigen::Index>(feature_names.size());
  m.feature_names_ = std::move(feature_names);
  m.mean_ = Eigen::VectorXd::Zero(d);
  m.std_ = Eigen::VectorXd::Ones(d);
  m.beta_std_ = Eigen::Map<const Eigen::VectorXd>(coefficients.data(), d);
  m.intercept_std_ = intercept;
  return m;
}

LogisticRegressionModel LogisticRegressionModel::train(std::vector<std::string> feature_names,
                                                       const std::vector<std::vector<double>>& X,
                                                       const std::vector<int>& labels, const TrainingOptions& opt,
                                                       TrainingReport* report) {
  const std::size_t d = feature_names.size();
  const std::size_t n = X.size();
  const std::size_t positives = checkTrainingData(feature_names, X, labels, opt);
  const std::size_t negatives = n - positives;

  const auto di = static_cast<Eigen::Index>(d);
  const auto ni = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd raw(ni, di);
  for (Eigen::Index i = 0; i < ni; ++i)
    for (Eigen::Index j = 0; j < di; ++j) raw(i, j) = X[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];

  LogisticRegressionModel m;
  m.feature_names_ = std::move(feature_names);
  m.mean_ = raw.colwise().mean().transpose();
  m.std_.resize(di);
  for (Eigen::Index j = 0; j < di; ++j) {
    const double s = std::sqrt((raw.col(j).array() - m.mean_(j)).square().mean());
    // A constant feature carries no information; std 1 keeps the transform defined (its
    // standardised column is all zeros, so its coefficient stays at 0).
    m.std_(j) = s > 1e-12 * std::max(1.0, std::abs(m.mean_(j))) ? s : 1.0;
  }

  Problem problem;
  // Design matrix: [1, standardised features].
  Eigen::MatrixXd& A = problem.A;
  A.resize(ni, di + 1);
  A.col(0).setOnes();
  A.rightCols(di) = (raw.rowwise() - m.mean_.transpose()).array().rowwise() / m.std_.transpose().array();
  problem.y.resize(ni);
  problem.w.resize(ni);
  const double w_pos = opt.balance_classes ? static_cast<double>(n) / (2.0 * static_cast<double>(positives)) : 1.0;
  const double w_neg = opt.balance_classes ? static_cast<double>(n) / (2.0 * static_cast<double>(negatives)) : 1.0;
  for (Eigen::Index i = 0; i < ni; ++i) {
    problem.y(i) = labels[static_cast<std::size_t>(i)];
    problem.w(i) = problem.y(i) > 0.5 ? w_pos : w_neg;
  }
  // Penalty matrix: L2 on the coefficients, never on the intercept.
  problem.penalty = Eigen::VectorXd::Constant(di + 1, opt.l2);
  problem.penalty(0) = 0.0;
  problem.inv_n = 1.0 / static_cast<double>(n);

  TrainingReport rep;
  const Eigen::VectorXd theta = newtonFit(problem, opt, rep);
  if (report) *report = rep;

  m.intercept_std_ = theta(0);
  m.beta_std_ = theta.tail(di);
  m.info_.samples = n;
  m.info_.positives = positives;
  m.info_.negatives = negatives;
  m.info_.date_utc = utcNow();
  return m;
}

double LogisticRegressionModel::score(const std::vector<double>& x) const {
  if (!trained()) throw std::logic_error("logistic regression: the model is untrained (no coefficients)");
  if (x.size() != feature_names_.size())
    throw std::invalid_argument("logistic regression: got " + std::to_string(x.size()) +
                                " features, the model expects " + std::to_string(feature_names_.size()) + " " +
                                formatNames(feature_names_));
  double z = intercept_std_;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!std::isfinite(x[j]))
      throw std::invalid_argument("logistic regression: feature '" + feature_names_[j] + "' is not finite");
    const auto k = static_cast<Eigen::Index>(j);
    z += beta_std_(k) * (x[j] - mean_(k)) / std_(k);
  }
  return z;
}

double LogisticRegressionModel::probability(const std::vector<double>& x) const { return sigmoid(score(x)); }

Eigen::VectorXd LogisticRegressionModel::coefficients() const { return beta_std_.cwiseQuotient(std_); }

double LogisticRegressionModel::intercept() const { return intercept_std_ - coefficients().dot(mean_); }

std::string LogisticRegressionModel::toYaml() const {
  if (!trained()) throw std::logic_error("logistic regression: cannot save an untrained model");
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::BeginMap;
  out << YAML::Key << "rslam_model" << YAML::Value << 1;
  out << YAML::Key << "kind" << YAML::Value << "logistic_regression";
  out << YAML::Key << "features" << YAML::Value << YAML::Flow << feature_names_;
  out << YAML::Key << "coefficients" << YAML::Value << YAML::Flow << toStd(coefficients());
  out << YAML::Key << "intercept" << YAML::Value << intercept();
  out << YAML::Key << "mean" << YAML::Value << YAML::Flow << toStd(mean_);
  out << YAML::Key << "std" << YAML::Value << YAML::Flow << toStd(std_);
  out << YAML::Key << "standardized" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "coefficients" << YAML::Value << YAML::Flow << toStd(beta_std_);
  out << YAML::Key << "intercept" << YAML::Value << intercept_std_;
  out << YAML::EndMap;
  out << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "origin" << YAML::Value << YAML::DoubleQuoted << info_.origin;
  out << YAML::Key << "samples" << YAML::Value << info_.samples;
  out << YAML::Key << "positives" << YAML::Value << info_.positives;
  out << YAML::Key << "negatives" << YAML::Value << info_.negatives;
  out << YAML::Key << "date_utc" << YAML::Value << YAML::DoubleQuoted << info_.date_utc;
  if (!info_.data.empty()) out << YAML::Key << "data" << YAML::Value << dataMap(info_.data, "logistic regression");
  out << YAML::EndMap;
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error("logistic regression: YAML emitter failed: " + out.GetLastError());
  // A header rather than inline comments: yaml-cpp attaches comments to the end of the previous
  // line, where they would describe the wrong key.
  return "# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':\n"
         "#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).\n"
         "# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +\n"
         "# sum(coefficients * x)); on loading they must agree with 'standardized'.\n" +
         std::string(out.c_str()) + "\n";
}

void LogisticRegressionModel::save(const std::string& path) const {
  const std::string text = toYaml();
  std::ofstream f(path);
  if (!f) throw std::runtime_error("logistic regression: cannot write model file '" + path + "'");
  f << text;
  if (!f) throw std::runtime_error("logistic regression: writing model file '" + path + "' failed");
}

LogisticRegressionModel LogisticRegressionModel::fromYaml(const std::string& text, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(what + ": not valid YAML: " + e.what());
  }
  try {
    if (!root.IsMap()) throw std::runtime_error(what + ": expected a YAML map with 'rslam_model: 1'");
    if (!root["rslam_model"] || root["rslam_model"].as<int>() != 1)
      throw std::runtime_error(what + ": 'rslam_model: 1' is missing or has another version");
    if (!root["kind"] || root["kind"].as<std::string>() != "logistic_regression")
      throw std::runtime_error(what + ": 'kind' must be logistic_regression, got '" +
                               (root["kind"] ? root["kind"].as<std::string>() : std::string()) + "'");
    if (!root["features"] || !root["features"].IsSequence() || root["features"].size() == 0)
      throw std::runtime_error(what + ": 'features' must be a non-empty list of names");
    LogisticRegressionModel m;
    m.feature_names_ = root["features"].as<std::vector<std::string>>();
    const std::size_t d = m.feature_names_.size();
    const auto di = static_cast<Eigen::Index>(d);
    m.mean_ = root["mean"] ? readVector(root, "mean", d, what) : Eigen::VectorXd::Zero(di);
    m.std_ = root["std"] ? readVector(root, "std", d, what) : Eigen::VectorXd::Ones(di);
    for (Eigen::Index j = 0; j < di; ++j)
      if (!(m.std_(j) > 0.0))
        throw std::runtime_error(what + ": 'std' of feature '" + m.feature_names_[static_cast<std::size_t>(j)] +
                                 "' must be > 0");
    const bool has_original = root["coefficients"] || root["intercept"];
    if (root["standardized"]) {
      m.beta_std_ = readVector(root["standardized"], "coefficients", d, what + " (standardized)");
      m.intercept_std_ = readScalar(root["standardized"], "intercept", what + " (standardized)");
      if (has_original) {
        const Eigen::VectorXd beta = readVector(root, "coefficients", d, what);
        const double b = readScalar(root, "intercept", what);
        const Eigen::VectorXd derived = m.coefficients();
        const double scale = derived.cwiseProduct(m.mean_).cwiseAbs().sum();
        bool ok = close(b, m.intercept(), scale);
        for (Eigen::Index j = 0; j < di; ++j) ok = ok && close(beta(j), derived(j), 0.0);
        if (!ok)
          throw std::runtime_error(what +
                                   ": 'coefficients'/'intercept' disagree with 'standardized' (with mean/std); "
                                   "edit both forms consistently or remove one of them");
      }
    } else {
      // Hand-written model in original units: convert to the standardised form used for scoring.
      const Eigen::VectorXd beta = readVector(root, "coefficients", d, what);
      const double b = readScalar(root, "intercept", what);
      m.beta_std_ = beta.cwiseProduct(m.std_);
      m.intercept_std_ = b + beta.dot(m.mean_);
    }
    if (const YAML::Node t = root["training"]) {
      if (t["origin"]) m.info_.origin = t["origin"].as<std::string>();
      if (t["samples"]) m.info_.samples = t["samples"].as<std::size_t>();
      if (t["positives"]) m.info_.positives = t["positives"].as<std::size_t>();
      if (t["negatives"]) m.info_.negatives = t["negatives"].as<std::size_t>();
      if (t["date_utc"]) m.info_.date_utc = t["date_utc"].as<std::string>();
      if (const YAML::Node data = t["data"]) {
        if (!data.IsMap()) throw std::runtime_error(what + ": 'training.data' must be a map (source, world, ...)");
        m.info_.data = flowText(data);
      }
    }
    return m;
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(what + ": malformed model: " + e.what());
  }
}

void LogisticRegressionModel::setData(const std::string& data_yaml) {
  info_.data = flowText(dataMap(data_yaml, "logistic regression"));
}

LogisticRegressionModel LogisticRegressionModel::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("logistic regression: cannot read model file '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return fromYaml(ss.str(), "model file '" + path + "'");
}

LogisticRegressionModel LogisticRegressionModel::load(const std::string& path,
                                                      const std::vector<std::string>& expected_features) {
  LogisticRegressionModel m = load(path);
  if (m.featureNames() != expected_features)
    throw std::runtime_error("model file '" + path + "' was trained on features " + formatNames(m.featureNames()) +
                             " but this classifier expects " + formatNames(expected_features) +
                             "; retrain or configure the matching features");
  return m;
}

}  // namespace rslam::logreg
