# Place recognition: every candidate recorded without a verifier, with and without odometry
# coupling, ScanContext (descriptor.scancontext) and the yaw-invariant polar Fourier descriptor
# (descriptor.polar_fourier, issue #14), on forest and mine, seed 202. Then per job:
#   scripts/retrieval_report.py runs/bench/retrieval/jobs/<job>
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: retrieval
pipelines:
  - { name: coupling_odometry, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.coupling=odometry, nodes.loops.params.candidates=3] }
  - { name: coupling_none, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.coupling=none, nodes.loops.params.candidates=3] }
  - { name: polar_fourier_odometry, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.descriptor=descriptor.polar_fourier, nodes.loops.params.coupling=odometry, nodes.loops.params.candidates=3] }
  - { name: polar_fourier_none, config: ../radar4d/collect_loops.yaml, set: [nodes.loops.params.descriptor=descriptor.polar_fourier, nodes.loops.params.coupling=none, nodes.loops.params.candidates=3] }
sequences:
  - name: forest_seed202
    set: [nodes.data.params.world=forest, nodes.data.params.seed=202]
  - name: mine_seed202
    set:
      - nodes.data.params.world=mine
      - nodes.data.params.seed=202
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml
