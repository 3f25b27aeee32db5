# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-42.969215217797938, 9.0524870075554649, 0.24105333637145951]
intercept: 3.5112439448768749
mean: [0.040198773591665841, 0.1426636169198959, -16.222598049514378]
std: [0.11164944903006217, 0.096658801752960641, 7.6706196026129385]
standardized:
  coefficients: [-4.7974892043213027, 0.8750025470345556, 1.8490284472461678]
  intercept: -0.83511665490529119
training:
  origin: "rslam train loops configs/radar4d/tbv_mine.yaml --node loops_opposite --set nodes.loops_opposite.params.opposite_edge=candidate --set nodes.loops.params.verifier=none --seeds 101,102,103,104,105,106,107,108,109,110 (12820 candidates, 8824 true; training AUROC 0.915060)"
  samples: 12820
  positives: 8824
  negatives: 3996
  date_utc: "2026-12-24T02:05:27Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
