# The TI IWR6843-like radar (radar_profile: ti_iwr6843) in the simulator's indoor world, carried
# by a walking person (vehicle: auto is hand_carried indoors), through the odometry of the real
# TI bag's configs/real/ti_mmwave_doppler_imu.yaml (the same node and parameters; only the
# extrinsic is the simulated rig's). docs/simulator.md, "The indoor world and the hand-carried
# route".
#   build/bin/rslam run configs/radar4d/ti_indoor_sim.yaml --out runs/ti_indoor
# Sensor: simulated radar_profile ti_iwr6843, radar_detection_model independent; no model. Since
# session 15 the profile is the one fitted to the real TI bag in this world (docs/simulator.md,
# "Fitted to the real recording indoors"): its points carry an SNR in dB, as the real driver's
# intensity does, so min_power_db below means the same on both.
rslam: 1
pipeline: ti_indoor_sim
seed: 1
nodes:
  - name: data
    plugin: source.sim
    params:
      world: indoor
      radar_profile: ti_iwr6843
      # Hand-carried, the base frame is the rig (at walk_carry_height_m, 1.3 m): the radar 5 cm
      # ahead of the IMU on it, both looking along the walking direction.
      radar_mount_xyz_m: [0.05, 0.0, 0.0]
      imu_mount_xyz_m: [0.0, 0.0, 0.0]
      # The real rig's ADIS16448 gives gyro and accelerometer only, no orientation: the odometry
      # integrates the gyro, as on the real bag.
      ahrs: false
  - name: odom
    plugin: odometry.doppler_imu
    inputs: [data.radar, data.imu]
    params:
      # The simulated rig's radar in the base (rig) frame; x y z, then qx qy qz qw.
      T_base_radar: [0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
      min_power_db: 0.0
