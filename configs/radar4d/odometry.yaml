# Doppler+IMU odometry on the simulated 4D radar (Hugin A3-like) + IMU (MTi-30-like), the
# paper's odometry. The world and seed are parameters: --set nodes.data.params.world=mine
# Sensor: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam: 1
pipeline: radar4d_odometry
seed: 1
nodes:
  - name: data
    plugin: source.sim
    params: { world: forest, seed: 101 }
  - name: odom
    plugin: odometry.doppler_imu
    inputs: [data.radar, data.imu]
    params:
      # The simulator's radar mount (docs/simulator.md, radar_mount_xyz_m): the lever arm whose
      # rotation-induced velocity the odometry subtracts, and the origin of the clouds.
      T_base_radar: [0.35, 0.0, 0.75, 0.0, 0.0, 0.0, 1.0]
      # Online calibration (issue #16): the radar's mounting yaw from the vehicle's non-holonomic
      # motion (scans turning faster than 5 deg/s left out), the Doppler scale from registered
      # keyframe pairs 10 m apart. Chosen on training seed 101 (forest): yaw 0.487 deg (true 0.5),
      # scale 1.0044 (true 1.005), SLAM ATE 0.807 -> 0.299 m (docs/results.md, "Odometry that
      # calibrates itself").
      calibrate_mount_yaw: true
      calibrate_scale: true
      calibration_max_yaw_rate_deg_per_s: 5.0
      # A scan more than 3 deg from the yaw estimate is an outlier (chosen on training seeds forest
      # 101 and small 101-105: worst errors 0.036 -> 0.009 deg and 0.31 -> 0.05 deg).
      calibration_max_yaw_residual_deg: 3.0
