# Training seeds 101-110 (session 21): the forest file with the pose graph's odometry edges
# re-integrated with the newest Doppler scale estimate (optimizer.ceres_pose_graph
# rescale_odometry, new) against the file as shipped. Why: the odometry calibrates its scale online
# (issue #16), so its first keyframes were integrated with estimates that later moved; the graph
# chained them as they came. Same-direction loops cannot see a scale error that is the same on both
# laps, but they see one that differs between them.
#   rslam bench configs/bench/forest_train_rescale_odometry.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: forest_train_rescale_odometry
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv, config: ../radar4d/tbv.yaml }
  - { name: tbv_graph_rescaled, config: ../radar4d/tbv.yaml, set: [nodes.graph.params.rescale_odometry=true] }
sequences:
  - { name: forest, set: [nodes.data.params.world=forest] }
