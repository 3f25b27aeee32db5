# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-21.12088193009567, -243.49657041648942, 0.11245996240847554]
intercept: 6.4361210454579609
mean: [0.097612099067533625, 0.0098179217197465821, 0.078646748238660594]
std: [0.19460280588129475, 0.010857794281207542, 1.7023109772790284]
standardized:
  coefficients: [-4.1101828862841536, -2.6438356697618084, 0.19144182851233479]
  intercept: 1.9926817690783953
training:
  origin: "rslam train loops configs/radar4d/ti_indoor_tbv.yaml --seeds 101,102,103,104,105,106,107,108,109,110 (3585 candidates, 2787 true; training AUROC 0.999864)"
  samples: 3585
  positives: 2787
  negatives: 798
  date_utc: "2026-12-24T10:39:00Z"
  data: {source: sim, world: indoor, radar: 4d, radar_profile: ti_iwr6843, radar_detection_model: independent, seeds: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]}
