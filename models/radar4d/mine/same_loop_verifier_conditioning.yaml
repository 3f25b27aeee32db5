# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align, reg_log_min_fraction, reg_constrained_dof]
coefficients: [-27.008665777205273, -46.652975138576139, 1.3807784325445842, 1.9021915165907382, 0.84960099740304096]
intercept: 4.0821413675119134
mean: [0.05752284933963836, 0.073923684731447115, 1.6487669815630146, -2.2783245945844328, 4.229166666666667]
std: [0.13563737846294227, 0.036382756423618691, 2.6246116297154196, 0.23767295087388193, 0.42029668753816701]
standardized:
  coefficients: [-3.6633846218019084, -1.697363830903954, 3.624007132116744, 0.45209947087538549, 0.35708448493762096]
  intercept: 0.61564251997594377
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml --set nodes.loops.params.direction=same --set nodes.loops.params.along_axis_from_odometry=true --set nodes.loops.params.reanchor_distance_m=10 (144 candidates, 94 true; training AUROC 0.999574)"
  samples: 144
  positives: 94
  negatives: 50
  date_utc: "2026-12-15T06:33:27Z"
  data: {source: sim, world: mine, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
