# 4D radar (Doppler+IMU odometry, paper) vs spinning radar (CFEAR odometry, TBV) SLAM in the same
# simulated forest, half route (2 × 450 m), seed 202; spinning models trained on seed 101
# (scripts/train-spinning-models.sh), 4D models by scripts/train-models.sh.
# Data and models: 4D rows hugin_a3 / independent (the simulator's defaults); spinning rows the spinning radar.
rslam_suite: 1
name: radar4d_vs_spinning
pipelines:
  - { name: radar4d_tbv, config: ../radar4d/tbv.yaml }
  - { name: spinning_tbv, config: ../spinning/tbv.yaml }
sequences:
  - name: forest_half_seed202
    set: [nodes.data.params.world=forest, nodes.data.params.seed=202, nodes.data.params.route_length_scale=0.5]
