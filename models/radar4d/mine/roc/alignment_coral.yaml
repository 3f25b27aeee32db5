# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [H_j, H_s, H_o]
coefficients: [-46.163084567924344, 46.478194988633298, 2.3171879195745366]
intercept: 4.4540432957171685
mean: [0.84469967089274489, 0.56446653843667483, 0.7432044973339792]
std: [0.15122474946018483, 0.066300291224419425, 0.17041035147027314]
standardized:
  coefficients: [-6.9810008980936837, 3.0815178633317393, 0.39487280779736783]
  intercept: -6.5823687251880667
training:
  origin: "rslam train alignment configs/radar4d/odometry.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 (14794 samples, training AUROC 0.961567)"
  samples: 14794
  positives: 1138
  negatives: 13656
  date_utc: "2026-12-24T18:17:23Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101]}
