# The gyro as a yaw prior in the spinning mine's CFEAR odometry, on the TRAINING seeds 101-110 only,
# odometry alone, half route, with configs/spinning/tbv_mine.yaml's odometry (speed_median_scans 8,
# degeneracy_threshold 0.05, 0.75 m surface points). Why: after the median (session 16) the mine's
# remaining drift is heading — training seed 101 lost 9.2 deg of yaw over 600 s, most of it in the
# junctions' 5-28 deg/s turns — and on seed 101 the simulator's gyro (data.imu) as the prediction's
# yaw with motion_prior_yaw_sigma_deg 0.05 drifted 2.58 % / 0.85 deg/100 m instead of 3.24 % /
# 1.56 (the gyro in the prediction alone: 3.29 %). Without motion compensation the same seed drifted
# 2.65 % (configs/bench/spinning_mine_train_compensation.yaml: 3.057 -> 2.878 % over 101-110).
# The reference row is configs/bench/spinning_mine_train_median.yaml's median_8 (the same jobs).
# Evaluate the choice on fresh seeds with configs/bench/spinning_mine_gyro_fresh_seeds.yaml.
#   rslam bench configs/bench/spinning_mine_train_gyro.yaml -j 2 --no-cache
# Data: the simulator's spinning (Navtech-like) radar and IMU (no models used).
rslam_suite: 1
name: spinning_mine_train_gyro
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: gyro_yaw_0.02, config: ../spinning/odometry.yaml,
      set: ["nodes.odom.inputs=[data.polar, data.imu]", nodes.odom.params.motion_prior_yaw_sigma_deg=0.02] }
  - { name: gyro_yaw_0.05, config: ../spinning/odometry.yaml,
      set: ["nodes.odom.inputs=[data.polar, data.imu]", nodes.odom.params.motion_prior_yaw_sigma_deg=0.05] }
  - { name: gyro_yaw_0.05_no_compensation, config: ../spinning/odometry.yaml,
      set: ["nodes.odom.inputs=[data.polar, data.imu]", nodes.odom.params.motion_prior_yaw_sigma_deg=0.05,
            nodes.odom.params.motion_compensation=false] }
sequences:
  - name: mine_half
    set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5,
          nodes.odom.params.degeneracy_threshold=0.05, nodes.odom.params.surface_radius_m=0.75,
          nodes.odom.params.speed_median_scans=8]
