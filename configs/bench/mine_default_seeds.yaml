# The mine's default file as shipped, over the ten held-out seeds 201-210 (the README's headline
# row "mine, tbv_mine.yaml as shipped"): no parameter pinned, so it measures whatever the file says
# now — rerun it when the file changes (session 21: rescale_odometry, anchor_deferred, the
# prior gate, the facing pairs' separation, the non-holonomic odometry; session 22: the 800 m
# reach of the anchored prior, re-integrated with the newest scale estimate, and the whole-cloud
# overlap rule; session 24: reanchor_steps 3 and the consistency check with contenders, min 1 — the
# figures of the README row since are those of row `contenders_min1` of
# configs/bench/mine_contenders_strict_default_seeds.yaml, the same configuration; session 26: the
# loop weight scaled_odometry_observed — the README row's figures since are row tbv_observed of
# configs/bench/mine_loop_weight_default_seeds.yaml, the same configuration by rslam validate --print).
# Evaluation only: nothing is chosen on these seeds.
#   rslam bench configs/bench/mine_default_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_default_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
