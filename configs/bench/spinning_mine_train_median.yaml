# Choosing odometry.cfear's speed_median_scans (the forward speed of the constant-velocity
# prediction as the median of the last N scans' instead of the last one's) for the spinning mine,
# on the TRAINING seeds 101-110 only, odometry alone, half route, with configs/spinning/tbv_mine.yaml's
# odometry settings (degeneracy_threshold 0.05, 0.75 m surface points). Why: in the mine one scan's
# registration can snap to a wrong minimum along a tunnel (seed 101, t = 342 s: 1.68 -> 0.30 ->
# 5.07 m/s in two scans) and the degeneracy handling then carries the snapped speed through every
# degenerate scan after it (5 s at 5.07 m/s; docs/results.md, session 16). Evaluate the choice on
# held-out seeds with configs/bench/spinning_mine_median_seeds.yaml.
#   rslam bench configs/bench/spinning_mine_train_median.yaml -j 2
# Data: the simulator's spinning (Navtech-like) radar (no models used).
rslam_suite: 1
name: spinning_mine_train_median
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: last_scan, config: ../spinning/odometry.yaml, set: [nodes.odom.params.speed_median_scans=1] }
  - { name: median_4, config: ../spinning/odometry.yaml, set: [nodes.odom.params.speed_median_scans=4] }
  - { name: median_8, config: ../spinning/odometry.yaml, set: [nodes.odom.params.speed_median_scans=8] }
  - { name: median_16, config: ../spinning/odometry.yaml, set: [nodes.odom.params.speed_median_scans=16] }
sequences:
  - name: mine_half
    set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5,
          nodes.odom.params.degeneracy_threshold=0.05, nodes.odom.params.surface_radius_m=0.75]
