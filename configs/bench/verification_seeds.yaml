# Loop verification's precision-recall (the paper's Fig. 3, right) over seeds 201-210, for the
# shipped 4D files of each world (session 18, issue #17: before, one seed of Table I's runs):
# forest configs/radar4d/tbv.yaml (Table I), mine configs/radar4d/tbv_mine.yaml and
# tbv_mine_reach.yaml (two verifiers each: loops, same direction, and loops_opposite). Each
# world's files as shipped; the tables per node and truth rule come from
#   rslam bench configs/bench/verification_seeds.yaml -j 2
#   scripts/verification_pr.py OUT/jobs/* --over-seeds --node loops [--overlap]
#   scripts/verification_pr.py OUT/jobs/tbv_mine* --over-seeds --node loops_opposite [--overlap]
rslam_suite: 1
name: verification_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_forest, config: ../radar4d/tbv.yaml, set: [nodes.data.params.world=forest] }
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: shipped, set: [] }
