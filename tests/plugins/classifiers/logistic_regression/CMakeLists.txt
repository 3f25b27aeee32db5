# Logistic regression: training, balancing, separable data, model files, the classifier plugin
# class, the training-data provenance and the shipped models/**; AUROC through rslam_io's computeRoc.
rslam_add_test(test_classifier SOURCES test_logistic_regression.cpp LINK rslam_logreg rslam_io yaml-cpp)
