# Place recognition over the ten held-out seeds 201-210 (issue #17: configs/bench/retrieval.yaml's
# ScanContext rows, seed 202, with their spread): every candidate recorded without a verifier, with
# and without odometry coupling, full routes of forest and mine. Nothing is chosen on these seeds:
# this is a table. Session 20 added the yaw-invariant polar Fourier descriptor's rows (issue #14's
# comparison, until then seed 202 only: configs/bench/retrieval.yaml). Then:
#   rslam bench configs/bench/retrieval_seeds.yaml -j 2 --out runs/bench/retrieval_seeds
#   scripts/retrieval_report.py --suite runs/bench/retrieval_seeds
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: retrieval_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: coupling_odometry, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.coupling=odometry, nodes.loops.params.candidates=3] }
  - { name: coupling_none, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.coupling=none, nodes.loops.params.candidates=3] }
  - { name: polar_fourier_odometry, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.descriptor=descriptor.polar_fourier, nodes.loops.params.coupling=odometry, nodes.loops.params.candidates=3] }
  - { name: polar_fourier_none, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.descriptor=descriptor.polar_fourier, nodes.loops.params.coupling=none, nodes.loops.params.candidates=3] }
sequences:
  - name: forest
    set: [nodes.data.params.world=forest]
  - name: mine
    set:
      - nodes.data.params.world=mine
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml
