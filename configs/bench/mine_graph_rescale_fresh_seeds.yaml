# Seeds 311-320, never used before (session 21): the default mine file with the pose graph's
# odometry edges re-integrated with the newest Doppler scale estimate (optimizer.ceres_pose_graph
# rescale_odometry) against the file as shipped.
# Training seeds 101-110 (configs/bench/mine_train_rescaled_prior.yaml, rows tbv_mine and
# tbv_mine_graph_rescaled): SLAM ATE 0.899 +- 0.234 -> 0.861 +- 0.269 m, paired median -0.078 m
# (lower on 7 of 10, Wilcoxon p 0.38), SLAM t_rel paired median -0.033 points (p 0.014), the same
# loops accepted. The forest (configs/bench/forest_train_rescale_odometry.yaml): -0.006 m, nothing to
# decide there.
# Rule, written before this suite was run: rescale_odometry: true goes into tbv_mine.yaml's graph
# node if the second row (a) has a paired median SLAM ATE difference below 0, (b) accepts no more
# false loops of either direction under the overlap rule, and (c) has no more dangerous failures
# under either truth rule than the first row. Otherwise the file stays as it is.
# Result (session 21): SLAM ATE 1.167 +- 0.350 -> 1.076 +- 0.323 m, paired median -0.058 m (lower on
# 7 of 10, p 0.064), the same 2 771 loops, none false or dangerous in either row: the rule held and
# tbv_mine.yaml sets it; the first row pins it off (the file as shipped before).
#   rslam bench configs/bench/mine_graph_rescale_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_graph_rescale_fresh_seeds
seeds: 311-320
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_graph_rescaled, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
