# The default of `make demo`: the paper's 4D radar SLAM (tbv.yaml) on the simulated forest, a
# loop driven twice in the same direction, at half the paper's route length (2 × 450 m) so it
# finishes in minutes on 2 cores. Seed 202: the shipped models were trained on seed 101.
# Sensor: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent; models trained on it.
include: radar4d/tbv.yaml
pipeline: demo_forest_tbv
nodes:
  - name: data
    params: { world: forest, seed: 202, route_length_scale: 0.5 }
