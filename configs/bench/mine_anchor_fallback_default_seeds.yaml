# Held-out seeds 201-210 (session 25; seen in earlier sessions): loop.tbv anchor_fallback_after_m 200 with the
# estimate fed back to loops_opposite, as chosen on the training seeds
# (configs/bench/mine_train_anchor_fallback.yaml: with anchors the fallback closed 2 more opposite
# loops, both true, and changed nothing else; with anchors withheld opposite recall 0.009 -> 0.518,
# 0 false opposite loops under either rule, 0 / 0 dangerous, SLAM ATE 1.254 -> 0.934 m).
# Rows as in the training suite: file (tbv_mine.yaml as shipped), fallback, no_anchors (no loop can
# become an anchor: every seed is seed 389's case), no_anchors_fallback.
# The check before the file changes (rule M's last clause, written in
# configs/bench/mine_anchor_fallback_fresh_seeds.yaml before either suite was run): rows file and
# fallback must meet its part (1) here too. (Rows no_anchors and no_anchors_fallback taken out before
# the run, for time: the anchor-less case has its fresh seeds 391-400 and the training seeds.)
# Result (session 25): the fallback was never reached on these seeds — every run equal to the file's
# (SLAM ATE 0.752 +- 0.192 m, opposite recall 0.706, 0 false, 0 / 0 dangerous in both rows): (1) holds,
# and anchor_fallback_after_m 200 went into tbv_mine.yaml.
#   rslam bench configs/bench/mine_anchor_fallback_default_seeds.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_anchor_fallback_default_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv_mine.yaml, set: ["nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: fallback
    config: ../radar4d/tbv_mine.yaml
    set:
      - "nodes.loops_opposite.feedback=[graph.estimate]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=200.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
