# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-2.2656848742224653, 0.12368763916039283, -0.05473250865959977]
intercept: 1.8629436240509332
mean: [2.6759537269722542, 27.813464894616725, 60.232547993019196]
std: [2.5072093807064819, 14.460631208321796, 7.7686203693551379]
standardized:
  coefficients: [-5.6805463703753505, 1.7886013349264216, -0.42519608163887324]
  intercept: -4.0564209042014108
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 (14898 samples, training AUROC 0.926747)"
  samples: 14898
  positives: 1146
  negatives: 13752
  date_utc: "2026-12-14T01:21:31Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
