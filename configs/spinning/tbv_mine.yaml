# TBV SLAM for spinning radar in the simulated mine, with the mine's models (seed 101,
# scripts/train-spinning-models.sh) and CFEAR odometry that keeps the motion prior along tunnel
# axes where less than 5 % of the registration's constraint lies (degeneracy_threshold, chosen
# on seed 101), fits surface points over 0.75 m, predicts with the median speed of the last 8
# scans and holds its yaw to the gyro's. Half route, held-out seed 202:
#   build/bin/rslam run configs/spinning/tbv_mine.yaml --out runs/spinning_mine
# Sensor: the simulator's spinning (Navtech-like) radar and IMU (gyro); models trained on the same (their training.data).
include: tbv.yaml
pipeline: spinning_tbv_mine
nodes:
  - name: data
    params: { world: mine, seed: 202, route_length_scale: 0.5 }
  - name: odom
    # Surface points over 0.75 m, not CFEAR's 3 m: a 3 m fit averages the rough walls flat, and the
    # tunnel's axis is then constrained only by the sensor-fixed sampling of the walls, which pulls
    # the scan back onto the keyframe (drift, half route: 15.5 % / 27.0 % at 3 m, 5.9 % / 7.2 % at
    # 0.75 m on seeds 101 / 102; docs/results.md, issue #12).
    # The prediction's forward speed is the median of the last 8 scans' (speed_median_scans): one
    # registration that snaps along a tunnel is then not carried through the degenerate scans after
    # it. Chosen on training seeds 101-110 (odometry 6.87 -> 3.06 %), adopted by the rule of
    # configs/bench/spinning_mine_median_seeds.yaml on held-out 201-210 (11.50 -> 3.03 %; docs/results.md,
    # session 16). The mine models below were trained before it; models retrained with it
    # (models/spinning/mine_median/) lost recall on fresh seeds 261-270 and were not adopted.
    # The gyro (the simulator's IMU) gives the prediction's yaw, and a yaw prior of 0.02 deg per scan
    # holds the registration to it: with the median the mine's remaining drift was heading, lost in
    # the junctions' 5-28 deg/s turns (training seed 101: -9.2 deg over 600 s). Chosen on training
    # seeds 101-110 (3.06 -> 2.47 %, configs/bench/spinning_mine_train_gyro.yaml), adopted by the rule
    # of configs/bench/spinning_mine_gyro_fresh_seeds.yaml on fresh seeds 271-280 (10.49 -> 2.68 %;
    # docs/results.md, session 17). Without an IMU: inputs [data.polar], motion_prior_yaw_sigma_deg 0.
    inputs: [data.polar, data.imu]
    params: { degeneracy_threshold: 0.05, surface_radius_m: 0.75, speed_median_scans: 8, motion_prior_yaw_sigma_deg: 0.02 }
  - name: loops
    params:
      # No false candidate of the training run (seed 101) scored above 0.941: the larger of that,
      # rounded up, and the paper's 0.9 (the rule of configs/radar4d/tbv_mine.yaml).
      threshold: 0.95
      # The odometry's conditioning rule for the loop registration too, and a loop whose
      # registration cannot observe the tunnel's axis rests on the odometry along it: accepted only
      # within 50 m of path (a loop's 4 m tolerance over the odometry's 5–8 % drift on training
      # seeds 101–105). On seeds 102–105 every dangerous failure (19) was such a loop, 280–810 m
      # apart; every loop with min_fraction ≥ 0.05 was within 2 m (docs/results.md, issue #12).
      registration: { params: { degeneracy_threshold: 0.05 } }
      degenerate_max_travelled_m: 50
      alignment_classifier: { params: { model: ../../models/spinning/mine/alignment_cfear.yaml } }
      verifier: { params: { model: ../../models/spinning/mine/loop_verifier.yaml } }
