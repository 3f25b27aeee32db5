# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-54.14706260012467, 6.4535588002119484, 0.25424701854994519]
intercept: 4.1356470115200263
mean: [0.040319479175570369, 0.14198745980114919, -15.808129725952146]
std: [0.11314041770110492, 0.095208603651249765, 7.2491378472756285]
standardized:
  coefficients: [-6.1262212798659812, 0.61443432194941439, 1.8430716847273965]
  intercept: -1.1503797823586541
training:
  origin: "rslam train loops configs/radar4d/tbv_mine.yaml --node loops_opposite --set nodes.loops_opposite.params.opposite_edge=candidate --set nodes.loops.params.verifier=none --seeds 101,102,103,104,105,106,107,108,109,110 (12802 candidates, 8843 true; training AUROC 0.935363)"
  samples: 12802
  positives: 8843
  negatives: 3959
  date_utc: "2026-12-20T02:03:42Z"
