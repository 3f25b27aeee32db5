# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [C_f, C_o, C_a]
coefficients: [-1.5315128055707738, 0.095159084629803214, -0.014917494801985145]
intercept: 1.129724586250294
mean: [7.3952646300948119, 70.61705685618729, 230.69695652173914]
std: [4.8113241025813336, 35.072275733364783, 21.697748617888088]
standardized:
  coefficients: [-7.3686044748546236, 3.3374456546710531, -0.32367605222212592]
  intercept: -6.917784055385809
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 (14950 samples, training AUROC 0.999108)"
  samples: 14950
  positives: 1150
  negatives: 13800
  date_utc: "2026-12-13T23:07:17Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
