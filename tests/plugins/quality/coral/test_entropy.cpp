// The differential entropy that quality.coral's measures are built on (rslam_quality).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <random>

#include "rslam/quality/entropy.hpp"

using rslam::quality::gaussianEntropy;
using rslam::quality::sampleCovariance;

namespace {

constexpr double kTwoPiE = 2.0 * 3.14159265358979323846 * 2.71828182845904523536;

double closedForm(const Eigen::MatrixXd& cov) {
  return 0.5 * std::log(std::pow(kTwoPiE, static_cast<double>(cov.rows())) * cov.determinant());
}

Eigen::MatrixXd drawGaussian(const Eigen::MatrixXd& cov, const Eigen::VectorXd& mean, int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::MatrixXd L = cov.llt().matrixL();
  Eigen::MatrixXd pts(cov.rows(), n);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd z(cov.rows());
    for (Eigen::Index k = 0; k < z.size(); ++k) z(k) = g(rng);
    pts.col(i) = mean + L * z;
  }
  return pts;
}

}  // namespace

TEST(Entropy, ClosedFormOfKnownCovariance) {
  Eigen::MatrixXd cov(3, 3);
  cov << 2.0, 0.5, 0.0, 0.5, 1.0, 0.2, 0.0, 0.2, 0.5;
  EXPECT_NEAR(gaussianEntropy(cov), closedForm(cov), 1e-12);
  // Unit 2D Gaussian: ln(2πe).
  EXPECT_NEAR(gaussianEntropy(Eigen::MatrixXd::Identity(2, 2)), std::log(kTwoPiE), 1e-12);
}

TEST(Entropy, SampleOfKnownGaussianMatchesClosedForm) {
  Eigen::MatrixXd cov(3, 3);
  cov << 2.0, 0.5, 0.0, 0.5, 1.0, 0.2, 0.0, 0.2, 0.5;
  const int n = 200000;
  const Eigen::MatrixXd pts = drawGaussian(cov, Eigen::Vector3d(100.0, -50.0, 3.0), n, 7);
  // Standard error of the log-determinant estimate is about sqrt(2d/n) ≈ 0.0055, so ±0.02 is ~4σ.
  EXPECT_NEAR(gaussianEntropy(sampleCovariance(pts)), closedForm(cov), 0.02);

  Eigen::MatrixXd cov2(2, 2);
  cov2 << 0.04, 0.01, 0.01, 0.09;
  const Eigen::MatrixXd pts2 = drawGaussian(cov2, Eigen::Vector2d(3.0, 4.0), n, 8);
  EXPECT_NEAR(gaussianEntropy(sampleCovariance(pts2)), closedForm(cov2), 0.02);
}

TEST(Entropy, EpsilonKeepsSingularCovarianceFinite) {
  Eigen::MatrixXd flat = Eigen::MatrixXd::Zero(3, 3);
  flat(0, 0) = 1.0;
  flat(1, 1) = 0.5;  // coplanar points: det = 0
  EXPECT_TRUE(std::isinf(gaussianEntropy(flat, 0.0)));
  const double eps = 1e-3;
  const double h = gaussianEntropy(flat, eps);
  ASSERT_TRUE(std::isfinite(h));
  Eigen::MatrixXd reg = flat + eps * Eigen::MatrixXd::Identity(3, 3);
  EXPECT_NEAR(h, closedForm(reg), 1e-12);
}

TEST(Entropy, RejectsNonSquare) {
  EXPECT_THROW(gaussianEntropy(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
  EXPECT_THROW(sampleCovariance(Eigen::MatrixXd::Zero(3, 1)), std::invalid_argument);
}
