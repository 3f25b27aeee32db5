# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-15.863688989931322, -19.643150258955476, 0.84528798597208876]
intercept: -0.66958761075139162
mean: [0.080284409891939107, 0.078530016737723321, 1.0574602520897061]
std: [0.16273864418401296, 0.035663813604369814, 2.4274832934098742]
standardized:
  coefficients: [-2.5816352379782774, -0.70054964943801667, 2.0519224640673257]
  intercept: -2.5919129919002222
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=/work/main/models/radar4d/mine/alignment_cfear.yaml (337 candidates, 70 true; training AUROC 0.881862)"
  samples: 337
  positives: 70
  negatives: 267
  date_utc: "2026-12-13T22:47:11Z"
