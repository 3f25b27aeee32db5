# Motion compensation in the spinning mine, on the TRAINING seeds 101-110 only, odometry alone, half
# route, with configs/spinning/tbv_mine.yaml's odometry (speed_median_scans 8, degeneracy_threshold
# 0.05, 0.75 m surface points). Why: after the median (session 16) the mine's remaining drift is
# heading, not speed — training seed 101 lost 9.2 deg of yaw over 600 s, most of it in the
# junctions' 5-28 deg/s turns, where the odometry turned ~1 % less than the truth — and the same
# seed without motion compensation drifted 2.65 % instead of 3.24 % (docs/results.md, session 17).
# The reference row is configs/bench/spinning_mine_train_median.yaml's median_8 (the same jobs).
#   rslam bench configs/bench/spinning_mine_train_compensation.yaml -j 2 --no-cache
# Data: the simulator's spinning (Navtech-like) radar (no models used).
rslam_suite: 1
name: spinning_mine_train_compensation
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: no_compensation, config: ../spinning/odometry.yaml,
      set: [nodes.odom.params.speed_median_scans=8, nodes.odom.params.motion_compensation=false] }
sequences:
  - name: mine_half
    set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5,
          nodes.odom.params.degeneracy_threshold=0.05, nodes.odom.params.surface_radius_m=0.75]
