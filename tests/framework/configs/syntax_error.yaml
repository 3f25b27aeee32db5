rslam: 1
nodes:
  - name: data
    plugin: [test.circle_source
