# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-2.2926562247758864, 0.054599226509676586, -0.0071160894763595984]
intercept: 1.854508094455702
mean: [3.12479862991573, 26.249153362360911, 39.081761006289305]
std: [2.0531626711476934, 8.0306626741404958, 4.0110725471526196]
standardized:
  coefficients: [-4.7071961784842458, 0.43846797036820201, -0.028543151141707645]
  intercept: -4.1545067736874319
training:
  origin: "rslam train alignment configs/spinning/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5 --set nodes.odom.params.degeneracy_threshold=0.05 (6201 samples, training AUROC 0.947345)"
  samples: 6201
  positives: 477
  negatives: 5724
  date_utc: "2026-12-15T06:07:15Z"
