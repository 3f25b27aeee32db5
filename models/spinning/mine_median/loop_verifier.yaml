# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-8.3249354629070158, 1.0213679078201778, 1.5519016576908971]
intercept: -2.0119526715606582
mean: [0.067345189199503122, 0.095889256486647603, 0.39253260911515464]
std: [0.1376424724409934, 0.062917963532630447, 2.9045988739878625]
standardized:
  coefficients: [-1.1458647000262276, 0.064262388777629006, 4.5076518074688767]
  intercept: -1.865486809320043
training:
  origin: "rslam train loops configs/spinning/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 --set nodes.odom.params.degeneracy_threshold=0.05 --set nodes.odom.params.surface_radius_m=0.75 --set nodes.odom.params.speed_median_scans=8 --set nodes.loops.params.alignment_classifier.params.model=models/spinning/mine/alignment_cfear.yaml (683 candidates, 259 true; training AUROC 0.940164)"
  samples: 683
  positives: 259
  negatives: 424
  date_utc: "2026-12-24T13:21:03Z"
  data: {source: sim, world: mine, radar: spinning, seeds: [101]}
