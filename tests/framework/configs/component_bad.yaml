rslam: 1
plugin_paths: ["${RSLAM_TEST_PLUGIN_DIR}"]
nodes:
  - { name: data, plugin: test.circle_source, params: { scans: 10 } }
  - name: user
    plugin: test.component_user
    inputs: [data.radar]
    params:
      registration: { plugin: test.offset_registration, params: { offset_m: 0.5 } }
  - name: user2
    plugin: test.component_user
    inputs: [data.radar]
    params:
      registration: test.circle_source
