# Held-out seeds 201-210 (never used to choose anything in the spinning odometry): odometry.cfear's
# speed_median_scans 8 in the spinning mine pipeline (configs/spinning/tbv_mine.yaml), half route.
# Why: in the mine one scan's registration can snap to a wrong minimum along a tunnel and the
# degeneracy handling then carries the snapped speed through every degenerate scan after it
# (training seed 101, t = 342 s: 1.68 -> 0.30 -> 5.07 m/s in two scans, held for 5 s). Chosen on
# training seeds 101-110, odometry alone (configs/bench/spinning_mine_train_median.yaml): t_rel
# 6.871 +- 1.870 % with the last scan's speed, 3.360 +- 1.024 % (median of 4), 3.057 +- 0.369 % (8),
# 3.163 +- 0.298 % (16) — 8, the lowest mean. The rule, written down before this suite was first
# run: configs/spinning/tbv_mine.yaml gets speed_median_scans: 8 if, over these ten seeds, its mean
# odometry t_rel is lower than the row without it, its dangerous failures summed under both truth
# rules are no more, and the paired median SLAM ATE difference is at most 0 m. The models stay the
# shipped mine models in both rows. Nothing is tuned on these seeds.
#   rslam bench configs/bench/spinning_mine_median_seeds.yaml -j 2 --no-cache
# Data and models: the simulator's spinning (Navtech-like) radar.
rslam_suite: 1
name: spinning_mine_median_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: spinning_tbv_mine, config: ../spinning/tbv_mine.yaml, set: [nodes.odom.params.speed_median_scans=1, "nodes.odom.inputs=[data.polar]", nodes.odom.params.motion_prior_yaw_sigma_deg=0] }
  - { name: median_8, config: ../spinning/tbv_mine.yaml, set: [nodes.odom.params.speed_median_scans=8, "nodes.odom.inputs=[data.polar]", nodes.odom.params.motion_prior_yaw_sigma_deg=0] }
sequences:
  - name: mine_half
    set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5]
