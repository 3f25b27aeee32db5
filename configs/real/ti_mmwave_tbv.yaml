# Doppler+IMU odometry with TBV loop closure on the real TI IWR6843AOP recording (no ground truth).
# The walk ends near where it starts, so there is one revisit to find. The radar gives 19–87
# points per scan, far sparser than the Hugin's 5 000–10 000: descriptors aggregate 5 keyframes
# and the models are the simulated forest's (no labelled real data exists here) — read the
# verifier's decisions in loops.csv as a test of transfer, not as a calibrated probability.
# Measured (docs/results.md): without the odometry consistency gate the forest verifier accepts
# 4 loops here whose registered yaw contradicts the gyro-integrated odometry by 19–58° after
# 20 s of walking — false loops on 2–9 correspondences. The gate rejects a loop whose yaw differs
# from the odometry's by more than 10° (+2°/100 m): a gyro cannot drift that far in 40 s.
# Models: trained on simulated hugin_a3 / independent data, not this TI: runs warn (model_profile_mismatches).
include: ti_mmwave_doppler_imu.yaml
pipeline: ti_mmwave_tbv
nodes:
  - name: loops
    plugin: loop.tbv
    inputs: [odom.keyframe]
    params:
      keyframes: 5
      candidates: 3
      registration: { plugin: registration.cfear, params: { dof: 3, cost: p2d } }
      quality: [quality.cfear]
      alignment_classifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/radar4d/forest/alignment_cfear.yaml, features: [C_f, C_o, C_a] }
      verifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/radar4d/forest/loop_verifier.yaml, features: [d_odom, d_sc, d_align] }
      threshold: 0.9
      max_yaw_disagreement_deg: 10.0
  - name: graph
    plugin: optimizer.ceres_pose_graph
    inputs: [odom.keyframe, loops.loop]
