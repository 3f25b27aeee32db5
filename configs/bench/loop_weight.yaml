# Loop-edge weight of the pose graph (issue #7): TBV's published loop information = odometry
# information × 1/500000 against stronger loop edges, on the full simulated forest (1.8 km, two
# laps, seed 202; models trained on seed 101). Run: rslam bench configs/bench/loop_weight.yaml -j 2
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: loop_weight
pipelines:
  - { name: tbv_2e-6, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=2e-6] }
  - { name: w_1e-4, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=1e-4] }
  - { name: w_1e-2, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=1e-2] }
  - { name: w_1, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.loop_information_scale=1] }
sequences:
  - name: forest_seed202
    set: [nodes.data.params.world=forest, nodes.data.params.seed=202]
