# TBV SLAM for spinning radar on the simulator: CFEAR odometry (odometry.yaml), then the TBV back
# end (tbv_backend.yaml): ScanContext (sum of intensities / 1000) coupled with odometry, CFEAR P2L
# registration in 2D, CFEAR alignment introspection, verification, an SE(2) pose graph.
# Sensor: the simulator's spinning (Navtech-like) radar; models trained on the same (their training.data).
include: [odometry.yaml, tbv_backend.yaml]
pipeline: spinning_tbv
