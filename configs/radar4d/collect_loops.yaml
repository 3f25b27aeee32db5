# Loop candidates without a verifier: every candidate is registered, measured and recorded in
# loops.csv (and rejected). `rslam train loops` runs this to learn the verifier.
# Sensor: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent; models trained on it.
include: tbv.yaml
pipeline: radar4d_collect_loops
nodes:
  - name: loops
    params: { verifier: none }
