rslam: 1
pipeline: included
include: fragment_source.yaml
nodes:
  - name: data
    params: { scans: 30 }
  - name: odom
    plugin: test.drift_odometry
    inputs: [data.radar, data.ground_truth]
