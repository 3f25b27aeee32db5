# The spinning pipeline's mine configuration (configs/spinning/tbv_mine.yaml: CFEAR odometry with
# degeneracy handling and 0.75 m surface points, mine models, the degenerate-loop gate) over the
# ten held-out seeds 201-210, half route — issue #12's spinning-mine target with its spread.
# Spinning sequences are larger than the sequence cache's default cap (4 GB), so every job
# simulates its own. Run: rslam bench configs/bench/spinning_mine_seeds.yaml -j 2
# Data and models: the simulator's spinning (Navtech-like) radar.
rslam_suite: 1
name: spinning_mine_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  # speed_median_scans pinned to 1 (the last scan's speed, as when this table was measured):
  # tbv_mine.yaml predicts with the median of 8 since session 16 (spinning_mine_median_seeds.yaml)
  # and holds its yaw to the gyro since session 17 (spinning_mine_gyro_fresh_seeds.yaml): pinned off.
  - { name: spinning_tbv_mine, config: ../spinning/tbv_mine.yaml, set: [nodes.odom.params.speed_median_scans=1, "nodes.odom.inputs=[data.polar]", nodes.odom.params.motion_prior_yaw_sigma_deg=0] }
sequences:
  - name: mine_half
    set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5]
