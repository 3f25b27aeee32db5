# The paper's 4D radar SLAM: Doppler+IMU odometry, ScanContext retrieval coupled with odometry,
# CFEAR P2D registration of 3D surface points, CFEAR alignment introspection, verified loops,
# Ceres pose graph. Models are trained by the commands in docs/results.md on seed 101 and
# evaluated on other seeds.
# Sensor: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent; models trained on it.
include: odometry.yaml
pipeline: radar4d_tbv
nodes:
  - name: loops
    plugin: loop.tbv
    inputs: [odom.keyframe]
    params:
      keyframes: 1
      candidates: 1
      registration: { plugin: registration.cfear, params: { dof: 3, cost: p2d } }
      quality: [quality.cfear]
      alignment_classifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/radar4d/forest/alignment_cfear.yaml, features: [C_f, C_o, C_a] }
      verifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/radar4d/forest/loop_verifier.yaml, features: [d_odom, d_sc, d_align] }
      threshold: 0.9
  - name: graph
    plugin: optimizer.ceres_pose_graph
    inputs: [odom.keyframe, loops.loop]
