# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-2.2310288077691349, 0.12381994672682288, -0.057717270572537928]
intercept: 2.0126119945538501
mean: [2.66867062277435, 27.727083891718038, 60.089285714285715]
std: [2.5065162682891926, 14.535650617811113, 7.8233211518635901]
standardized:
  coefficients: [-5.592110001695179, 1.7998034851370821, -0.45154074369796993]
  intercept: -3.9762925550222126
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 (14924 samples, training AUROC 0.925240)"
  samples: 14924
  positives: 1148
  negatives: 13776
  date_utc: "2026-12-14T00:41:54Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
