# Seeds 381-390, never used before (session 24): tbv_mine.yaml as shipped (the consistency check
# with contenders, consistency_min_loops 2) against the same file with consistency_min_loops 1.
# Why: the one dangerous same-direction loop the shipped file keeps on the seeds seen so far is seed
# 346's (609 -> 6, 7.0 m apart: the second loop of its revisit, one loop to compare with, below
# min 2; configs/bench/mine_contenders_seen_seeds.yaml). Session 23 adopted min 1 for the check alone
# under rule J (seeds 351-360, identical rows) before the check came out; with contenders a right
# second loop rejected by one wrong first one is accepted late when a third agrees with it, so one
# loop's veto is no longer final. Training seeds 101-110: row shipped_min1 of
# configs/bench/mine_train_contenders.yaml (run with this suite, before it).
# Rule L, written before this suite was run: consistency_min_loops 1 goes into tbv_mine.yaml if,
# against tbv_mine, on these seeds and on the training seeds
#   (1) no more loops of either direction are accepted false, under either truth rule;
#   (2) no more dangerous failures under either truth rule;
#   (3) same-direction recall (loops.by_direction.same) falls by at most 0.02;
#   (4) opposite-direction recall falls by at most 0.02;
#   (5) the paired median SLAM ATE difference is at most +0.02 m;
# and then the same five hold on seeds 201-210 (row contenders_min1 of
# configs/bench/mine_contenders_strict_default_seeds.yaml).
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
# Result (session 24): rule L holds here and on training, with nothing to show — on 381-390 the check
# rejected no candidate in either row (the same runs: false 0 / 0, dangerous 0 / 0, same-direction
# 1 013 true, recall 0.669, opposite 4 880, 0.628, SLAM ATE 0.779 ± 0.223 m, 34.2 ± 17.4 % of
# odometry); on training shipped_min1 = shipped_session24 (seed 103's loop rejected, nothing else).
#   rslam bench configs/bench/mine_contenders_min1_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_contenders_min1_fresh_seeds
seeds: 381-390
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_min_loops=2, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_min_loops=1, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
