// Differential entropy of Gaussians, the building block of CorAl.
#pragma once
#include <Eigen/Core>

#include <vector>

namespace rslam::quality {

// h = ½ ln((2πe)^d det(Σ + ε I)) for a d-dimensional Gaussian with covariance Σ (nats).
// epsilon_m2 is added to the diagonal so that collinear or coplanar neighbourhoods (3 points in
// 3D are always coplanar) keep a finite entropy. Returns -infinity when Σ + εI is not positive
// definite (only possible with epsilon_m2 = 0), so that callers can drop such a neighbourhood.
double gaussianEntropy(const Eigen::MatrixXd& covariance, double epsilon_m2 = 0.0);

// Unbiased sample covariance (divides by n − 1) of the columns of points (d × n); needs n ≥ 2.
Eigen::MatrixXd sampleCovariance(const Eigen::MatrixXd& points);

}  // namespace rslam::quality
