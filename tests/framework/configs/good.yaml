rslam: 1
pipeline: circle_test
seed: 7
plugin_paths: ["${RSLAM_TEST_PLUGIN_DIR}"]
nodes:
  - name: data
    plugin: test.circle_source
    params: { scans: 60, radius_m: 15.0 }
  - name: odom
    plugin: test.drift_odometry
    inputs: [data.radar, data.ground_truth]
    params: { yaw_bias_deg_per_m: 0.5, noise_m: 0.01 }
