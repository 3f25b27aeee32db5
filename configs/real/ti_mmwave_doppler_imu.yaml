# Doppler+IMU odometry on the real TI IWR6843AOP + ADIS16448 recording in ../shared/data/real
# (hand-carried, 40 s, no ground truth). The bag's radar header stamps are all zero: scans are
# stamped by the hardware trigger (see plugins/sources/rosbag/README.md). The IMU has no AHRS
# orientation, so the odometry integrates the gyro. Extrinsics from
# calib_ti_mmwave_rospkg_dataset.yaml beside the bag (body frame = IMU frame).
rslam: 1
pipeline: ti_mmwave_doppler_imu
seed: 1
nodes:
  - name: data
    plugin: source.rosbag
    params:
      path: ../../../shared/data/real/ti_mmwave_rospkg_demo.bag
      radar_topic: /ti_mmwave/radar_scan_pcl
      imu_topic: /sensor_platform/imu
      doppler_field: velocity
      power_field: intensity
      stamp_source: trigger
      trigger_topic: /sensor_platform/radar_right/trigger
  - name: odom
    plugin: odometry.doppler_imu
    inputs: [data.radar, data.imu]
    params:
      # radar in body: translation l_b_r, rotation q_b_r (x, y, z, w)
      T_base_radar: [0.03, 0.03, -0.06, 0.923218461092, 0.375992995522, -0.0267831268675, -0.0746967504749]
      min_power_db: 0.0
