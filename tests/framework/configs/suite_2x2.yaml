rslam_suite: 1
name: two_by_two
pipelines:
  - { name: small_bias, config: good.yaml, set: ["nodes.odom.params.yaw_bias_deg_per_m=0.1"] }
  - { name: large_bias, config: good.yaml, set: ["nodes.odom.params.yaw_bias_deg_per_m=1.0"] }
sequences:
  - { name: r10, set: ["nodes.data.params.radius_m=10.0"] }
  - { name: r30, set: ["nodes.data.params.radius_m=30.0"] }
