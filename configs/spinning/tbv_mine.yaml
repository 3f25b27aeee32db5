# TBV SLAM for spinning radar in the simulated mine, with the mine's models (seed 101,
# scripts/train-spinning-models.sh) and CFEAR odometry that keeps the motion prior along tunnel
# axes where less than 5 % of the registration's constraint lies (degeneracy_threshold, chosen
# on seed 101). Half route, held-out seed 202:
#   build/bin/rslam run configs/spinning/tbv_mine.yaml --out runs/spinning_mine
include: tbv.yaml
pipeline: spinning_tbv_mine
nodes:
  - name: data
    params: { world: mine, seed: 202, route_length_scale: 0.5 }
  - name: odom
    params: { degeneracy_threshold: 0.05 }
  - name: loops
    params:
      alignment_classifier: { params: { model: ../../models/spinning/mine/alignment_cfear.yaml } }
      verifier: { params: { model: ../../models/spinning/mine/loop_verifier.yaml } }
