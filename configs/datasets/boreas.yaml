# Boreas (University of Toronto; Burnett et al., IJRR 2023): a Navtech CIR304-H spinning radar,
# polar PNGs in the Oxford row layout under <sequence>/radar/<stamp_us>.png, ground truth
# <sequence>/applanix/radar_poses.csv (absolute ENU radar poses from the post-processed Applanix;
# plugins/sources/oxford_polar/README.md, docs/datasets.md#boreas). CFEAR odometry + the TBV back
# end with the models trained on the simulated forest, as configs/spinning/oxford.yaml.
#   rslam run configs/datasets/boreas.yaml --set nodes.data.params.folder=/data/boreas-2021-09-02-11-42
# Not run on the real dataset (none is reachable from the project's machines).
# Models: trained on the simulator's spinning (Navtech-like) radar, not this data: runs warn (model_profile_mismatches).
include: [../spinning/oxford_odometry.yaml, ../spinning/tbv_backend.yaml]
pipeline: boreas_cfear_tbv
nodes:
  - name: data
    plugin: source.oxford_polar
    params:
      layout: boreas
      folder: ""                  # the sequence folder (holding radar/ and applanix/): set it
      range_resolution_m: 0.0596  # sequences before the 2021 radar upgrade; 0.04381 after it
