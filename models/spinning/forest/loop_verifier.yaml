# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-23.581324103309655, -18.637011340454787, 1.2383651608238588]
intercept: 2.3853773872845103
mean: [0.024900424671658053, 0.14823979974512533, 4.7593242182158546]
std: [0.10259777924578879, 0.061363240542773041, 4.0286656188921004]
standardized:
  coefficients: [-2.4193914846747622, -1.1436274098827162, 4.9889591470448664]
  intercept: 4.9292268747392098
training:
  origin: "rslam train loops configs/spinning/tbv.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 --set nodes.loops.params.alignment_classifier.params.model=models/spinning/forest/alignment_cfear.yaml (657 candidates, 564 true; training AUROC 0.999276)"
  samples: 657
  positives: 564
  negatives: 93
  date_utc: "2026-12-13T23:25:28Z"
  data: {source: sim, world: forest, radar: spinning, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: the simulator's spinning (Navtech-like) radar, polar port only"}
