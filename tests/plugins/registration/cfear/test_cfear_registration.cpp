// CFEAR registration on synthetic surface points with a known relative pose: every cost in 2D
// and 3D recovers it from a perturbed start; degenerate input stays finite; the normal gate and
// the outer loop's revert behave as specified; results are bit-reproducible.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <limits>
#include <random>

#include "rslam/registration/cfear_registration.hpp"
#include "rslam/testing/synthetic_surfaces.hpp"

using namespace rslam;
using namespace rslam::cfear;
using namespace rslam::testing;

namespace {

template <typename M>
double minEigenvalue(const M& m) {
  return Eigen::SelfAdjointEigenSolver<M>(m).eigenvalues().minCoeff();
}

struct Pair {
  std::vector<SurfacePoint> source, target;
  Eigen::Isometry3d T_target_source;
};

// Target sensor at the origin, source sensor at T_true; the source view samples the surfaces at
// other spots along them (offset) unless `same_spots`.
Pair pair2d(const Eigen::Isometry3d& T_true, bool same_spots) {
  const auto scene = streetScene2d();
  Pair p;
  p.T_target_source = T_true;
  p.target = sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 1.5, 0.0, 1);
  p.source = sampleSurfaces2d(scene, T_true, 1.5, same_spots ? 0.0 : 0.55, 2);
  return p;
}

Pair pair3d(const Eigen::Isometry3d& T_true, bool same_spots) {
  const auto scene = streetScene3d();
  Pair p;
  p.T_target_source = T_true;
  p.target = sampleSurfaces3d(scene, Eigen::Isometry3d::Identity(), 2.0, 0.0, 1);
  p.source = sampleSurfaces3d(scene, T_true, 2.0, same_spots ? 0.0 : 0.7, 2);
  return p;
}

RegistrationOptions options(int dof, Cost cost) {
  RegistrationOptions o;
  o.dof = dof;
  o.cost = cost;
  return o;
}

bool allFinite(const RegistrationResult& r) {
  return r.T_target_source.matrix().allFinite() && std::isfinite(r.final_cost) && r.information.allFinite();
}

// Accepted outer iterations never increase the cost, and the result's cost is the last accepted.
void expectMonotonic(const CfearResult& r) {
  double last = std::numeric_limits<double>::infinity();
  for (const auto& it : r.trace) {
    if (it.reverted || it.correspondences == 0) continue;
    EXPECT_LE(it.cost, last);
    last = it.cost;
  }
  EXPECT_DOUBLE_EQ(r.result.final_cost, last);
}

const Eigen::Isometry3d kTrue2d = pose2(0.8, -0.5, 4.0);
const Eigen::Isometry3d kTrue3d = pose3(0.6, -0.4, 0.2, 2.0, -3.0, 5.0);

class Cost2d : public ::testing::TestWithParam<Cost> {};

// p2l is tested on views that sample the lines at different spots (it must slide along them);
// p2p and p2d pull means together, so for an exact answer both views sample the same spots.
// p2l and p2d start at identity (0.94 m, 4° off); p2p has the narrower basin of point-to-point
// ICP with 1.5 m spacing (it stalls ~0.5 m off from identity) and starts 0.5 m, 2° off.
Eigen::Isometry3d startFor(Cost cost, const Eigen::Isometry3d& T_true, int dof) {
  if (cost != Cost::PointToPoint) return Eigen::Isometry3d::Identity();
  return T_true * (dof == 2 ? pose2(0.4, -0.3, 2.0) : pose3(0.4, -0.3, 0.1, 0.5, -0.5, 2.0));
}

TEST_P(Cost2d, RecoversKnownTransformFromPerturbedStart) {
  const bool same_spots = GetParam() != Cost::PointToLine;
  const Pair p = pair2d(kTrue2d, same_spots);
  ASSERT_GT(p.source.size(), 80u);
  CfearRegistration reg(options(2, GetParam()));
  const auto r = reg.align(p.source, p.target, startFor(GetParam(), kTrue2d, 2));
  ASSERT_TRUE(r.result.converged) << r.stop_reason;
  EXPECT_LT(translationError(r.result.T_target_source, kTrue2d), 0.02);
  EXPECT_LT(rotationErrorDeg(r.result.T_target_source, kTrue2d), 0.1);
  EXPECT_GT(r.result.correspondences, static_cast<int>(p.source.size()) / 2);
  EXPECT_EQ(r.result.source_size, static_cast<int>(p.source.size()));
  EXPECT_EQ(r.result.target_size, static_cast<int>(p.target.size()));
  EXPECT_GE(r.result.iterations, 2);
  EXPECT_LE(r.result.iterations, 8);
  for (const auto& it : r.trace) EXPECT_LE(it.inner_iterations, 21);  // ≤ 20 steps (+ the initial evaluation)
  expectMonotonic(r);
  // Planar information: observed x, y, yaw positive definite; z, roll, pitch held fixed.
  const auto& H = r.result.information;
  EXPECT_TRUE(H.allFinite());
  for (int k : {2, 3, 4}) EXPECT_DOUBLE_EQ(H(k, k), 1e6);
  Eigen::Matrix3d Hp;
  Hp << H(0, 0), H(0, 1), H(0, 5), H(1, 0), H(1, 1), H(1, 5), H(5, 0), H(5, 1), H(5, 5);
  EXPECT_GT(minEigenvalue(Hp), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    AllCosts, Cost2d, ::testing::Values(Cost::PointToPoint, Cost::PointToLine, Cost::PointToDistribution),
    [](const auto& info) {
      return std::string(info.param == Cost::PointToPoint ? "p2p" : info.param == Cost::PointToLine ? "p2l" : "p2d");
    });

class Cost3d : public ::testing::TestWithParam<Cost> {};

TEST_P(Cost3d, RecoversKnownSixDofTransform) {
  const bool same_spots = GetParam() != Cost::PointToLine;
  const Pair p = pair3d(kTrue3d, same_spots);
  ASSERT_GT(p.source.size(), 150u);
  CfearRegistration reg(options(3, GetParam()));
  const auto r = reg.align(p.source, p.target, startFor(GetParam(), kTrue3d, 3));
  ASSERT_TRUE(r.result.converged) << r.stop_reason;
  EXPECT_LT(translationError(r.result.T_target_source, kTrue3d), 0.02);
  EXPECT_LT(rotationErrorDeg(r.result.T_target_source, kTrue3d), 0.1);
  expectMonotonic(r);
  const auto& H = r.result.information;
  EXPECT_GT(minEigenvalue(H), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    AllCosts, Cost3d, ::testing::Values(Cost::PointToPoint, Cost::PointToLine, Cost::PointToDistribution),
    [](const auto& info) {
      return std::string(info.param == Cost::PointToPoint ? "p2p" : info.param == Cost::PointToLine ? "p2l" : "p2d");
    });

// Both views sample the lines at random spots (±0.4 m): no cost is exact any more, all must
// still land close (p2p and p2d average the along-line disagreement out).
TEST(CfearRegistration, JitteredSamplingAllCostsClose) {
  const auto scene = streetScene2d();
  const auto target = sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 1.5, 0.0, 1, 1e9, 0.4);
  const auto source = sampleSurfaces2d(scene, kTrue2d, 1.5, 0.0, 2, 1e9, 0.4);
  for (Cost cost : {Cost::PointToPoint, Cost::PointToLine, Cost::PointToDistribution}) {
    const auto r = CfearRegistration(options(2, cost)).align(source, target, kTrue2d * pose2(0.3, -0.2, 1.5));
    EXPECT_TRUE(r.result.converged);
    EXPECT_LT(translationError(r.result.T_target_source, kTrue2d), 0.05) << static_cast<int>(cost);
    EXPECT_LT(rotationErrorDeg(r.result.T_target_source, kTrue2d), 0.3) << static_cast<int>(cost);
  }
}

TEST(CfearRegistration, LossesAndUniformWeightsAlsoConverge) {
  const Pair p = pair2d(kTrue2d, false);
  for (Loss loss : {Loss::Huber, Loss::Cauchy, Loss::None})
    for (bool sim : {true, false}) {
      RegistrationOptions o = options(2, Cost::PointToLine);
      o.loss = loss;
      o.similarity_weights = sim;
      const auto r = CfearRegistration(o).align(p.source, p.target, Eigen::Isometry3d::Identity());
      EXPECT_TRUE(r.result.converged);
      EXPECT_LT(translationError(r.result.T_target_source, kTrue2d), 0.02);
    }
}

TEST(CfearRegistration, NoCorrespondencesReturnsGuessNotConverged) {
  const Pair p = pair2d(kTrue2d, false);
  const Eigen::Isometry3d far = pose2(200.0, -150.0, 30.0);
  for (Cost cost : {Cost::PointToPoint, Cost::PointToLine, Cost::PointToDistribution})
    for (int dof : {2, 3}) {
      CfearRegistration reg(options(dof, cost));
      const auto r = reg.align(p.source, p.target, far);
      EXPECT_FALSE(r.result.converged);
      EXPECT_EQ(r.result.correspondences, 0);
      EXPECT_TRUE(r.result.T_target_source.isApprox(far));
      EXPECT_TRUE(allFinite(r.result));
      EXPECT_EQ(r.stop_reason, "no_correspondences");
      // Empty sets on either side.
      for (const auto& [src, tgt] :
           {std::pair{std::vector<SurfacePoint>{}, p.target}, std::pair{p.source, std::vector<SurfacePoint>{}},
            std::pair{std::vector<SurfacePoint>{}, std::vector<SurfacePoint>{}}}) {
        const auto e = reg.align(src, tgt, kTrue2d);
        EXPECT_FALSE(e.result.converged);
        EXPECT_EQ(e.result.correspondences, 0);
        EXPECT_TRUE(e.result.T_target_source.isApprox(kTrue2d));
        EXPECT_TRUE(allFinite(e.result));
      }
    }
}

TEST(CfearRegistration, NormalGateRejectsOpposingNormals) {
  const Pair p = pair2d(kTrue2d, true);
  CfearRegistration reg(options(2, Cost::PointToLine));
  auto flipped = p.source;
  for (auto& sp : flipped) sp.normal = -sp.normal;
  const auto r = reg.align(flipped, p.target, kTrue2d);  // at the true pose, every mean coincides
  EXPECT_EQ(r.result.correspondences, 0);
  EXPECT_FALSE(r.result.converged);

  // 20° apart passes the 30° gate, 40° does not.
  auto rotate = [&](double deg) {
    auto s = p.source;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (auto& sp : s) sp.normal = R * sp.normal;
    return s;
  };
  RegistrationOptions o = options(2, Cost::PointToPoint);
  o.outer_iterations = 1;
  // One box side lies between the two sensors, so the views see it from opposite sides: its
  // normals oppose and it never pairs, rotated or not.
  const auto base = CfearRegistration(o).align(rotate(0.0), p.target, kTrue2d);
  const auto pass = CfearRegistration(o).align(rotate(20.0), p.target, kTrue2d);
  const auto fail = CfearRegistration(o).align(rotate(40.0), p.target, kTrue2d);
  EXPECT_EQ(base.result.correspondences, static_cast<int>(p.source.size()) - 1);
  EXPECT_EQ(pass.result.correspondences, base.result.correspondences);
  EXPECT_EQ(fail.result.correspondences, 0);
}

// 30 source points match their targets exactly; 10 more disagree with theirs by 0.7 m. From a
// guess 0.5 m off, only the exact ones are within the 1 m radius (the others are 1.2 m away), so
// the first pass solves exactly. The second pass, at the solution, lets the 10 in with their
// 0.7 m residuals: the cost rises (summed and per correspondence), and the loop must return the
// first pass's estimate.
TEST(CfearRegistration, OuterLoopRevertsWhenCostRises) {
  std::vector<SurfacePoint> target, source;
  for (int i = 0; i < 40; ++i) {
    SurfacePoint sp;
    sp.mean_m = Eigen::Vector3d(4.0 * (i % 8), 4.0 * (i / 8) + 0.3 * (i % 3), 0.0);  // ≥ 3.7 m apart
    sp.normal = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
    sp.count = 10;
    sp.planarity = 3.0;
    target.push_back(sp);
    if (i >= 30) sp.mean_m.x() -= 0.7;  // the disagreeing ones
    source.push_back(sp);
  }
  for (bool normalise : {true, false}) {
    RegistrationOptions o = options(2, Cost::PointToPoint);
    o.loss = Loss::None;
    o.similarity_weights = false;
    o.normalise_outer_cost = normalise;
    o.association_radius_m = o.first_association_radius_m = 1.0;
    // Every normal here is the same: read as surfaces, this is one wall, whose along-wall
    // direction the conditioning reports unobservable. This test is about the revert, so the
    // solution remapping is off (test_degeneracy.cpp tests it).
    o.degeneracy.remap = false;
    const auto r = CfearRegistration(o).align(source, target, pose2(-0.5, 0.0, 0.0));
    ASSERT_EQ(r.trace.size(), 2u);
    EXPECT_EQ(r.trace[0].correspondences, 30);
    EXPECT_EQ(r.trace[1].correspondences, 40);
    EXPECT_TRUE(r.trace[1].reverted);
    EXPECT_GT(r.trace[1].compared_cost, r.trace[0].compared_cost);
    EXPECT_TRUE(r.reverted);
    EXPECT_EQ(r.stop_reason, "cost_rose");
    EXPECT_DOUBLE_EQ(r.result.final_cost, r.trace[0].cost);
    EXPECT_EQ(r.result.correspondences, 30);
    EXPECT_TRUE(r.result.converged);
    // The first pass's estimate, not the second's (which the 0.7 m outliers pull by 0.175 m).
    EXPECT_LT(translationError(r.result.T_target_source, Eigen::Isometry3d::Identity()), 1e-6);
  }
}

TEST(CfearRegistration, MultipleTargetsInCommonFrame) {
  // Three keyframes at known world poses; the scan at T_world_scan registers to all of them.
  const auto scene = streetScene2d();
  CfearRegistration reg(options(2, Cost::PointToLine));
  std::vector<std::shared_ptr<const TargetSet>> targets;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Isometry3d T_world_kf = pose2(-2.0 + 1.5 * k, 0.2 * k, 3.0 * k);
    targets.push_back(reg.prepareTarget(sampleSurfaces2d(scene, T_world_kf, 1.5, 0.3 * k, 10 + k), T_world_kf));
  }
  const Eigen::Isometry3d T_world_scan = pose2(2.6, 0.9, 8.0);
  const auto scan = sampleSurfaces2d(scene, T_world_scan, 1.5, 0.9, 20);
  const auto r = reg.alignToTargets(scan, targets, pose2(2.0, 0.5, 5.0));
  ASSERT_TRUE(r.result.converged);
  EXPECT_LT(translationError(r.result.T_target_source, T_world_scan), 0.02);
  EXPECT_LT(rotationErrorDeg(r.result.T_target_source, T_world_scan), 0.1);
  EXPECT_GT(r.result.correspondences, static_cast<int>(scan.size()));  // pairs with several keyframes
}

TEST(CfearRegistration, PlanarIgnoresOutOfPlaneGuess) {
  const Pair p = pair2d(kTrue2d, false);
  CfearRegistration reg(options(2, Cost::PointToLine));
  const auto r = reg.align(p.source, p.target, pose3(0.0, 0.0, 3.0, 5.0, -4.0, 0.0));
  ASSERT_TRUE(r.result.converged);
  EXPECT_LT(translationError(r.result.T_target_source, kTrue2d), 0.02);
  EXPECT_DOUBLE_EQ(r.result.T_target_source.translation().z(), 0.0);
}

TEST(CfearRegistration, Deterministic) {
  for (int dof : {2, 3}) {
    const Pair p = dof == 2 ? pair2d(kTrue2d, false) : pair3d(kTrue3d, false);
    CfearRegistration reg(options(dof, Cost::PointToDistribution));
    const auto a = reg.align(p.source, p.target, Eigen::Isometry3d::Identity());
    const auto b = reg.align(p.source, p.target, Eigen::Isometry3d::Identity());
    EXPECT_EQ(a.result.T_target_source.matrix(), b.result.T_target_source.matrix());
    EXPECT_EQ(a.result.information, b.result.information);
    EXPECT_EQ(a.result.final_cost, b.result.final_cost);
    EXPECT_EQ(a.result.correspondences, b.result.correspondences);
    EXPECT_EQ(a.inner_iterations, b.inner_iterations);
  }
}

TEST(CfearRegistration, SimilarityFunction) {
  EXPECT_DOUBLE_EQ(similarity(3.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(similarity(1.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(similarity(0.0, 0.0), 0.0);
  EXPECT_THROW(parseCost("p2x"), std::invalid_argument);
  EXPECT_THROW(CfearRegistration(options(4, Cost::PointToLine)), std::invalid_argument);
}

}  // namespace
