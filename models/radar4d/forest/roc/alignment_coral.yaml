# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o]
coefficients: [-45.640724373411835, 26.74581876246069, 11.564120253364807]
intercept: 8.9698784485813245
mean: [0.72456948653190834, 0.37146169937358081, 0.6670012203174821]
std: [0.10438361115026094, 0.080111579331165847, 0.15196938653724087]
standardized:
  coefficients: [-4.7641436256104583, 2.1426497815658534, 1.7573922607467323]
  intercept: -6.4516681660721584
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 (14950 samples, training AUROC 0.999855)"
  samples: 14950
  positives: 1150
  negatives: 13800
  date_utc: "2026-12-13T23:07:17Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
