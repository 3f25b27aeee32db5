# One binary for the evaluation library: trajectory files, metrics, JSON, `rslam eval`.
rslam_add_test(test_eval
  SOURCES
    test_trajectory_io.cpp
    test_association_ate.cpp
    test_kitti_drift.cpp
    test_classifier.cpp
    test_json.cpp
    test_eval_command.cpp
  LINK rslam_eval GTest::gmock)
