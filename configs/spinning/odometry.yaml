# CFEAR odometry on the simulated spinning radar (Navtech-like polar images, 400 azimuths,
# 0.0438 m bins, 4 Hz, motion distortion) in the same worlds as the 4D radar pipelines.
# Sensor: the simulator's spinning (Navtech-like) radar (no radar_profile applies).
rslam: 1
pipeline: spinning_cfear_odometry
seed: 1
nodes:
  - name: data
    plugin: source.sim
    params: { world: forest, seed: 101, spinning: true }
  - name: odom
    plugin: odometry.cfear
    inputs: [data.polar]
