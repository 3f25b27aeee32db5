# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-27.492771373295202, -47.874444668283871, 1.3448091804927342]
intercept: 3.5381250894109542
mean: [0.05752284933963836, 0.073923684731447115, 1.6487669815630146]
std: [0.13563737846294227, 0.036382756423618691, 2.6246116297154196]
standardized:
  coefficients: [-3.7290474357547865, -1.7418042592821825, 3.5296018148692929]
  intercept: 0.63488416272368198
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml --set nodes.loops.params.direction=same --set nodes.loops.params.along_axis_from_odometry=true --set nodes.loops.params.reanchor_distance_m=10 (144 candidates, 94 true; training AUROC 0.998298)"
  samples: 144
  positives: 94
  negatives: 50
  date_utc: "2026-12-15T06:32:23Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
