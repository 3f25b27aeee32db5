# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-26.893163714665281, -4.7819406190644491, 2.600295809151612]
intercept: -3.0170291183331019
mean: [0.067414105738697244, 0.10013428124427558, 0.07488672736768423]
std: [0.10862848208182793, 0.064588980382860872, 2.6378213323000885]
standardized:
  coefficients: [-2.9213635527021826, -0.30886066883675928, 6.8591157556706417]
  intercept: -5.1141162441491996
training:
  origin: "rslam train loops configs/spinning/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 --set nodes.odom.params.degeneracy_threshold=0.05 --set nodes.odom.params.surface_radius_m=0.75 --set nodes.loops.params.alignment_classifier.params.model=models/spinning/mine/alignment_cfear.yaml (880 candidates, 230 true; training AUROC 0.986957)"
  samples: 880
  positives: 230
  negatives: 650
  date_utc: "2026-12-15T09:43:50Z"
  data: {source: sim, world: mine, radar: spinning, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: the simulator's spinning (Navtech-like) radar, polar port only"}
