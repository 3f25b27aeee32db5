# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-0.80215283797805337, 0.010403085521861078, 0.010305118975613791]
intercept: 0.84093344289318406
mean: [10.07178775936508, 84.585948347681196, 114.76985559566786]
std: [6.7071139785646015, 20.292129552999615, 10.765837681758809]
standardized:
  coefficients: [-5.3801305125478676, 0.21110075916053961, 0.11094323818267068]
  intercept: -5.1755078204581118
training:
  origin: "rslam train alignment configs/spinning/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 --set nodes.odom.params.degeneracy_threshold=0.05 --set nodes.odom.params.surface_radius_m=0.75 --set nodes.odom.params.speed_median_scans=8 (7202 samples, training AUROC 0.958277)"
  samples: 7202
  positives: 554
  negatives: 6648
  date_utc: "2026-12-24T13:19:15Z"
  data: {source: sim, world: mine, radar: spinning, seeds: [101]}
