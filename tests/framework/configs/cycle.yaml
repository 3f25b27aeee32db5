rslam: 1
plugin_paths: ["${RSLAM_TEST_PLUGIN_DIR}"]
nodes:
  - name: data
    plugin: test.circle_source
  - name: a
    plugin: test.thrower
    inputs: [b.cloud]
  - name: b
    plugin: test.thrower
    inputs: [a.cloud]
