# rslam logistic-regression model. Scoring uses 'standardized' with 'mean'/'std':
#   z = standardized.intercept + sum(standardized.coefficients * (x - mean) / std), p = sigmoid(z).
# 'coefficients'/'intercept' are the same model in original feature units (z = intercept +
# sum(coefficients * x)); on loading they must agree with 'standardized'.
rslam_model: 1
kind: logistic_regression
features: [d_odom, d_sc, d_align, reg_log_min_fraction, reg_constrained_dof]
coefficients: [-23.35675771857964, -24.610080417541493, 0.47187455325927913, 2.9657524553803882, 2.534463446026757]
intercept: -3.0294229014141076
mean: [0.053887047693096678, 0.072461041782462959, 1.7720451467361089, -2.2782895652876305, 4.2142857142857144]
std: [0.13188391670618943, 0.036638273652891649, 2.5537878288583116, 0.23357773516211025, 0.41032590332414498]
standardized:
  coefficients: [-3.0803806894838042, -0.90167086095755522, 1.2050674908615002, 0.69273374157921852, 1.0399560029329544]
  intercept: -1.3110284503345873
training:
  origin: "rslam train loops configs/radar4d/tbv.yaml --set nodes.data.params.world=mine --set nodes.data.params.seed=101 --set nodes.loops.params.alignment_classifier.params.model=/work/main/models/radar4d/mine/alignment_cfear.yaml --set nodes.loops.params.direction=same (154 candidates, 78 true; training AUROC 0.914980)"
  samples: 154
  positives: 78
  negatives: 76
  date_utc: "2026-12-15T06:13:13Z"
