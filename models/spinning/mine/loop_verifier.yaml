# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [12.580424609430583, 4.3292267127830657, 2.0086421273593715]
intercept: -8.8928584591612516
mean: [0.18131374620631341, 0.11485114730877798, 0.0055791162195249306]
std: [0.2015847093166053, 0.059712158896151522, 2.1245423160731485]
standardized:
  coefficients: [2.5360212379715317, 0.25850747337116614, 4.267445197422175]
  intercept: -6.1034314415643793
training:
  origin: "rslam train loops configs/spinning/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 --set nodes.odom.params.degeneracy_threshold=0.05 --set nodes.loops.params.alignment_classifier.params.model=models/spinning/mine/alignment_cfear.yaml (802 candidates, 38 true; training AUROC 0.989150)"
  samples: 802
  positives: 38
  negatives: 764
  date_utc: "2026-12-15T06:10:54Z"
