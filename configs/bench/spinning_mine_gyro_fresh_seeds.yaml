# Seeds 271-280, never used before: the gyro as a yaw prior in the spinning mine pipeline
# (configs/spinning/tbv_mine.yaml), half route, with its shipped mine models in both rows. Why: after
# the median speed (session 16) the spinning mine's remaining drift is heading — training seed 101 lost
# 9.2 deg of yaw over 600 s, most of it in the junctions' 5-28 deg/s turns. Chosen on training seeds
# 101-110, odometry alone (configs/bench/spinning_mine_train_gyro.yaml; reference: median_8 of
# configs/bench/spinning_mine_train_median.yaml, 3.057 +- 0.369 %): t_rel 2.469 +- 0.208 % with
# motion_prior_yaw_sigma_deg 0.02 (lower on all ten seeds), 2.690 +- 0.266 % with 0.05, 2.812 +- 0.400 % with
# 0.05 and no motion compensation — 0.02, the lowest mean.
# The rule, written down before this suite was first run: configs/spinning/tbv_mine.yaml connects
# data.imu to the odometry with motion_prior_yaw_sigma_deg 0.02 if, over these ten seeds, its mean
# odometry t_rel is lower than the row without it, it accepts no more false loops and has no more
# dangerous failures, each summed under both truth rules, and the paired median SLAM ATE difference
# is at most 0 m. Nothing is tuned on these seeds.
#   rslam bench configs/bench/spinning_mine_gyro_fresh_seeds.yaml -j 2 --no-cache
# Data and models: the simulator's spinning (Navtech-like) radar and IMU.
rslam_suite: 1
name: spinning_mine_gyro_fresh_seeds
seeds: 271-280
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  # tbv_mine.yaml holds its yaw to the gyro since this suite adopted it: the first row pins it off.
  - { name: spinning_tbv_mine, config: ../spinning/tbv_mine.yaml, set: ["nodes.odom.inputs=[data.polar]", nodes.odom.params.motion_prior_yaw_sigma_deg=0] }
  - { name: gyro_yaw_prior, config: ../spinning/tbv_mine.yaml,
      set: ["nodes.odom.inputs=[data.polar, data.imu]", nodes.odom.params.motion_prior_yaw_sigma_deg=0.02] }
sequences:
  - name: mine_half
    set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5]
