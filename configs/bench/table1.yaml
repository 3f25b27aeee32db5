# The paper's Table I: odometry vs SLAM (drift t_rel, r_rel; ATE) on forest and mine, on a seed
# the models were not trained on (training used seed 101). Run: rslam bench configs/bench/table1.yaml -j 2
rslam_suite: 1
name: table1
pipelines:
  - { name: doppler_imu_tbv_forest_models, config: ../radar4d/tbv.yaml }
  - name: doppler_imu_tbv_mine_models
    config: ../radar4d/tbv.yaml
    set:
      - nodes.loops.params.alignment_classifier.params.model=../../models/radar4d/mine/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=../../models/radar4d/mine/loop_verifier.yaml
sequences:
  - { name: forest_seed202, set: [nodes.data.params.world=forest, nodes.data.params.seed=202] }
  - { name: mine_seed202, set: [nodes.data.params.world=mine, nodes.data.params.seed=202] }
