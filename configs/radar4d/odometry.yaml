# Doppler+IMU odometry on the simulated 4D radar (Hugin A3-like) + IMU (MTi-30-like), the
# paper's odometry. The world and seed are parameters: --set nodes.data.params.world=mine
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
