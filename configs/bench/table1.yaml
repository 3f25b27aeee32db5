# The paper's Table I: odometry vs SLAM (drift t_rel, r_rel; ATE) on forest and mine, each with
# its own environment's models ("one classifier per environment"), on seed 202 — the models were
# trained on seed 101 (scripts/train-models.sh). Run: rslam bench configs/bench/table1.yaml -j 2
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: table1
pipelines:
  - { name: doppler_imu_tbv, config: ../radar4d/tbv.yaml }
sequences:
  - name: forest_seed202
    set: [nodes.data.params.world=forest, nodes.data.params.seed=202]
  - name: mine_seed202
    set:
      - nodes.data.params.world=mine
      - nodes.data.params.seed=202
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=models/radar4d/mine/loop_verifier.yaml
