# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-7.1888167819421254, -45.896481922629889, 0.71160967394428065]
intercept: 7.8221934626973697
mean: [0.019832319070177025, 0.11647537961065353, 7.2417720941643475]
std: [0.093712040175887981, 0.041410992084489964, 3.7629427741891135]
standardized:
  coefficients: [-0.67367868708645817, -1.9006188496039631, 2.677746480611702]
  intercept: 7.4871274785161184
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=/work/main/models/radar4d/forest/alignment_cfear.yaml (621 candidates, 575 true; training AUROC 1.000000)"
  samples: 621
  positives: 575
  negatives: 46
  date_utc: "2026-12-13T22:44:40Z"
