# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-22.508364696728762, 2.9552595111442348, 0.44780733173712589]
intercept: 11.235373571786049
mean: [0.03981237994194909, 0.14248139941684101, -16.045870872191021]
std: [0.11308284534445298, 0.097209835678329734, 7.681308284751335]
standardized:
  coefficients: [-2.5453099239567241, 0.2872802914651521, 3.4397461672447744]
  intercept: 3.5748728947213593
training:
  origin: "rslam train loops configs/radar4d/tbv_mine.yaml --node loops_opposite --label across_axis --set nodes.loops_opposite.params.opposite_edge=candidate --set nodes.loops.params.verifier=none --seeds 101,102,103,104,105,106,107,108,109,110 (12197 candidates, 10393 true; training AUROC 0.992649)"
  samples: 12197
  positives: 10393
  negatives: 1804
  date_utc: "2026-12-24T01:32:22Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
