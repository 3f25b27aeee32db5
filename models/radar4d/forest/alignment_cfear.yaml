# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-1.5563646076125657, 0.09583046278060485, -0.015096432869202692]
intercept: 1.2109940806264667
mean: [7.411284239738321, 70.668695652173909, 230.89608695652174]
std: [4.8070751205856448, 35.057405431038404, 21.743861350441414]
standardized:
  coefficients: [-7.4815615838144041, 3.3595673863437003, -0.32825474319418979]
  intercept: -7.0371598751102322
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 (14950 samples, training AUROC 0.999479)"
  samples: 14950
  positives: 1150
  negatives: 13800
  date_utc: "2026-12-14T01:19:22Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
