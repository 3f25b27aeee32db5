# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-21.339414563097279, -15.552949067235506, 0.53271616429538315]
intercept: 0.100199889249728
mean: [0.053887047693096678, 0.072461041782462959, 1.7720451467361089]
std: [0.13188391670618943, 0.036638273652891649, 2.5537878288583116]
standardized:
  coefficients: [-2.8143255727983671, -0.56983320403486037, 1.3604440566136342]
  intercept: -1.2327039597286178
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=/work/main/models/radar4d/mine/alignment_cfear.yaml --set nodes.loops.params.direction=same (154 candidates, 78 true; training AUROC 0.882085)"
  samples: 154
  positives: 78
  negatives: 76
  date_utc: "2026-12-15T05:46:43Z"
