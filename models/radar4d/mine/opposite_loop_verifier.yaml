# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align]
coefficients: [-58.713820067254865, 8.0968787994179099, 0.16913573832579912]
intercept: 1.6089032922072741
mean: [0.041477510421937813, 0.14735910006402184, -15.570399703954426]
std: [0.12202803561040693, 0.099864966325158636, 7.6483819520589567]
standardized:
  coefficients: [-7.1647321259900014, 0.80859452864276038, 1.2936147284592083]
  intercept: -2.2667620682905261
training:
  origin: "rslam train loops configs/radar4d/tbv_mine.yaml --set nodes.data.params.seed=101 --set nodes.loops_opposite.params.opposite_edge=candidate --set nodes.loops.params.verifier=none (1322 candidates, 487 true; training AUROC 0.837654)"
  samples: 1322
  positives: 487
  negatives: 835
  date_utc: "2026-12-15T05:58:55Z"
