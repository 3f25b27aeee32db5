# Training seeds 101-110 (session 21): the anchored prior re-integrated with the newest scale
# estimate (loop.tbv anchor_prior_rescaled, new) — in the reach file with the Doppler scale
# calibrated online, and in the default file, which calibrates already.
# Why: session 20 measured the reach file with calibration (prior gate) at SLAM ATE 0.807 +- 0.104 m
# (0.298 of odometry, the best map of any mine row) but 14 false opposite loops, 12 on seed 110:
# facing edges 2.3-3 m short at 490-760 m of anchor path, whose first-pass stretch had been
# integrated while the scale estimate moved (1.000-1.016; truth 1.005). The anchored prior chains
# the keyframe poses of two passes minutes apart, each integrated with the estimate of its own
# time: a constant scale error cancels between the passes, a changed one does not. Re-integrating
# both pieces with the newest estimate (Keyframe::velocity_scale) should remove that part.
# The first two rows repeat session 20's (the code path is unchanged when the option is off: they
# must reproduce configs/bench/mine_train_reach_calibration.yaml's rows to every digit).
#   rslam bench configs/bench/mine_train_rescaled_prior.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_rescaled_prior
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach_calibrated, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.calibrate_scale=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach_calibrated_rescaled, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.graph.params.rescale_odometry=false, nodes.odom.params.calibrate_scale=true, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_rescaled, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  # Added after the rows above were run: rescaled, the calibrated reach file's false opposite loops
  # fell 14 -> 5 (seed 110: 12 -> 2) and its map stayed (SLAM ATE 0.807 m), still more than the
  # reach file's 1. Session 20's estimate frozen after 200 m had 2 (one pair judged twice); both
  # together were not measured.
  - { name: tbv_mine_reach_calibrated_frozen_200m_rescaled, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.graph.params.rescale_odometry=false, nodes.odom.params.calibrate_scale=true, nodes.odom.params.calibration_freeze_after_m=200.0, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  # Added last, the same idea in the pose graph (optimizer.ceres_pose_graph rescale_odometry, new):
  # every odometry edge re-integrated with the newest scale estimate at each optimisation, so the
  # route's first few hundred metres, integrated while the estimate moved, stop bending the map.
  - { name: tbv_mine_graph_rescaled, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach_calibrated_rescaled_graph_rescaled, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.odom.params.calibrate_scale=true, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.graph.params.rescale_odometry=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
