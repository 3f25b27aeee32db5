# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-47.982677681605473, 3.2057244401168998, 0.19903996186419096]
intercept: 3.4893961854259037
mean: [0.044133279674169183, 0.14960532815195299, -15.95982863237268]
std: [0.12610234845160892, 0.10311764449444193, 7.7397569431003435]
standardized:
  coefficients: [-6.0507283406470522, 0.33056675316311834, 1.5405209267927995]
  intercept: -1.3252869737299631
training:
  origin: "rslam train loops configs/radar4d/tbv_mine.yaml --node loops_opposite --set nodes.data.params.seed=101 --set nodes.loops_opposite.params.opposite_edge=candidate --set nodes.loops.params.verifier=none (1230 candidates, 800 true; training AUROC 0.915616)"
  samples: 1230
  positives: 800
  negatives: 430
  date_utc: "2026-12-15T06:32:19Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
