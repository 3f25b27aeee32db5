# Seeds 291-300, never used before (session 19): the Doppler-scale calibration's pair gate about
# the prior's scale (odometry.doppler_imu calibration_pair_gate: prior) against the shipped gate
# about the current estimate, in every file that calibrates: the forest's tbv.yaml, the mine's
# tbv_mine.yaml (whole pipelines, full routes) and the small world's odometry (odometry.yaml).
# Why: on seed 290 (session 18, diagnosed after the fact, nothing tuned on it) the estimate went to
# 1.080 for a true 1.005 within 100 m — its first usable pair was 4.7 % short, the gate then
# followed the estimate and refused the right pairs, though that run's pairs peaked at 1.00-1.01
# like every other seed's (calibration_pairs.csv, new). Training seeds 101-110:
# configs/bench/calibration_estimator_train.yaml (where a first alternative, a consensus
# estimator, failed and was removed).
# The rule, written down before this suite was first run (errors from
# scripts/calibration_errors.py OUT/jobs/*; loop counts from scripts/loop_counts.py OUT):
#   the prior gate becomes the gate of configs/radar4d/odometry.yaml (and so of tbv.yaml,
#   tbv_mine.yaml and demo.yaml) if, in each of the three worlds, (a) the mean over seeds of the
#   worst scale error after 200 m is not larger and no more seeds have one above 1 %; in the forest
#   and the mine (b) the paired median SLAM ATE difference (prior - estimate) is at most +0.02 m and
#   (c) no more loops are false (either truth rule) and no more are dangerous (either rule).
#   Otherwise the gate about the estimate stays. Nothing is tuned on these seeds.
#   rslam bench configs/bench/calibration_estimator_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: calibration_estimator_fresh_seeds
seeds: 291-300
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: forest_estimate_gate, config: ../radar4d/tbv.yaml, set: [nodes.odom.params.calibration_pair_gate=estimate] }
  - { name: forest_prior_gate, config: ../radar4d/tbv.yaml, set: [nodes.odom.params.calibration_pair_gate=prior] }
  - { name: mine_estimate_gate, config: ../radar4d/tbv_mine.yaml, set: [nodes.odom.params.calibration_pair_gate=estimate] }
  - { name: mine_prior_gate, config: ../radar4d/tbv_mine.yaml, set: [nodes.odom.params.calibration_pair_gate=prior] }
  - name: small_estimate_gate
    config: ../radar4d/odometry.yaml
    set: [nodes.data.params.world=small, nodes.odom.params.calibration_pair_gate=estimate]
  - name: small_prior_gate
    config: ../radar4d/odometry.yaml
    set: [nodes.data.params.world=small, nodes.odom.params.calibration_pair_gate=prior]
sequences:
  - { name: shipped, set: [] }
