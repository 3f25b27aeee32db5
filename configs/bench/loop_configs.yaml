# The paper's four loop-detection configurations (Fig. 3 right): 1 or 5 keyframes per descriptor
# × top-1 or top-3 candidates verified, per environment with its own models, seed 202.
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: loop_configurations
pipelines:
  - { name: kf1_top1, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=1, nodes.loops.params.candidates=1] }
  - { name: kf5_top1, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=5, nodes.loops.params.candidates=1] }
  - { name: kf1_top3, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=1, nodes.loops.params.candidates=3] }
  - { name: kf5_top3, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=5, nodes.loops.params.candidates=3] }
sequences:
  - name: forest_seed202
    set: [nodes.data.params.world=forest, nodes.data.params.seed=202]
  - name: mine_seed202
    set:
      - nodes.data.params.world=mine
      - nodes.data.params.seed=202
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=models/radar4d/mine/loop_verifier.yaml
