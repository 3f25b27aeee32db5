// classifier.logistic_regression: class-balanced, L2-regularised logistic regression (IRLS) with
// YAML model files; the alignment and loop-verification classifiers of TBV and the paper.
#include <rslam/sdk.hpp>

#include "rslam/logreg/logistic_regression_classifier.hpp"

RSLAM_PLUGIN(rslam::logreg::LogisticRegressionClassifier, "classifier.logistic_regression", "1.0.0",
             "Logistic regression (class-balanced IRLS, L2) over named features; YAML model files")
