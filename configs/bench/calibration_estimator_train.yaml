# The Doppler-scale calibration's estimator on TRAINING seeds 101-110 (odometry only, full routes):
# gated (each scale pair kept when it agrees with the current estimate; shipped) against consensus
# (every pair kept, the least squares over those agreeing with the scale most of them agree with;
# 3 registration sigmas, 5 pairs: set before any run, not tuned). The mine's odometry as in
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
  - name: gated
    config: ../radar4d/odometry.yaml
    set: [nodes.odom.params.calibration_scale_estimator=gated]
  - name: consensus
    config: ../radar4d/odometry.yaml
    set: [nodes.odom.params.calibration_scale_estimator=consensus]
sequences:
  - { name: forest, set: [nodes.data.params.world=forest] }
  - name: mine
    set: [nodes.data.params.world=mine, nodes.odom.params.nonholonomic_max_off_axis_mps=0.5]
