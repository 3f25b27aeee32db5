# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o]
coefficients: [-35.942424324549215, 34.840404110305307, 2.5692984140019117]
intercept: 3.7961511884654744
mean: [0.84607069181615946, 0.56093976196642126, 0.74640169703154613]
std: [0.15529212620965183, 0.073417225280909007, 0.16940640871227855]
standardized:
  coefficients: [-5.5815754944887566, 2.5578857974441931, 0.43525561722621692]
  intercept: -5.1525839405157683
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 (14924 samples, training AUROC 0.953332)"
  samples: 14924
  positives: 1148
  negatives: 13776
  date_utc: "2026-12-14T00:41:54Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
