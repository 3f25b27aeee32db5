# Seed 389 (session 25; seen in session 24, where it closed no opposite-direction loop): the shipped
# tbv_mine.yaml before and after anchor_fallback_after_m, and with anchor_fallback_at_end. A measurement
# on a seen seed after the decision (rule M, configs/bench/mine_anchor_fallback_fresh_seeds.yaml), not a
# choice: nothing was set by it.
# Result (session 25): before = session 24's run (trajectory equal): 0 opposite loops, SLAM ATE 1.227 m;
# tbv_mine: 212 opposite loops (recall 0.499), 0 false, 0 / 0 dangerous, SLAM ATE 0.688 m; at_end: 327
# (0.769), 0 false, 0 / 0, 0.645 m.
#   rslam bench configs/bench/mine_anchor_fallback_seen_seeds.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_anchor_fallback_seen_seeds
seeds: [389]
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: before, config: ../radar4d/tbv_mine.yaml, set: ["nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: at_end, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_fallback_at_end=true, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
