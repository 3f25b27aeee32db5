// Mainly registration.cfear; Degeneracy.GicpCorridorAndRoom also checks registration.pcl_gicp.
// Registration that knows its degenerate directions (issue #12): on constructed geometry — a
// corridor of two parallel walls, a tunnel with floor and roof, a closed room — the conditioning
// names what the walls cannot observe (translation along the axis), the solution remapping keeps
// the initial guess there instead of sliding, and a box reports nothing unobservable. Every cost
// (p2p, p2l, p2d), 2D and 3D, and PCL GICP on clouds sampled from the same walls.
#include <gtest/gtest.h>

#include <random>

#include "rslam/conditioning.hpp"
#include "rslam/registration/cfear_registration.hpp"
#include "rslam/registration/pcl_gicp.hpp"
#include "rslam/testing/synthetic_surfaces.hpp"

using namespace rslam;
using namespace rslam::cfear;
using namespace rslam::testing;

namespace {

// Two walls y = ±2 m from x = −30 to 30 m.
std::vector<Segment2> corridor2d() { return {{{-30, -2}, {30, -2}}, {{-30, 2}, {30, 2}}}; }

// A closed 20 m × 14 m room.
std::vector<Segment2> room2d() {
  return {{{-10, -7}, {10, -7}}, {{10, -7}, {10, 7}}, {{10, 7}, {-10, 7}}, {{-10, 7}, {-10, -7}}};
}

// A 4 m × 4 m tunnel 60 m long: floor, roof and both walls.
std::vector<Plane3> tunnel3d() {
  return {{{-30, -2, -1.5}, {60, 0, 0}, {0, 4, 0}},
          {{-30, -2, 2.5}, {60, 0, 0}, {0, 4, 0}},
          {{-30, -2, -1.5}, {60, 0, 0}, {0, 0, 4}},
          {{-30, 2, -1.5}, {60, 0, 0}, {0, 0, 4}}};
}

// A closed 20 m × 14 m × 5 m room.
std::vector<Plane3> room3d() {
  return {{{-10, -7, -1.5}, {20, 0, 0}, {0, 14, 0}}, {{-10, -7, 3.5}, {20, 0, 0}, {0, 14, 0}},
          {{-10, -7, -1.5}, {20, 0, 0}, {0, 0, 5}},  {{-10, 7, -1.5}, {20, 0, 0}, {0, 0, 5}},
          {{-10, -7, -1.5}, {0, 14, 0}, {0, 0, 5}},  {{10, -7, -1.5}, {0, 14, 0}, {0, 0, 5}}};
}

RegistrationOptions options(int dof, Cost cost, bool remap = true) {
  RegistrationOptions o;
  o.dof = dof;
  o.cost = cost;
  o.degeneracy.remap = remap;
  return o;
}

std::string costName(Cost c) { return c == Cost::PointToPoint ? "p2p" : c == Cost::PointToLine ? "p2l" : "p2d"; }

// The component of T_a⁻¹·T_b along the world x axis (the corridor's), in metres.
double alongAxis(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return b.translation().x() - a.translation().x();
}

const Eigen::Isometry3d kTrue2d = pose2(1.0, 0.3, 2.0);
const Eigen::Isometry3d kTrue3d = pose3(1.0, 0.3, 0.1, 1.0, -1.0, 2.0);
// The guess is 0.6 m off along the axis (not a multiple of the 1.5 / 2 m sampling, so a solver
// pulled onto the sample lattice would leave it) and a little off across it and in yaw.
const Eigen::Isometry3d kOffset2d = pose2(0.6, 0.15, 1.0);
const Eigen::Isometry3d kOffset3d = pose3(0.6, 0.15, 0.1, 0.5, 0.5, 1.0);

class Corridor : public ::testing::TestWithParam<Cost> {};

TEST_P(Corridor, TwoWallsReportAlongAxisUnobservableAndKeepTheGuessThere2d) {
  const auto scene = corridor2d();
  const auto target = sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 1.5, 0.0, 1);
  const auto source = sampleSurfaces2d(scene, kTrue2d, 1.5, GetParam() == Cost::PointToLine ? 0.55 : 0.0, 2);
  const Eigen::Isometry3d guess = kTrue2d * kOffset2d;
  const auto r = CfearRegistration(options(2, GetParam())).align(source, target, guess).result;
  ASSERT_TRUE(r.converged);
  const Conditioning& c = r.conditioning;
  ASSERT_TRUE(c.analysed);
  EXPECT_TRUE(c.degenerate());
  EXPECT_EQ(c.unobservable_translation, 1);
  EXPECT_EQ(c.unobservable_rotation, 0);
  EXPECT_EQ(c.constrainedDof(), 2);
  EXPECT_TRUE(c.remapped);
  // The unobservable direction is the corridor's axis, seen from the source (rotated by 2°).
  const Eigen::Vector3d axis_in_source = kTrue2d.linear().transpose() * Eigen::Vector3d::UnitX();
  EXPECT_GT(std::abs(c.translation_eigenvectors.col(0).dot(axis_in_source)), 0.99);
  EXPECT_LT(c.translation_eigenvalues(0), 0.02);
  // Along the axis: the guess, not the truth 0.6 m away nor a lattice point.
  EXPECT_NEAR(alongAxis(guess, r.T_target_source), 0.0, 0.05);
  // Across the axis and in yaw: the truth.
  EXPECT_NEAR(r.T_target_source.translation().y(), kTrue2d.translation().y(), 0.05);
  EXPECT_LT(std::abs(Pose2::fromIsometry3(r.T_target_source).yaw_rad - 2.0 * kDeg), 0.2 * kDeg);
  // The information claims nothing along the axis.
  const Eigen::Vector3d v = c.translation_eigenvectors.col(0);
  const Eigen::Matrix3d Ht = r.information.topLeftCorner<3, 3>();
  const double along = v.dot(Ht * v);
  const double total = Ht.trace();
  EXPECT_LT(along, 1e-6 * total);
}

TEST_P(Corridor, TunnelReportsAlongAxisUnobservableAndKeepsTheGuessThere3d) {
  const auto scene = tunnel3d();
  const auto target = sampleSurfaces3d(scene, Eigen::Isometry3d::Identity(), 2.0, 0.0, 1);
  const auto source = sampleSurfaces3d(scene, kTrue3d, 2.0, GetParam() == Cost::PointToLine ? 0.7 : 0.0, 2);
  const Eigen::Isometry3d guess = kTrue3d * kOffset3d;
  const auto r = CfearRegistration(options(3, GetParam())).align(source, target, guess).result;
  ASSERT_TRUE(r.converged);
  const Conditioning& c = r.conditioning;
  ASSERT_TRUE(c.analysed);
  EXPECT_EQ(c.unobservable_translation, 1);
  const Eigen::Vector3d axis_in_source = kTrue3d.linear().transpose() * Eigen::Vector3d::UnitX();
  EXPECT_GT(std::abs(c.translation_eigenvectors.col(0).dot(axis_in_source)), 0.99);
  // Roll about the axis of a 4 m tunnel 60 m long moves a typical point far less than yaw or
  // pitch do (the criterion compares with the RMS radius): it may be reported weak, never more.
  EXPECT_LE(c.unobservable_rotation, 1);
  if (c.unobservable_rotation == 1) {
    EXPECT_GT(std::abs(c.rotation_eigenvectors.col(0).dot(axis_in_source)), 0.99);
  }
  EXPECT_NEAR(alongAxis(guess, r.T_target_source), 0.0, 0.05);
  EXPECT_NEAR(r.T_target_source.translation().y(), kTrue3d.translation().y(), 0.05);
  EXPECT_NEAR(r.T_target_source.translation().z(), kTrue3d.translation().z(), 0.05);
}

TEST_P(Corridor, RoomReportsNothingUnobservableAndRecoversTheTruth) {
  {
    const auto scene = room2d();
    const auto target = sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 1.0, 0.0, 1);
    const auto source = sampleSurfaces2d(scene, kTrue2d, 1.0, GetParam() == Cost::PointToLine ? 0.35 : 0.0, 2);
    const auto r =
        CfearRegistration(options(2, GetParam())).align(source, target, kTrue2d * pose2(0.3, 0.15, 1.0)).result;
    ASSERT_TRUE(r.converged);
    EXPECT_TRUE(r.conditioning.analysed);
    EXPECT_FALSE(r.conditioning.degenerate());
    EXPECT_FALSE(r.conditioning.remapped);
    EXPECT_EQ(r.conditioning.constrainedDof(), 3);
    EXPECT_LT(translationError(r.T_target_source, kTrue2d), 0.05);
  }
  {
    const auto scene = room3d();
    const auto target = sampleSurfaces3d(scene, Eigen::Isometry3d::Identity(), 1.0, 0.0, 1);
    const auto source = sampleSurfaces3d(scene, kTrue3d, 1.0, GetParam() == Cost::PointToLine ? 0.35 : 0.0, 2);
    const auto r = CfearRegistration(options(3, GetParam()))
                       .align(source, target, kTrue3d * pose3(0.3, 0.15, 0.1, 0.5, 0.5, 1.0))
                       .result;
    ASSERT_TRUE(r.converged);
    EXPECT_TRUE(r.conditioning.analysed);
    EXPECT_FALSE(r.conditioning.degenerate()) << r.conditioning.translation_eigenvalues.transpose() << " / "
                                              << r.conditioning.rotation_eigenvalues.transpose();
    EXPECT_EQ(r.conditioning.constrainedDof(), 6);
    EXPECT_LT(translationError(r.T_target_source, kTrue3d), 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(AllCosts, Corridor,
                         ::testing::Values(Cost::PointToPoint, Cost::PointToLine, Cost::PointToDistribution),
                         [](const auto& info) { return costName(info.param); });

// The parameter turns the remapping off: the conditioning is still reported, the solution is the
// solver's (p2d pulls the source onto the target's sample lattice, away from the guess).
TEST(Degeneracy, RemappingOffReportsButDoesNotHold) {
  const auto scene = corridor2d();
  const auto target = sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 1.5, 0.0, 1);
  const auto source = sampleSurfaces2d(scene, kTrue2d, 1.5, 0.0, 2);
  const Eigen::Isometry3d guess = kTrue2d * kOffset2d;
  const auto r = CfearRegistration(options(2, Cost::PointToDistribution, false)).align(source, target, guess).result;
  ASSERT_TRUE(r.converged);
  EXPECT_TRUE(r.conditioning.degenerate());
  EXPECT_FALSE(r.conditioning.remapped);
  EXPECT_GT(std::abs(alongAxis(guess, r.T_target_source)), 0.1);
}

// Remapping helpers: a delta along an unobservable direction is removed, others are kept.
TEST(Degeneracy, RemapKeepsGuessOnlyAlongUnobservableDirections) {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  H(1, 1) = 50.0;  // y observed, x not
  H(2, 2) = 50.0;
  H(3, 3) = H(4, 4) = H(5, 5) = 50.0 * 100.0;
  const Conditioning c = analyseConditioning(H, false, 10.0, 0.02);
  ASSERT_TRUE(c.analysed);
  EXPECT_EQ(c.unobservable_translation, 1);
  EXPECT_EQ(c.unobservable_rotation, 0);
  const Eigen::Isometry3d T0 = pose3(1, 2, 3, 10, 0, 30);
  const Eigen::Isometry3d T = T0 * pose3(0.7, 0.2, -0.1, 0, 0, 3);
  const Eigen::Isometry3d Tr = remapToObservable(c, T0, T);
  const Eigen::Matrix<double, 6, 1> d = poseDelta(T0, Tr);
  EXPECT_NEAR(d(0), 0.0, 1e-9);
  EXPECT_NEAR(d(1), 0.2, 1e-9);
  EXPECT_NEAR(d(2), -0.1, 1e-9);
  EXPECT_NEAR(d(5), 3.0 * kDeg, 1e-9);
  EXPECT_NEAR(observableInformation(c, H)(0, 0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(observableInformation(c, H)(1, 1), 50.0);
}

// PCL GICP fills the same conditioning from target normals and holds the guess along the axis.
TEST(Degeneracy, GicpCorridorAndRoom) {
  const auto cloudOf = [](const std::vector<SurfacePoint>& sps, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0f, 0.02f);
    RadarCloud c;
    for (const auto& sp : sps)
      for (int k = -2; k <= 2; ++k)
        for (int h = -1; h <= 1; ++h) {
          // Points spread along the surface (perpendicular to its normal) around each sample.
          Eigen::Vector3d t = sp.normal.cross(Eigen::Vector3d::UnitZ());
          if (t.norm() < 1e-6) t = sp.normal.cross(Eigen::Vector3d::UnitX());
          t.normalize();
          const Eigen::Vector3d b = sp.normal.cross(t);
          const Eigen::Vector3d p = sp.mean_m + 0.3 * k * t + 0.3 * h * b + noise(rng) * sp.normal;
          c.push_back(p.cast<float>(), 0.0f, 10.0f);
        }
    return c;
  };
  gicp::GicpOptions o;
  o.dof = 3;
  {
    const auto scene = tunnel3d();
    const RadarCloud target = cloudOf(sampleSurfaces3d(scene, Eigen::Isometry3d::Identity(), 1.5, 0.0, 1), 3);
    const RadarCloud source = cloudOf(sampleSurfaces3d(scene, kTrue3d, 1.5, 0.0, 2), 4);
    const Eigen::Isometry3d guess = kTrue3d * kOffset3d;
    const auto r = gicp::alignGicp(source, target, guess, o);
    ASSERT_TRUE(r.conditioning.analysed);
    EXPECT_EQ(r.conditioning.unobservable_translation, 1);
    EXPECT_TRUE(r.conditioning.remapped);
    EXPECT_NEAR(alongAxis(guess, r.T_target_source), 0.0, 0.05);
  }
  {
    const auto scene = room3d();
    const RadarCloud target = cloudOf(sampleSurfaces3d(scene, Eigen::Isometry3d::Identity(), 1.0, 0.0, 1), 3);
    const RadarCloud source = cloudOf(sampleSurfaces3d(scene, kTrue3d, 1.0, 0.0, 2), 4);
    const auto r = gicp::alignGicp(source, target, kTrue3d * pose3(0.3, 0.15, 0.1, 0.5, 0.5, 1.0), o);
    ASSERT_TRUE(r.conditioning.analysed);
    EXPECT_FALSE(r.conditioning.degenerate());
  }
}

}  // namespace

// The motion prior (MotionPrior), remapping off. In the corridor p2d's whitened residuals pull the
// source along the axis onto the target's sample lattice — information that comes from sampling,
// not from the walls (like the sensor-fixed sampling of a real tunnel wall); a strong prior at the
// guess holds the axis while across it the walls still correct the guess. In a room the data
// outweigh a weak prior that is 0.3 m off. (The spinning-mine odometry measured with the prior:
// docs/results.md, issue #12.)
TEST(Degeneracy, MotionPriorHoldsTheUnobservedAxisAndYieldsToTheData) {
  for (int dof : {2, 3}) {
    SCOPED_TRACE("dof " + std::to_string(dof));
    const bool planar = dof == 2;
    const Eigen::Isometry3d truth = planar ? kTrue2d : kTrue3d;
    const Eigen::Isometry3d guess = truth * (planar ? kOffset2d : kOffset3d);
    const auto corridor_target = planar ? sampleSurfaces2d(corridor2d(), Eigen::Isometry3d::Identity(), 1.5, 0.0, 1)
                                        : sampleSurfaces3d(tunnel3d(), Eigen::Isometry3d::Identity(), 1.5, 0.0, 1);
    const auto corridor_source =
        planar ? sampleSurfaces2d(corridor2d(), truth, 1.5, 0.0, 2) : sampleSurfaces3d(tunnel3d(), truth, 1.5, 0.0, 2);
    MotionPrior prior;
    prior.T_common_source = guess;
    // Strong along the prior's x (≈ the axis: σ_prior = σ_data / 100), nothing elsewhere.
    prior.sqrt_information(0, 0) = 100.0;
    const CfearRegistration reg(options(dof, Cost::PointToDistribution, false));
    const auto free = reg.alignToTargets(corridor_source, {reg.prepareTarget(corridor_target)}, guess).result;
    const auto held = reg.alignToTargets(corridor_source, {reg.prepareTarget(corridor_target)}, guess, &prior).result;
    ASSERT_TRUE(free.converged);
    ASSERT_TRUE(held.converged);
    EXPECT_GT(std::abs(alongAxis(guess, free.T_target_source)), 0.1);
    EXPECT_LT(std::abs(alongAxis(guess, held.T_target_source)), 0.05);
    // Across the axis and in yaw the walls still correct the guess (0.15 m, 1° off).
    EXPECT_LT(std::abs((truth.translation() - held.T_target_source.translation()).y()), 0.03);
    EXPECT_LT(Eigen::AngleAxisd(truth.linear().transpose() * held.T_target_source.linear()).angle(), 0.2 * kDeg);

    const auto room_target = planar ? sampleSurfaces2d(room2d(), Eigen::Isometry3d::Identity(), 1.0, 0.0, 1)
                                    : sampleSurfaces3d(room3d(), Eigen::Isometry3d::Identity(), 1.0, 0.0, 1);
    const auto room_source =
        planar ? sampleSurfaces2d(room2d(), truth, 1.0, 0.0, 2) : sampleSurfaces3d(room3d(), truth, 1.0, 0.0, 2);
    const Eigen::Isometry3d room_guess =
        truth * (planar ? pose2(0.3, 0.15, 1.0) : pose3(0.3, 0.15, 0.1, 0.5, 0.5, 1.0));
    prior.T_common_source = room_guess;
    prior.sqrt_information.diagonal() << 0.3, 0.3, 0.3, 1.0 / (5.0 * kDeg), 1.0 / (5.0 * kDeg), 1.0 / (5.0 * kDeg);
    const auto room = reg.alignToTargets(room_source, {reg.prepareTarget(room_target)}, room_guess, &prior).result;
    ASSERT_TRUE(room.converged);
    EXPECT_LT(translationError(room.T_target_source, truth), 0.05);
  }
  // A prior with NaN is refused, not silently used.
  MotionPrior bad;
  bad.sqrt_information(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const CfearRegistration reg(options(2, Cost::PointToLine));
  const auto target = sampleSurfaces2d(room2d(), Eigen::Isometry3d::Identity(), 1.0, 0.0, 1);
  EXPECT_THROW(reg.alignToTargets(target, {reg.prepareTarget(target)}, Eigen::Isometry3d::Identity(), &bad),
               std::invalid_argument);
}

// The coupled analysis (degeneracy_coupled): a corridor curving with constant radius R has no
// blind translation and no blind rotation — each block alone is constrained — but a turn about the
// centre of curvature (along-arc translation R·δθ with yaw δθ) moves no wall. The coupled analysis
// names that mixed direction; the blocks do not; on a block-diagonal H it gives the blocks' answer.
namespace {

// Walls of radius R ∓ 2 m about (0, R): the sensor at the origin, heading +x, on the centre line.
std::vector<Segment2> curvedCorridor2d(double R_m) {
  std::vector<Segment2> s;
  for (double r : {R_m - 2.0, R_m + 2.0})
    for (double a = -40.0; a < 40.0; a += 1.0) {
      const auto at = [&](double deg) {
        const double t = (deg - 90.0) * kDeg;
        return Eigen::Vector2d(r * std::cos(t), R_m + r * std::sin(t));
      };
      s.push_back({at(a), at(a + 1.0)});
    }
  return s;
}

}  // namespace

TEST(Degeneracy, CoupledAnalysisFindsTheTurnAboutACurvingCorridorsCentre) {
  const double R = 40.0;
  const auto scene = curvedCorridor2d(R);
  const auto target = sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 0.5, 0.0, 1, 25.0);
  const auto source = sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 0.5, 0.2, 2, 25.0);
  RegistrationOptions o = options(2, Cost::PointToLine, false);
  o.degeneracy.threshold = 0.02;
  const auto blocks = CfearRegistration(o).align(source, target, Eigen::Isometry3d::Identity()).result;
  o.degeneracy.coupled = true;
  const auto coupled = CfearRegistration(o).align(source, target, Eigen::Isometry3d::Identity()).result;
  ASSERT_TRUE(blocks.conditioning.analysed && coupled.conditioning.analysed);
  EXPECT_FALSE(blocks.conditioning.degenerate())
      << "translation " << blocks.conditioning.translation_eigenvalues.transpose() << " rotation "
      << blocks.conditioning.rotation_eigenvalues(0);
  ASSERT_TRUE(coupled.conditioning.coupled);
  EXPECT_EQ(coupled.conditioning.unobservable(), 1) << coupled.conditioning.coupled_eigenvalues.transpose();
  EXPECT_LT(coupled.conditioning.minFraction(), blocks.conditioning.minFraction());
  // The direction: δx = R·δyaw, no δy.
  const Eigen::Matrix<double, 6, 1> w = coupled.conditioning.coupled_directions.col(0);
  EXPECT_NEAR(w(0) / w(5), R, 0.1 * R);
  EXPECT_LT(std::abs(w(1)), 0.05 * std::abs(w(0)));
  // The projector removes a turn about the centre and keeps a lateral step.
  const Eigen::Matrix<double, 6, 6> P = observableProjector(coupled.conditioning);
  Eigen::Matrix<double, 6, 1> turn = Eigen::Matrix<double, 6, 1>::Zero();
  turn(0) = R * 0.01;
  turn(5) = 0.01;
  EXPECT_LT((P * turn).norm(), 0.05 * turn.norm());
  Eigen::Matrix<double, 6, 1> lateral = Eigen::Matrix<double, 6, 1>::Zero();
  lateral(1) = 0.3;
  EXPECT_NEAR((P * lateral)(1), 0.3, 0.02);
  // The information claims (almost) nothing along the turn.
  const double along = turn.dot(coupled.information * turn);
  const double across = lateral.dot(coupled.information * lateral);
  EXPECT_LT(along, 1e-3 * across * turn.squaredNorm() / lateral.squaredNorm());
}

TEST(Degeneracy, CoupledAnalysisOfABlockDiagonalInformationIsTheBlocks) {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  H(0, 0) = 0.5;  // x barely observed
  H(1, 1) = 50.0;
  H(2, 2) = 50.0;
  H(3, 3) = H(4, 4) = H(5, 5) = 50.0 * 100.0;
  const Conditioning b = analyseConditioning(H, false, 10.0, 0.02);
  const Conditioning c = analyseConditioning(H, false, 10.0, 0.02, true);
  EXPECT_EQ(b.unobservable(), 1);
  EXPECT_EQ(c.unobservable(), 1);
  EXPECT_NEAR(c.minFraction(), b.minFraction(), 1e-12);
  EXPECT_GT(std::abs(c.coupled_directions.col(0).normalized()(0)), 0.999);
  const Eigen::Isometry3d T0 = pose3(1, 2, 3, 10, 0, 30);
  const Eigen::Isometry3d T = T0 * pose3(0.7, 0.2, -0.1, 0, 0, 3);
  const Eigen::Matrix<double, 6, 1> db = poseDelta(T0, remapToObservable(b, T0, T));
  const Eigen::Matrix<double, 6, 1> dc = poseDelta(T0, remapToObservable(c, T0, T));
  EXPECT_LT((db - dc).norm(), 1e-9);
}
