# Seeds 331-340, never used before (session 22): the mine's default file as shipped after rule G
# (configs/bench/mine_whole_cloud_fresh_seeds.yaml adopted the 800 m anchored prior re-integrated
# with the newest scale estimate), run once as a confirmation of issue #12's mine targets, written
# here before the run: SLAM ATE <= 50 % of odometry (mean and the 95 % interval's top), 0 dangerous
# failures under both truth rules, >= 50 % of the opposite-direction opportunities closed with 0
# false loops (scripts/loop_counts.py OUT). Nothing is chosen on these seeds; a miss is reported.
# Result (session 22): SLAM ATE 0.721 +- 0.231 m, 29.5 +- 13.2 % [20, 39] of odometry; opposite
# 5 894 true / 0 false, recall 0.708; dangerous 0 / 1 (missed by one same-direction loop of seed
# 334, placed 4 m off along a tunnel by the fed-back estimate); docs/results.md "Session 22".
#   rslam bench configs/bench/mine_default_confirm_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_default_confirm_seeds
seeds: 331-340
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=800.0, nodes.loops_opposite.params.anchor_prior_rescaled=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
