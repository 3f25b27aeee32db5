# Seeds 261-270, never used before: the spinning mine pipeline (configs/spinning/tbv_mine.yaml,
# median speed of 8 scans since session 16) with its shipped mine models, trained on seed 101 with
# the odometry before the median, against models retrained on seed 101 with the median
# (models/spinning/mine_median/: scripts/train-spinning-models.sh with
# nodes.odom.params.speed_median_scans=8 added for the mine; no false training candidate scored
# above 0.8915, so by the shipped rule — the larger of that rounded up and the paper's 0.9 — the
# threshold is 0.9). The rule, written down before this suite was first run: the retrained models
# replace models/spinning/mine/ (with threshold 0.9 in tbv_mine.yaml and the setting in the training
# script) if, summed over these ten seeds, they accept no more false loops and have no more dangerous
# failures under either truth rule, the mean loop recall is higher, and the paired median SLAM ATE
# difference is at most 0 m. Nothing is tuned on these seeds.
#   rslam bench configs/bench/spinning_mine_retrained_fresh_seeds.yaml -j 2 --no-cache
# Data and models: the simulator's spinning (Navtech-like) radar.
rslam_suite: 1
name: spinning_mine_retrained_fresh_seeds
seeds: 261-270
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: shipped_models, config: ../spinning/tbv_mine.yaml }
  - name: retrained_models
    config: ../spinning/tbv_mine.yaml
    set:
      - nodes.loops.params.alignment_classifier.params.model=models/spinning/mine_median/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=models/spinning/mine_median/loop_verifier.yaml
      - nodes.loops.params.threshold=0.9
sequences:
  - name: mine_half
    # tbv_mine.yaml holds its yaw to the gyro since session 17 (spinning_mine_gyro_fresh_seeds.yaml): pinned off.
    set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5, "nodes.odom.inputs=[data.polar]", nodes.odom.params.motion_prior_yaw_sigma_deg=0]
