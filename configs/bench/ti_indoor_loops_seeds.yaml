# Issue #20 item 4: loop closure in the real TI bag's regime (19-87 points per scan), with ground
# truth. The real bag's pipeline (configs/real/ti_mmwave_tbv.yaml: 5-keyframe descriptors, 3
# candidates, CFEAR P2D, the 10 deg odometry yaw gate) on its simulated twin
# (configs/radar4d/ti_indoor_tbv.yaml: world indoor, hand-carried, radar_profile ti_iwr6843 fitted
# to the bag), over held-out seeds 201-210, which no model or parameter here was chosen on:
# - forest_models: the models and threshold the real-bag file uses (simulated forest, hugin_a3);
# - ti_models: models/radar4d/ti_indoor/ (indoor TI, training seeds 101-110; threshold 0.98, the
#   larger of the paper's 0.9 and the highest training false candidate's 0.970 rounded up);
# - *_no_gate: the same with the yaw gate off (max_yaw_disagreement_deg 0), as the real bag's 4
#   false loops were measured: what the verifier does on its own. Diagnostic only; not in the rule.
# The rule, written down before this suite was first run: configs/real/ti_mmwave_tbv.yaml switches
# to the TI-indoor models (and their 0.98 threshold; the gate stays) only if, summed over the ten
# seeds, ti_models against forest_models accepts
#   (1) no more false loops under the distance rule (loops.false_positive) and under the overlap
#       rule (loops.overlap_rule.false_positive),
#   (2) no more dangerous failures under either rule (loops.dangerous_failures,
#       loops.overlap_rule.dangerous_failures),
#   (3) no more wrong edges (loops.edge_error.*.wrong: constrained translation > 2 m or rotation
#       > 5 deg against ground truth; neither truth rule looks at the registration, and in a
#       20 x 12 m building nearly every candidate is within 6 m), and
#   (4) no more accepted loops whose yaw contradicts the odometry by > 15 deg (loops.csv
#       yaw_disagreement_deg).
# If ti_models exceeds forest_models in any of (1)-(4), the real-bag file keeps the forest models.
# All four are "no more than": equal counts (e.g. 0 and 0) adopt the TI models, which were trained
# on a simulated twin of the real bag's sensor and scene. Nothing else (true loops, ATE) enters the rule; they are
# reported.
#   rslam bench configs/bench/ti_indoor_loops_seeds.yaml -j 2
rslam_suite: 1
name: ti_indoor_loops_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 2000, time_limit: "00:20:00" }
pipelines:
  - name: forest_models
    config: ../radar4d/ti_indoor_tbv.yaml
    set:
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/forest/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=models/radar4d/forest/loop_verifier.yaml
      - nodes.loops.params.threshold=0.9
  - { name: ti_models, config: ../radar4d/ti_indoor_tbv.yaml }
  - name: forest_models_no_gate
    config: ../radar4d/ti_indoor_tbv.yaml
    set:
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/forest/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=models/radar4d/forest/loop_verifier.yaml
      - nodes.loops.params.threshold=0.9
      - nodes.loops.params.max_yaw_disagreement_deg=0
  - name: ti_models_no_gate
    config: ../radar4d/ti_indoor_tbv.yaml
    set: [nodes.loops.params.max_yaw_disagreement_deg=0]
sequences:
  - { name: indoor_ti }
