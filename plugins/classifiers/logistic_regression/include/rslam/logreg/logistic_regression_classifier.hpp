// classifier.logistic_regression: the Classifier role over LogisticRegressionModel.
#pragma once
#include <rslam/params.hpp>
#include <rslam/roles.hpp>

#include <string>
#include <vector>

#include "rslam/logreg/logistic_regression.hpp"

namespace rslam::logreg {

class LogisticRegressionClassifier : public Classifier {
 public:
  static ParamSchema schema();

  void configure(const Params& params, Context& context) override;
  // The configured (expected) feature names; a loaded or trained model always has exactly these.
  std::vector<std::string> featureNames() const override { return features_; }
  double score(const std::vector<double>& features) const override;        // throws when untrained
  double probability(const std::vector<double>& features) const override;  // throws when untrained
  void train(const std::vector<std::vector<double>>& features, const std::vector<int>& labels) override;
  // provenance's first line becomes training.origin; the lines after it, when they are a YAML map
  // with a `data` map (what `rslam train` appends: the training data's source, world, sensor
  // profile, detection model and seeds), become training.data. Both are kept from the loaded model
  // when provenance is empty; text that is not such a map stays part of the origin.
  void save(const std::string& path, const std::string& provenance) const override;

  bool trained() const { return model_.trained(); }
  const LogisticRegressionModel& model() const { return model_; }
  const TrainingReport& lastTrainingReport() const { return report_; }

 private:
  const LogisticRegressionModel& requireModel() const;

  std::vector<std::string> features_;
  TrainingOptions options_;
  LogisticRegressionModel model_;
  TrainingReport report_;
  Context* context_ = nullptr;
};

}  // namespace rslam::logreg
