# Training seeds 101-110 (session 20): the reach file (tbv_mine_reach.yaml) with the Doppler scale
# calibrated online under the gate about the prior (calibration_pair_gate: prior, session 19),
# against the reach file as shipped (calibration off) and the default file as shipped.
# Why: the reach file turned calibration off (session 13) because the estimate then wandered
# 0.5-2.6 % between a tunnel's two passes, which the anchored prior carries 800 m; with the prior
# gate the training mine's worst scale error after 200 m is 0.57 +- 0.20 % (<= 0.98 %), so the
# question is open again. The default's low opposite recall (0.19-0.25) comes from the 250 m reach;
# the reach file's 0.68-0.73 from 800 m + anchor_deferred. Also read off these runs, on training
# seeds only: how the facing search's estimated overlap (loops.csv facing_overlap) relates to the
# overlap rule's (gt_overlap) — the reach file's last false opposite loops were placed right but
# estimated at 35-52 % while sharing 24-27 % of their views.
#   rslam bench configs/bench/mine_train_reach_calibration.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_reach_calibration
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach_calibrated, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.calibrate_scale=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  # Added after the rows above were run: they showed the calibrated reach file accepting 14 false
  # opposite loops (seed 110: 12, at 490-760 m of anchor path, candidates from the route's first
  # 200 m, before the scale estimate settled). The default file keeps calibration and its 250 m
  # reach; what loops that wait for an anchor (anchor_deferred, session 14: on the reach file
  # 0.494 -> 0.722 recall on these seeds, no false opposite loop) do there was never measured.
  - { name: tbv_mine_deferred, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  # Added last: the calibrated reach file with the estimate frozen after 200 m (the reasoning said
  # it should not help: the stretch that disagrees is the one before the estimate settled).
  - { name: tbv_mine_reach_calibrated_frozen_200m, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.calibrate_scale=true, nodes.odom.params.calibration_freeze_after_m=200.0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_deferred_400m, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=true, nodes.loops_opposite.params.anchor_max_path_m=400.0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
