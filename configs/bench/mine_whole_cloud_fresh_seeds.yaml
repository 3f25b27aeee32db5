# Seeds 321-330, never used before (session 22): the default mine file against an 800 m anchored
# prior re-integrated with the newest scale estimate, judged under the corrected overlap rule
# (whole-cloud match side; framework/src/run_metrics.cpp, docs/architecture.md).
# Training seeds 101-110 (configs/bench/mine_train_whole_cloud_truth.yaml), under that rule:
#   tbv_mine.yaml as shipped:   SLAM ATE 0.861 +- 0.269 m (30.5 % of odometry), opposite 3 376 true / 0 false,
#                               recall 0.415, dangerous 2 / 1 (same-direction), wrong edges 5 of 2 789
#   + anchor_max_path_m 800, anchor_prior_rescaled (= tbv_mine_reach.yaml with calibrate_scale and
#     anchor_prior_rescaled, session 21's best map, then ruled out by 5 false opposite loops that
#     the thinned rule made false): SLAM ATE 0.705 +- 0.127 m (26.0 %), paired median -0.032 m (p 0.38),
#                               opposite 5 846 / 0, recall 0.712, dangerous 2 / 1, wrong edges 8 of 4 064
#   tbv_mine_reach.yaml:        SLAM ATE 1.023 +- 0.147 m, opposite 5 954 / 0, recall 0.727,
#                               dangerous 0 / 0, wrong edges 12 of 4 134
# Rule G, written before this suite was run. Row tbv_mine_800m_rescaled's two settings go into
# tbv_mine.yaml if, against row tbv_mine, it (1) accepts no false loop of either direction under
# the overlap rule, (2) has no more dangerous failures under either truth rule, (3) closes a larger
# share of the opposite-direction opportunities, (4) has a paired median SLAM ATE difference below
# 0, and (5) has a share of wrong loop edges (loops.edge_error same + opposite: constrained
# translation > 2 m or rotation > 5 deg, over all accepted edges, summed over the seeds) at most
# 1.5 x the shipped row's (training: 1.10 x). Otherwise tbv_mine.yaml stays as it is. Row
# tbv_mine_reach is measured, not decided on (its training map is worse than the shipped one).
# Counts: scripts/loop_counts.py OUT; paired: OUT/summary.md (against the first row, tbv_mine).
#   rslam bench configs/bench/mine_whole_cloud_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_whole_cloud_fresh_seeds
seeds: 321-330
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_800m_rescaled, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=800.0, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
