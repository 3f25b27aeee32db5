# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-8.0490725072689919, -41.516151920573158, 0.77501324275920169]
intercept: 7.0678168648503021
mean: [0.01974306023983333, 0.11866938354989189, 7.1797795604296155]
std: [0.093398928258046493, 0.041207691589828593, 3.7340301153106563]
standardized:
  coefficients: [-0.75177474565023106, -1.7107847843394488, 2.8939227882274277]
  intercept: 7.5466316251112193
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=forest --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=models/radar4d/forest/alignment_cfear.yaml (623 candidates, 577 true; training AUROC 1.000000)"
  samples: 623
  positives: 577
  negatives: 46
  date_utc: "2026-12-14T01:20:34Z"
  data: {source: sim, world: forest, radar: 4d, radar_profile: hugin_a3, radar_detection_model: independent, seeds: [101], note: "added 2026-12-24 from training.origin, not retrained: trained before radar_profile and radar_detection_model existed, on the simulator's one 4D radar, which hugin_a3 with independent detections reproduces"}
