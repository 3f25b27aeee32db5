# The self-supervised training-sample generator of train.alignment (rslam_quality's training_samples).
rslam_add_test(test_training_samples SOURCES test_training_samples.cpp LINK rslam_quality)
