# Seeds 331-340 again (session 23), seen in session 22: the consistency check of the same-direction
# node (consistency_window_m: 20) on the seeds whose one dangerous loop (seed 334, query 646,
# candidate 40: 4.3 m apart in truth sharing 17 % of the view, its edge resting on a fed-back
# estimate 4 m off) is the other example of the failure it targets. A measurement, not a decision:
# the check's settings were chosen on training seeds 101-110 (configs/bench/mine_train_consistency.yaml)
# and decided on by rule H on seeds 341-350 (configs/bench/mine_consistency_fresh_seeds.yaml).
# The first row repeats configs/bench/mine_default_confirm_seeds.yaml's runs.
#   rslam bench configs/bench/mine_consistency_seen_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_consistency_seen_seeds
seeds: 331-340
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=0.0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
