# Trains models/radar4d/ti_indoor/alignment_cfear.yaml, the CFEAR-only alignment classifier of
# ti_indoor_tbv.yaml, on training seed 101 of the simulated indoor TI sequence:
#   build/bin/rslam run configs/radar4d/ti_indoor_alignment_train.yaml --out runs/train/ti_indoor-alignment
# Why a run and not `rslam train alignment configs/radar4d/ti_indoor_sim.yaml`: that command pairs
# consecutive keyframes at least 0.5 m apart (train.alignment's min_pair_distance_m, which it does
# not let one set), and the hand-carried rig's gait (roll/pitch/yaw sway of 2.5-3.5 deg, hand
# wander) trips the odometry's 5 deg keyframe rule every ~0.22 m: on seed 101 the command made 13
# samples (1 aligned pair) from 516 keyframes. Here every consecutive pair is used
# (min_pair_distance_m 0); everything else is what the command builds (the same node, measures,
# classifier and self-supervised disturbances). The provenance below is what the command would
# write: the first line is the model's training.origin, the data line its training.data.
# Sensor: simulated radar_profile ti_iwr6843, radar_detection_model independent; trains a model on it.
include: ti_indoor_sim.yaml
pipeline: ti_indoor_alignment_train
nodes:
  - name: data
    params: { seed: 101 }
  - name: train_alignment
    plugin: train.alignment
    inputs: [odom.keyframe]
    params:
      mode: train
      out: [../../models/radar4d/ti_indoor/alignment_cfear.yaml]
      quality: [quality.cfear]
      min_pair_distance_m: 0.0
      classifiers: [{ plugin: classifier.logistic_regression, params: { features: [C_f, C_o, C_a] } }]
      provenance: "rslam run configs/radar4d/ti_indoor_alignment_train.yaml (min_pair_distance_m 0: the hand-carried rig makes keyframes ~0.22 m apart)\ndata: {source: sim, world: indoor, radar: 4d, radar_profile: ti_iwr6843, radar_detection_model: independent, seeds: [101]}"
