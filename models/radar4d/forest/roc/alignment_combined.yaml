# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o, C_f, C_o, C_a]
coefficients: [-37.92773911124587, 21.130156254095873, 6.4972839870032884, -0.43108080035504398, 0.036725977476555587, 0.0037767147220477346]
intercept: 7.6157079578744336
mean: [0.72473290493101561, 0.37203127936116559, 0.66503161433857716, 7.4050641409822173, 74.035870516185483, 236.10936132983377]
std: [0.10283629544051974, 0.078362984122348503, 0.15324248191040218, 4.7264674266228619, 35.22653165259112, 22.76830558335778]
standardized:
  coefficients: [-3.9003481846350359, 1.6558220990424579, 0.99565992384509716, -2.0374893611206284, 1.2937288080502338, 0.085989394892748955]
  intercept: -7.2712178252716422
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 (14859 samples, training AUROC 1.000000)"
  samples: 14859
  positives: 1143
  negatives: 13716
  date_utc: "2026-12-24T17:59:40Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101]}
