# Table I and the paper's four loop-detection configurations over the ten held-out seeds 201–210
# (models trained on seed 101 / 101–110 only, scripts/train-models.sh): 2 worlds × 4 configurations
# × 10 seeds = 80 runs. Row kf1_top1 is Table I (configs/radar4d/tbv.yaml as shipped).
#   rslam bench configs/bench/table1_seeds.yaml -j 2                      # this machine
#   rslam bench configs/bench/table1_seeds.yaml --executor slurm          # a Slurm cluster
# Statistics over the seeds: summary.md (mean ± std [95 % CI]; SLAM − odometry with a Wilcoxon
# signed-rank test).
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: table1_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: kf1_top1, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=1, nodes.loops.params.candidates=1] }
  - { name: kf5_top1, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=5, nodes.loops.params.candidates=1] }
  - { name: kf1_top3, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=1, nodes.loops.params.candidates=3] }
  - { name: kf5_top3, config: ../radar4d/tbv.yaml, set: [nodes.loops.params.keyframes=5, nodes.loops.params.candidates=3] }
sequences:
  - name: forest
    set: [nodes.data.params.world=forest]
  - name: mine
    set:
      - nodes.data.params.world=mine
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=models/radar4d/mine/loop_verifier.yaml
