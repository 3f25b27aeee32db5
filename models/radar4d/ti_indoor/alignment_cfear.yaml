# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-9.4674043866526887, 0.45045806102012825, -0.083515618856570689]
intercept: -0.18483604259963071
mean: [0.32240511673065675, 3.1580283793876025, 6.036893203883495]
std: [0.53556053097652578, 3.0947884588240226, 3.0394809946354284]
standardized:
  coefficients: [-5.0703681202852033, 1.3940724084293403, -0.25384413626976282]
  intercept: -2.3187911904826009
training:
  origin: "rslam train alignment configs/radar4d/ti_indoor_sim.yaml --set nodes.data.params.seed=101 --set nodes.train_alignment.params.min_pair_distance_m=0 (6695 samples, training AUROC 0.874344)"
  samples: 6695
  positives: 515
  negatives: 6180
  date_utc: "2026-12-24T10:59:53Z"
  data: {source: sim, world: indoor, radar: 4d, radar_profile: ti_iwr6843, radar_detection_model: independent, seeds: [101]}
