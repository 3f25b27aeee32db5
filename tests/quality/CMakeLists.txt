# CorAl, CFEAR quality and the training-sample generator, driven through the plugin classes.
rslam_add_test(test_quality
  SOURCES test_entropy.cpp test_coral.cpp test_cfear_quality.cpp test_training_samples.cpp
  LINK rslam_quality)
