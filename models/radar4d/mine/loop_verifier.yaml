# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-17.442990491491475, -4.3681817761658888, 0.86793339488489374]
intercept: -1.6877583188603396
mean: [0.081443167800660965, 0.078598025577862343, 1.1857914761282013]
std: [0.16365490815259623, 0.0362181304943767, 2.4018621978517416]
standardized:
  coefficients: [-2.8546310067916467, -0.15820737759233436, 2.0846564114271544]
  intercept: -2.4225131618745328
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=/work/main/models/radar4d/mine/alignment_cfear.yaml (333 candidates, 70 true; training AUROC 0.893427)"
  samples: 333
  positives: 70
  negatives: 263
  date_utc: "2026-12-14T01:22:25Z"
