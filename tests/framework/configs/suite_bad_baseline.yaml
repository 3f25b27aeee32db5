rslam_suite: 1
name: bad_baseline
# `baseline:` must name one of the pipelines (a typo is refused before any job runs).
seeds: 11-12
baseline: noisey
pipelines:
  - { name: noisy, config: good.yaml, set: ["nodes.odom.params.noise_m=0.2"] }
  - { name: biased, config: good.yaml, set: ["nodes.odom.params.noise_m=0.2", "nodes.odom.params.yaw_bias_deg_per_m=1.0"] }
sequences:
  - { name: r20, set: ["nodes.data.params.radius_m=20.0"] }
