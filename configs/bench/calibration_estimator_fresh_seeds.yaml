# Seeds 291-300, never used before (session 19): the Doppler-scale calibration's pair gate about
# the prior's scale (odometry.doppler_imu calibration_pair_gate: prior) against the shipped gate
# about the current estimate, in every file that calibrates: the forest's tbv.yaml, the mine's
# tbv_mine.yaml (whole pipelines, full routes) and the small world's odometry (odometry.yaml).
# Why: on seed 290 (session 18, diagnosed after the fact, nothing tuned on it) the estimate went to
# 1.080 for a true 1.005 within 100 m — its first usable pair was 4.7 % short, the gate then
# followed the estimate and refused the right pairs, though that run's pairs peaked at 1.00-1.01
# like every other seed's (calibration_pairs.csv, new). Training seeds 101-110:
# configs/bench/calibration_estimator_train.yaml (where a first alternative, a consensus
# estimator, failed and was removed).
# Training (estimate -> prior gate, worst scale error after 200 m, mean +- sd): mine 1.172 +- 0.726 ->
# 0.569 +- 0.204 % (seeds above 1 %: 4 -> 0), forest 0.182 +- 0.077 -> 0.206 +- 0.079 % (never above 1 %).
# The rule, written down before this suite was first run (errors from
# scripts/calibration_errors.py OUT/jobs/*; loop counts from scripts/loop_counts.py OUT), for each of
# the two SLAM files on its own world:
#   the prior gate is adopted in it if (a) the mean over seeds of the worst scale error after 200 m
#   is not larger and no more seeds have one above 1 %, (b) the paired median SLAM ATE difference
#   (prior - estimate) is at most +0.02 m and (c) no more loops are false (either truth rule) and
#   no more are dangerous (either rule). Adopted for the forest: set in configs/radar4d/odometry.yaml
#   (and so in tbv.yaml, tbv_mine.yaml, demo.yaml and the small world's odometry); for the mine
#   only: set in tbv_mine.yaml. Otherwise the gate about the estimate stays. The small world's rows
#   are reported, not decided on. Nothing is tuned on these seeds.
#   rslam bench configs/bench/calibration_estimator_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: calibration_estimator_fresh_seeds
seeds: 291-300
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: forest_estimate_gate, config: ../radar4d/tbv.yaml, set: [nodes.odom.params.calibration_pair_gate=estimate] }
  - { name: forest_prior_gate, config: ../radar4d/tbv.yaml, set: [nodes.odom.params.calibration_pair_gate=prior] }
  - { name: mine_estimate_gate, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: mine_prior_gate, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.calibration_pair_gate=prior, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: small_estimate_gate
    config: ../radar4d/odometry.yaml
    set: [nodes.data.params.world=small, nodes.odom.params.calibration_pair_gate=estimate]
  - name: small_prior_gate
    config: ../radar4d/odometry.yaml
    set: [nodes.data.params.world=small, nodes.odom.params.calibration_pair_gate=prior]
sequences:
  - { name: shipped, set: [] }
