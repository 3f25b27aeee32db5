# Training seeds 101-110 (session 22): the same-direction loop node of tbv_mine.yaml placed along
# a tunnel by the anchored prior instead of the pose graph's fed-back estimate.
# Why: the dangerous failures left in the default file are same-direction loops whose registration
# did not observe the tunnel's axis and which the fed-back estimate placed metres off along it
# (training seed 103: 7.5 m apart in truth sharing 4.5 % of the view; seed 109: 6.5 m; fresh seed
# 334: 4.3 m sharing 17 %, its edge saying 0.17 m). The opposite node's anchored prior (the odometry
# chained through the nearest loop that observed every translation, re-integrated with the newest
# scale estimate) has placed ~5 800 opposite loops per ten training seeds without a false one; here
# the same node settings are tried for the same-direction node, with and without its edges then
# moving with each new estimate (reanchor_on_estimate).
# Result (session 22): the two anchored rows are identical (no edge moved in either: no
# moved_edges counter); SLAM ATE 0.705 -> 0.708 m, the same dangerous loops (2 / 1: seed 103's
# 7.5 m / 4.5 % loop with a 0.07 m edge, seed 109's placed right but 6.49 m apart),
# same-direction recall 0.691 -> 0.584 +- 0.211: not a candidate.
#   rslam bench configs/bench/mine_train_same_anchored.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_same_anchored
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=800.0, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: same_anchored, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=800.0, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.along_axis_prior=anchored, nodes.loops.params.anchor_max_path_m=800.0, nodes.loops.params.anchor_prior_rescaled=true, nodes.loops.params.anchor_min_translation_fraction=0.2, nodes.loops.params.anchor_max_yaw_disagreement_deg=2.5, nodes.loops.params.anchor_deferred=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: same_anchored_fixed, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=800.0, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.along_axis_prior=anchored, nodes.loops.params.anchor_max_path_m=800.0, nodes.loops.params.anchor_prior_rescaled=true, nodes.loops.params.anchor_min_translation_fraction=0.2, nodes.loops.params.anchor_max_yaw_disagreement_deg=2.5, nodes.loops.params.anchor_deferred=true, nodes.loops.params.reanchor_on_estimate=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
