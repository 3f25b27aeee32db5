# Training seeds 101-110 (session 26): why TBV's loop weight drifts less in the mine
# (configs/bench/mine_train_loop_weight.yaml: SLAM t_rel 0.663 -> 0.537 %) but is not lower in SLAM ATE on
# every seed (4 of 10 higher there, 101: 0.419 -> 0.726 m). The loop edges' Cauchy loss acts on the
# whitened residual (loop_loss_scale 0.1): under the measured information x 1e-2 that is centimetres of
# disagreement, under TBV's odometry information x 2e-6 metres. So the two weights also differ in how
# much a loop that disagrees with the others is believed. Rows: the file (measured, loss 0.1), the
# measured information with the loss ten times wider, with no loss, and TBV's weight with a loss ten
# times narrower (0.7 m). file and tbv_loop_information are mine_train_loop_weight.yaml's rows.
# Result (session 26): the same loops in every row (4 063-4 065 edges, 0 false, 0 / 0 dangerous). SLAM ATE
# mean +- sd (paired median against file): file 0.705 +- 0.127; measured_loss_1 2.303 +- 0.958 (+1.441,
# 10 of 10 higher); measured_no_loss 2.420 +- 1.002 (+1.541); tbv_loop_information 0.650 +- 0.135
# (-0.091, 4 of 10 higher); tbv_loss_0.01 0.712 +- 0.193 (-0.041, 3 of 10 higher). SLAM t_rel 0.663 /
# 1.822 / 1.903 / 0.537 / 0.558 %. The measured information is believed only under the tight loss; a
# narrower loss does not make TBV's weight better.
#   rslam bench configs/bench/mine_train_loop_loss.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_loop_loss
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv_mine.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: tbv_loop_information
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry, nodes.graph.params.loop_information_scale=2e-6]
  - name: measured_loss_1
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_loss_scale=1.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: measured_no_loss
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_loss=none, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: tbv_loss_0.01
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry, nodes.graph.params.loop_information_scale=2e-6, nodes.graph.params.loop_loss_scale=0.01]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
