# The Doppler-scale calibration's pair gate on TRAINING seeds 101-110 (odometry only, full routes):
# about the current estimate (shipped) against about the prior's scale 1 (calibration_pair_gate:
# prior). The first alternative tried here, a consensus estimator (every pair kept, the least
# squares over those within 3 registration sigmas of the scale most pairs agreed with; commit
# 0579072), ran away on mine seeds 104 and 109 (+41 % and +114 %: among a tunnel's widely scattered early
# pairs five happened to agree, and it followed them) and was worse in the forest
# (worst error after 200 m 0.37 against 0.18 %); it was removed. The mine's odometry as in
# tbv_mine.yaml (nonholonomic_max_off_axis_mps 0.5). Issue #16, docs/results.md "Session 19";
# errors after 200 m: scripts/calibration_errors.py OUT/jobs/*.
#   rslam bench configs/bench/calibration_estimator_train.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: calibration_estimator_train
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - name: estimate_gate
    config: ../radar4d/odometry.yaml
    set: [nodes.odom.params.calibration_pair_gate=estimate]
  - name: prior_gate
    config: ../radar4d/odometry.yaml
    set: [nodes.odom.params.calibration_pair_gate=prior]
sequences:
  - { name: forest, set: [nodes.data.params.world=forest] }
  - name: mine
    set: [nodes.data.params.world=mine, nodes.odom.params.nonholonomic_max_off_axis_mps=0.5]
