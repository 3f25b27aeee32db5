# The mine's own pipeline (configs/radar4d/tbv_mine.yaml) over the ten TRAINING seeds 101-110:
# where the mine's choices are made (docs/results.md). Compare a candidate change here with
# `--set` rows or a copied pipeline entry; evaluate it afterwards on mine_seeds.yaml (201-210).
#   rslam bench configs/bench/mine_train_seeds.yaml -j 2
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_train_seeds
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
  # The same mine with its route scaled to 30 % (shorter tunnels, more junction turns per metre).
  - { name: short_mine, set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.3] }
