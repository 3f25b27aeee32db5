# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-17.344092740790042, -1.6869751427851869, 0.93773998435902584]
intercept: -1.9744046758110694
mean: [0.079556832533258529, 0.077981820430841148, 1.1617062263904223]
std: [0.16218125424861257, 0.036032202355434355, 2.4284952974687748]
standardized:
  coefficients: [-2.8128867145055856, -0.060785429713423621, 2.2772971422643367]
  intercept: -2.3964207715222372
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml --set nodes.loops.params.direction=same --set nodes.loops.params.direction=any (341 candidates, 78 true; training AUROC 0.886175)"
  samples: 341
  positives: 78
  negatives: 263
  date_utc: "2026-12-15T05:48:00Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
