# Spinning radar (CFEAR odometry + TBV loop closure) in the simulated mine, half route, seed 202.
# Row spinning_tbv uses the forest's models (seed 101, scripts/train-spinning-models.sh) as they
# are — a test of transfer between environments, with the mine's opposite-direction revisits as
# the trap; row spinning_tbv_mine is the mine's own configuration and models.
# Run: rslam bench configs/bench/spinning_mine.yaml --out runs/bench/spinning_mine
# Data and models: the simulator's spinning (Navtech-like) radar.
rslam_suite: 1
name: spinning_mine
pipelines:
  - { name: spinning_tbv, config: ../spinning/tbv.yaml }
  # Mine models (seed 101), degeneracy handling and 0.75 m surface points in the odometry
  # (docs/results.md, issue #12).
  # speed_median_scans pinned to 1 (the last scan's speed, as when this table was measured):
  # tbv_mine.yaml predicts with the median of 8 since session 16 (spinning_mine_median_seeds.yaml)
  # and holds its yaw to the gyro since session 17 (spinning_mine_gyro_fresh_seeds.yaml): pinned off.
  - { name: spinning_tbv_mine, config: ../spinning/tbv_mine.yaml, set: [nodes.odom.params.speed_median_scans=1, "nodes.odom.inputs=[data.polar]", nodes.odom.params.motion_prior_yaw_sigma_deg=0] }
sequences:
  - name: mine_half_seed202
    set: [nodes.data.params.world=mine, nodes.data.params.seed=202, nodes.data.params.route_length_scale=0.5]
