# The paper's four loop-detection configurations (Fig. 3 right): 1 or 5 keyframes per descriptor
# × top-1 or top-3 candidates verified, on the forest (held-out seed 202, forest models).
rslam_suite: 1
name: loop_configurations_forest
pipelines:
  - { name: kf1_top1, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=1, nodes.loops.params.candidates=1] }
  - { name: kf5_top1, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=5, nodes.loops.params.candidates=1] }
  - { name: kf1_top3, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=1, nodes.loops.params.candidates=3] }
  - { name: kf5_top3, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=5, nodes.loops.params.candidates=3] }
sequences:
  - { name: forest_seed202, set: [nodes.data.params.world=forest, nodes.data.params.seed=202] }
