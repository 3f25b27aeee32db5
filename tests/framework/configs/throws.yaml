rslam: 1
pipeline: failing
plugin_paths: ["${RSLAM_TEST_PLUGIN_DIR}"]
nodes:
  - name: data
    plugin: test.circle_source
    params: { scans: 40 }
  - name: odom
    plugin: test.drift_odometry
    inputs: [data.radar, data.ground_truth]
    params: { fail_at_scan: 25 }
