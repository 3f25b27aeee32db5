# Seeds 251-260, never used before: the Doppler odometry's non-holonomic constraint
# (odometry.doppler_imu nonholonomic_max_off_axis_mps 0.5) on tbv_mine_reach.yaml. Why: in a
# tunnel most rays are nearly perpendicular to a sideways velocity, so RANSAC's wide inlier band
# (0.5 m/s) holds a second consensus that slides the vehicle sideways at junction turns, and the
# motion prior then locks onto it (training seed 110: +8 % speed for 10 s; odometry-only,
# configs/radar4d/odometry.yaml with calibrate_scale false). 0.5 m/s was chosen on training seeds
# 101-110 (0.2 and 0.5 both remove seed 110's episode, t_rel 0.885 -> 0.877 % mean; 0.5 rejects 1
# scan of ~121 000, 0.2 13). The rule, written down before this suite was first run:
# tbv_mine_reach.yaml gets nonholonomic_max_off_axis_mps: 0.5 if, summed over these ten seeds, it
# accepts no more false opposite-direction loops, has no more dangerous failures under either truth
# rule, closes a share of the opposite opportunities at most 0.02 below the row without it, its
# mean odometry t_rel is at most 0.01 percentage points higher, and the paired median SLAM ATE
# difference is at most +0.02 m. Nothing is tuned on these seeds.
#   rslam bench configs/bench/mine_nhc_fresh_seeds.yaml -j 2
rslam_suite: 1
name: mine_nhc_fresh_seeds
seeds: 251-260
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: nonholonomic
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0.5, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
