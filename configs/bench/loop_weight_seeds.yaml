# Loop-edge weight of the pose graph over the ten held-out seeds 201-210 (full forest, 1.8 km):
# TBV's published loop information (odometry information × 1/500000, the default) against
# stronger scaled loop edges and the registration's measured information (issue #12 item 2).
# The first row is the baseline of pipelines.csv. Run: rslam bench configs/bench/loop_weight_seeds.yaml -j 2
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: loop_weight_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_2e-6, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=2e-6] }
  - { name: w_1e-4, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=1e-4] }
  - { name: w_1e-2, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=1e-2] }
  - { name: w_1, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=1] }
  - name: measured_1e-2
    config: ../radar4d/tbv.yaml
    set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: forest, set: [nodes.data.params.world=forest] }
