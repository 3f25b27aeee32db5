# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o, C_f, C_o, C_a]
coefficients: [-26.900367315584031, 24.163978567106835, 3.795863335045397, -1.3790232100936981, 0.016611539150201377, 0.0071117671127058401]
intercept: 2.7579798591316926
mean: [0.84607069181615946, 0.56093976196642126, 0.74640169703154613, 2.66867062277435, 27.727083891718038, 60.089285714285715]
std: [0.15529212620965183, 0.073417225280909007, 0.16940640871227855, 2.5065162682891926, 14.535650617811113, 7.8233211518635901]
standardized:
  coefficients: [-4.1774152362576684, 1.7740522581443394, 0.64304357555265323, -3.4565441104482395, 0.24145952931141815, 0.055637638079959452]
  intercept: -6.4060854884449689
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 (14924 samples, training AUROC 0.952748)"
  samples: 14924
  positives: 1148
  negatives: 13776
  date_utc: "2026-12-14T00:41:54Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
