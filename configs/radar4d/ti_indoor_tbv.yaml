# The real TI bag's loop closure (configs/real/ti_mmwave_tbv.yaml: 5-keyframe descriptors, 3
# candidates, CFEAR P2D, the odometry yaw gate) on its simulated twin (ti_indoor_sim.yaml: world
# indoor, hand-carried, radar_profile ti_iwr6843 fitted to the bag), with models trained on that
# twin: simulated indoor TI sequences of training seeds 101-110 only (scripts/train-models.sh,
# models/radar4d/ti_indoor/). It exists to measure, with ground truth, the regime the real bag
# fails in (19-87 points per scan; issue #20 item 4): docs/results.md, "Loop closure on the TI
# profile with ground truth". Held-out seeds 201-210: configs/bench/ti_indoor_loops_seeds.yaml
# (95 +- 9 loops per run, none false by the 6 m rule, 1 of 1 724 accepted candidates by the
# overlap rule; but 43 % of the loop edges are > 5 deg or > 2 m off the truth, which neither rule
# sees; SLAM ATE 0.230 +- 0.144 m against the odometry's 0.287 +- 0.185 m).
#   build/bin/rslam run configs/radar4d/ti_indoor_tbv.yaml --set nodes.data.params.seed=202 --out runs/ti_tbv
# Sensor: simulated radar_profile ti_iwr6843, radar_detection_model independent; models trained on it.
include: ti_indoor_sim.yaml
pipeline: ti_indoor_tbv
nodes:
  - name: data
    params: { seed: 202 }
  - name: loops
    plugin: loop.tbv
    inputs: [odom.keyframe]
    params:
      # As the real bag's file: at ~40 points per scan one keyframe's ScanContext is nearly empty.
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
      # Trained on the pooled candidates of seeds 101-110; no false candidate of them scored above
      # 0.970 (rslam train loops prints it): the larger of that, rounded up to two decimals, and the
      # paper's 0.9 (the rule of configs/radar4d/tbv_mine.yaml).
      threshold: 0.98
      # The real bag's odometry yaw gate (configs/real/ti_mmwave_tbv.yaml), kept so that this file
      # is that pipeline; the suite also runs it off to see what the verifier alone does.
      max_yaw_disagreement_deg: 10.0
  - name: graph
    plugin: optimizer.ceres_pose_graph
    inputs: [odom.keyframe, loops.loop]
