# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o, C_f, C_o, C_a]
coefficients: [-38.552302853437162, 37.719713022768886, 3.0878526080100568, -1.1679439602303787, 0.012135460168092841, 0.010309898745846192]
intercept: 3.4756925527165112
mean: [0.84469967089274489, 0.56446653843667483, 0.7432044973339792, 2.7363467239840844, 28.507705826686493, 62.309753954305798]
std: [0.15122474946018483, 0.066300291224419425, 0.17041035147027314, 2.5264885356750226, 14.686986027550402, 7.8488892865556519]
standardized:
  coefficients: [-5.8300623401242033, 2.500827958311103, 0.52620204821939331, -2.9507970258329363, 0.17823333392667401, 0.080921253811745725]
  intercept: -7.710541440257094
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 (14794 samples, training AUROC 0.961096)"
  samples: 14794
  positives: 1138
  negatives: 13656
  date_utc: "2026-12-24T18:17:23Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101]}
