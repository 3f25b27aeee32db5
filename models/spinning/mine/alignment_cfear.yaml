# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-0.71958980824674879, 0.019833317429672672, -0.0052328227196288763]
intercept: 1.6644729729410352
mean: [10.054203059080718, 83.930897198919382, 114.50184842883549]
std: [6.6188168794107618, 20.01864769801962, 11.138764981266778]
standardized:
  coefficients: [-4.7628331690755346, 0.39703619430760922, -0.058287182462579315]
  intercept: -4.504968826011253
training:
  origin: "rslam train alignment configs/spinning/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 --set nodes.odom.params.degeneracy_threshold=0.05 --set nodes.odom.params.surface_radius_m=0.75 (7033 samples, training AUROC 0.950060)"
  samples: 7033
  positives: 541
  negatives: 6492
  date_utc: "2026-12-15T09:41:28Z"
  data: {source: sim, world: mine, radar: spinning, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: the simulator's spinning (Navtech-like) radar, polar port only"}
