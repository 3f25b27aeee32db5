# CFEAR odometry on an Oxford Radar RobotCar folder (radar/<stamp_us>.png, radar.timestamps,
# gt/radar_odometry.csv) read by source.oxford_polar: odometry.yaml with the simulator replaced.
# The folder defaults to what
#   rslam sim forest --out data/forest --spinning
# writes from the repository root; point it at a real sequence with
#   --set nodes.data.params.folder=/data/2019-01-10-11-46-21-radar-oxford-10k
# odometry.cfear keeps the defaults tuned on the simulator (on the real radar CFEAR-3 uses k: 40).
rslam: 1
pipeline: oxford_cfear_odometry
seed: 1
nodes:
  - name: data
    plugin: source.oxford_polar
    params:
      folder: ../../data/forest/oxford
      range_resolution_m: 0.0438   # CFEAR's value; the dataset SDK uses 0.0432
  - name: odom
    plugin: odometry.cfear
    inputs: [data.polar]
