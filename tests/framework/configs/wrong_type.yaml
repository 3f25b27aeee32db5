rslam: 1
plugin_paths: ["${RSLAM_TEST_PLUGIN_DIR}"]
nodes:
  - name: data
    plugin: test.circle_source
    params:
      scans: many
      rate_hz: 0.0
