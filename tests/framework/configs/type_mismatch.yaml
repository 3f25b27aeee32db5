rslam: 1
plugin_paths: ["${RSLAM_TEST_PLUGIN_DIR}"]
nodes:
  - name: data
    plugin: test.circle_source
  - name: odom
    plugin: test.drift_odometry
    inputs: { radar: data.ground_truth, ground_truth: data.ground_truth }
