# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-2.2759276828929473, 0.12816738424608057, -0.061197580826938949]
intercept: 2.1439211277125922
mean: [2.7363467239840844, 28.507705826686493, 62.309753954305798]
std: [2.5264885356750226, 14.686986027550402, 7.8488892865556519]
standardized:
  coefficients: [-5.7501051988544498, 1.8823925816098688, -0.48033303651568471]
  intercept: -4.2432542486583626
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 (14794 samples, training AUROC 0.930072)"
  samples: 14794
  positives: 1138
  negatives: 13656
  date_utc: "2026-12-24T18:17:23Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101]}
