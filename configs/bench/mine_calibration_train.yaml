# The Doppler-scale calibration in the mine on TRAINING seeds 101-105 (odometry only): the
# along-motion gate of the scale pairs (calibration_min_along_motion_fraction) off / 0.1 / 0.3
# (docs/results.md, "Session 13"; worst scale error after 200 m from each run's calibration.csv).
#   rslam bench configs/bench/mine_calibration_train.yaml -j 2
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_calibration_train
seeds: 101-105
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: gate_off, config: ../radar4d/odometry.yaml }
  - name: along_0.1
    config: ../radar4d/odometry.yaml
    set: [nodes.odom.params.calibration_min_along_motion_fraction=0.1]
  - name: along_0.3
    config: ../radar4d/odometry.yaml
    set: [nodes.odom.params.calibration_min_along_motion_fraction=0.3]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
