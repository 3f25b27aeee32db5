# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-1.574433710860534, 0.095071000253032209, -0.013462271433118114]
intercept: 0.74328449079415204
mean: [7.4050641409822173, 74.035870516185483, 236.10936132983377]
std: [4.7264674266228619, 35.22653165259112, 22.76830558335778]
standardized:
  coefficients: [-7.4415096497592712, 3.3490215996569375, -0.30651310983534108]
  intercept: -7.0554021693974063
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 (14859 samples, training AUROC 0.999365)"
  samples: 14859
  positives: 1143
  negatives: 13716
  date_utc: "2026-12-24T17:59:40Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101]}
