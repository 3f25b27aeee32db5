# Training seeds 101-110 (session 22): the mine files under the overlap loop-truth rule with the
# keyframe's whole cloud as the match side (framework/src/run_metrics.cpp; before, both sides were
# the recorder's ~400-point subsample, a 13th of a mine keyframe's points, which labelled facing
# pairs placed right to 0.2 m false: seed 207's pair 998 / 207 shares 26 % of its view thinned,
# 72 % whole). The runs themselves are unchanged (SLAM figures must repeat session 21's rows of
# configs/bench/mine_train_rescaled_prior.yaml to every digit); only the labels, recall and
# dangerous counts move.
#   rslam bench configs/bench/mine_train_whole_cloud_truth.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_whole_cloud_truth
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  # The files as shipped (tbv_mine.yaml = session 21's tbv_mine_graph_rescaled row).
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  # Session 21's best map (0.705 m, 26.0 % of odometry), ruled out then by 5 false opposite loops.
  - { name: tbv_mine_reach_calibrated_rescaled, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.odom.params.calibrate_scale=true, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
