# Doppler+IMU odometry with TBV loop closure on the real TI IWR6843AOP recording (no ground truth).
# The walk ends near where it starts, so there is one revisit to find. The radar gives 19–87
# points per scan, far sparser than the Hugin's 5 000–10 000: descriptors aggregate 5 keyframes.
# No labelled real data exists here: the models are those of this pipeline's simulated twin
# (configs/radar4d/ti_indoor_tbv.yaml: indoor, hand-carried, ti_iwr6843 fitted to this bag), adopted
# in place of the forest's by the rule of configs/bench/ti_indoor_loops_seeds.yaml (held-out
# seeds 201-210; docs/results.md "Loop closure on the TI profile with ground truth") — read the
# verifier's decisions in loops.csv as a test of transfer, not as a calibrated probability.
# Measured (docs/results.md): without the odometry consistency gate the forest verifier accepts
# 4 loops here whose registered yaw contradicts the gyro-integrated odometry by 19–58° after
# 20 s of walking — false loops on 2–9 correspondences. The gate rejects a loop whose yaw differs
# from the odometry's by more than 10° (+2°/100 m): a gyro cannot drift that far in 40 s.
# Models: trained on simulated ti_iwr6843 / independent data, not this recording: runs warn
# (model_profile_mismatches; a recording's profile is unknown). The forest models scored all 182
# candidates here at p >= 0.997; these score at most 0.951, below their 0.98, gate or no gate.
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
        params: { model: ../../models/radar4d/ti_indoor/alignment_cfear.yaml, features: [C_f, C_o, C_a] }
      verifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/radar4d/ti_indoor/loop_verifier.yaml, features: [d_odom, d_sc, d_align] }
      # The twin's threshold (the larger of 0.9 and its training seeds' highest false candidate).
      threshold: 0.98
      max_yaw_disagreement_deg: 10.0
  - name: graph
    plugin: optimizer.ceres_pose_graph
    inputs: [odom.keyframe, loops.loop]
