# MulRan (KAIST; Kim et al., ICRA 2020): a Navtech CIR204-H spinning radar, polar PNGs under
# <sequence>/sensor_data/radar/polar/<stamp_ns>.png — one row of range bins per azimuth, no row
# header — and <sequence>/global_pose.csv (stamp_ns and the vehicle's 3x4 pose per line;
# plugins/sources/oxford_polar/README.md, docs/datasets.md#mulran). CFEAR odometry + the TBV back
# end with the models trained on the simulated forest, as configs/spinning/oxford.yaml.
#   rslam run configs/datasets/mulran.yaml --set nodes.data.params.folder=/data/mulran/KAIST03
# The ground truth is the vehicle's, not the radar's (see the README). Not run on the real dataset
# (none is reachable from the project's machines).
# Models: trained on the simulator's spinning (Navtech-like) radar, not this data: runs warn (model_profile_mismatches).
include: [../spinning/oxford_odometry.yaml, ../spinning/tbv_backend.yaml]
pipeline: mulran_cfear_tbv
nodes:
  - name: data
    plugin: source.oxford_polar
    params:
      layout: mulran
      folder: ""                  # the sequence folder (holding sensor_data/ and global_pose.csv): set it
      range_resolution_m: 0.0595
