# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o]
coefficients: [-46.626339461020045, 26.991974491719326, 11.251682319783862]
intercept: 9.6780133189906117
mean: [0.72473290493101561, 0.37203127936116559, 0.66503161433857716]
std: [0.10283629544051974, 0.078362984122348503, 0.15324248191040218]
standardized:
  coefficients: [-4.7948800201234212, 2.1151716685254374, 1.7242357243510706]
  intercept: -6.589045865105116
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 (14859 samples, training AUROC 0.999998)"
  samples: 14859
  positives: 1143
  negatives: 13716
  date_utc: "2026-12-24T17:59:40Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101]}
