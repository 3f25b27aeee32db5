# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-3.1422316388391618, 0.14009524600166584, 0.022468434341647341]
intercept: -1.5819042085086892
mean: [4.4381819125327526, 39.119309262166404, 94.924860853432278]
std: [2.3190419860679117, 17.017038521336598, 7.2819836214463534]
standardized:
  coefficients: [-7.2869671004189991, 2.3840061978664746, 0.16361477087541873]
  intercept: -7.9144575750190063
training:
  origin: "rslam train alignment configs/spinning/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 (7007 samples, training AUROC 0.999359)"
  samples: 7007
  positives: 539
  negatives: 6468
  date_utc: "2026-12-13T23:23:15Z"
  data: {source: sim, world: forest, radar: spinning, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: the simulator's spinning (Navtech-like) radar, polar port only"}
