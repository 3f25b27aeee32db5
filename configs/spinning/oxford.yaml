# CFEAR odometry + TBV loop closure on an Oxford Radar RobotCar folder: the spinning-radar SLAM of
# tbv.yaml with the simulator replaced by source.oxford_polar (oxford_odometry.yaml), then the
# same TBV back end (tbv_backend.yaml, classifiers trained on the simulated forest).
#   rslam sim small --out data/small --spinning
#   rslam run configs/spinning/oxford.yaml --set nodes.data.params.folder=data/small/oxford
# Models: trained on the simulator's spinning (Navtech-like) radar, not this data: runs warn (model_profile_mismatches).
include: [oxford_odometry.yaml, tbv_backend.yaml]
pipeline: oxford_cfear_tbv
