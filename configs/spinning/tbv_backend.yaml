# Fragment: the TBV back end for spinning radar on the keyframes of a node named `odom` —
# ScanContext (sum of intensities / 1000) coupled with odometry, CFEAR P2L registration in 2D,
# CFEAR alignment introspection, verification, an SE(2) pose graph. Included by tbv.yaml
# (simulator) and oxford.yaml (Oxford Radar RobotCar folders).
# Models: trained on the simulator's spinning (Navtech-like) radar (their training.data).
nodes:
  - name: loops
    plugin: loop.tbv
    inputs: [odom.keyframe]
    params:
      keyframes: 3
      candidates: 3
      registration: { plugin: registration.cfear, params: { dof: 2, cost: p2l } }
      quality: [quality.cfear]
      alignment_classifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/spinning/forest/alignment_cfear.yaml, features: [C_f, C_o, C_a] }
      verifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/spinning/forest/loop_verifier.yaml, features: [d_odom, d_sc, d_align] }
      threshold: 0.9
  - name: graph
    plugin: optimizer.ceres_pose_graph
    inputs: [odom.keyframe, loops.loop]
    params: { dof: se2, odometry_information: [100, 100, 1, 1, 1, 1000] }
