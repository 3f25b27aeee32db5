#include "rslam/quality/entropy.hpp"
#include <rslam/geometry.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rslam::quality {

double gaussianEntropy(const Eigen::MatrixXd& covariance, double epsilon_m2) {
  const auto d = covariance.rows();
  if (d == 0 || covariance.cols() != d)
    throw std::invalid_argument("gaussianEntropy: covariance must be square and non-empty, got " +
                                std::to_string(covariance.rows()) + "x" + std::to_string(covariance.cols()));
  const Eigen::MatrixXd regularised = covariance + epsilon_m2 * Eigen::MatrixXd::Identity(d, d);
  // Cholesky instead of determinant(): log det = 2 Σ ln L_ii cannot underflow, and failure of the
  // factorisation is the positive-definiteness test.
  const Eigen::LLT<Eigen::MatrixXd> llt(regularised);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  const Eigen::VectorXd diag = llt.matrixL().toDenseMatrix().diagonal();
  double log_det = 0.0;
  for (Eigen::Index k = 0; k < d; ++k) {
    if (!(diag(k) > 0.0)) return -std::numeric_limits<double>::infinity();
    log_det += 2.0 * std::log(diag(k));
  }
  constexpr double kTwoPiE = kTwoPi * 2.71828182845904523536;
  return 0.5 * (static_cast<double>(d) * std::log(kTwoPiE) + log_det);
}

Eigen::MatrixXd sampleCovariance(const Eigen::MatrixXd& points) {
  const auto n = points.cols();
  if (n < 2) throw std::invalid_argument("sampleCovariance: needs at least 2 points, got " + std::to_string(n));
  const Eigen::VectorXd mean = points.rowwise().mean();
  const Eigen::MatrixXd centred = points.colwise() - mean;
  return centred * centred.transpose() / static_cast<double>(n - 1);
}

}  // namespace rslam::quality
