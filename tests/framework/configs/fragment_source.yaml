# A fragment: only the data source, shared by several pipelines.
plugin_paths: ["${RSLAM_TEST_PLUGIN_DIR}"]
nodes:
  - name: data
    plugin: test.circle_source
    params: { scans: 20, radius_m: 10.0, speed_mps: 1.0 }
