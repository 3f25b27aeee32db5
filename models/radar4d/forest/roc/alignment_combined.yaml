# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o, C_f, C_o, C_a]
coefficients: [-36.71321991019456, 20.078281569674601, 6.3020844187375555, -0.43969607650185238, 0.038504828617402086, 0.0020186896989844833]
intercept: 7.8545274569274763
mean: [0.72456948653190834, 0.37146169937358081, 0.6670012203174821, 7.3952646300948119, 70.61705685618729, 230.69695652173914]
std: [0.10438361115026094, 0.080111579331165847, 0.15196938653724087, 4.8113241025813336, 35.072275733364783, 21.697748617888088]
standardized:
  coefficients: [-3.8322584711797667, 1.608502846802472, 0.9577239030214505, -2.1155203306838084, 1.350451966335481, 0.043801021626085491]
  intercept: -7.1518064532361887
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 (14950 samples, training AUROC 0.999868)"
  samples: 14950
  positives: 1150
  negatives: 13800
  date_utc: "2026-12-13T23:07:17Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
