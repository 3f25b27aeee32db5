// loop.tbv's judging step (rslam/loop/tbv_judging.hpp) on constructed registrations and
// keyframes: the loop pose along an unobservable axis, the two odometry gates at their limits,
// and an edge moved to another keyframe keeping the uncertainty it claims of the world.
#include <gtest/gtest.h>

#include <cmath>

#include "rslam/loop/tbv_judging.hpp"

namespace {

using namespace rslam;
using loop::Matrix6d;

Eigen::Isometry3d pose(double x, double y, double z, double yaw_deg, double roll_deg = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// A registration whose conditioning reports `axis` (candidate frame) as its one unobservable
// translation direction.
RegistrationResult degenerateAlong(const Eigen::Isometry3d& T_target_source, const Eigen::Vector3d& axis) {
  RegistrationResult reg;
  reg.converged = true;
  reg.T_target_source = T_target_source;
  reg.conditioning.analysed = true;
  reg.conditioning.unobservable_translation = 1;
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d b = a.unitOrthogonal();
  reg.conditioning.translation_eigenvectors.col(0) = a;
  reg.conditioning.translation_eigenvectors.col(1) = b;
  reg.conditioning.translation_eigenvectors.col(2) = a.cross(b);
  return reg;
}

RegistrationResult wellConditioned(const Eigen::Isometry3d& T_target_source) {
  RegistrationResult reg;
  reg.converged = true;
  reg.T_target_source = T_target_source;
  reg.conditioning.analysed = true;
  return reg;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Covariance of the query-frame position of a point fixed at p in the frame of T_q_x, for a right
// perturbation [δt, δθ] of T_q_x with covariance `cov`: x = T_q_x (p + δt + δθ × p).
Eigen::Matrix3d pointCovariance(const Eigen::Isometry3d& T_q_x, const Matrix6d& cov, const Eigen::Vector3d& p) {
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() = T_q_x.linear();
  J.rightCols<3>() = -T_q_x.linear() * skew(p);
  return J * cov * J.transpose();
}

// --- loopPose -------------------------------------------------------------------------------

TEST(TbvLoopJudging, LoopPoseTakesTheOdometryAlongTheUnobservableAxisOnly) {
  // Registered: 30 deg yaw, at (4, 1, 0.5). The tunnel's axis is the candidate's x axis, i.e.
  // (cos 30, sin 30, 0) in the query frame. The odometry says (10, -2, 0.3).
  const Eigen::Isometry3d T_reg = pose(4.0, 1.0, 0.5, 30.0);
  const Eigen::Isometry3d T_odom = pose(10.0, -2.0, 0.3, 25.0);
  const RegistrationResult reg = degenerateAlong(T_reg, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d T = loop::loopPose(reg, T_odom, true);

  const Eigen::Vector3d v = T_reg.linear() * Eigen::Vector3d::UnitX();  // the axis, query frame
  // Along the axis: the odometry's position.
  EXPECT_NEAR(v.dot(T.translation()), v.dot(T_odom.translation()), 1e-12);
  // Across it: the registration's, in both directions.
  const Eigen::Vector3d across1 = T_reg.linear() * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d across2 = T_reg.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(across1.dot(T.translation()), across1.dot(T_reg.translation()), 1e-12);
  EXPECT_NEAR(across2.dot(T.translation()), across2.dot(T_reg.translation()), 1e-12);
  // The rotation stays the registration's.
  EXPECT_TRUE(T.linear().isApprox(T_reg.linear(), 1e-15));
  // The change is large enough that a wrong frame for the axis would show.
  EXPECT_GT((T.translation() - T_reg.translation()).norm(), 1.0);
}

TEST(TbvLoopJudging, LoopPoseIsTheRegistrationsWhenOffOrObservable) {
  const Eigen::Isometry3d T_reg = pose(4.0, 1.0, 0.5, 30.0);
  const Eigen::Isometry3d T_odom = pose(10.0, -2.0, 0.3, 25.0);
  const RegistrationResult degenerate = degenerateAlong(T_reg, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(loop::loopPose(degenerate, T_odom, false).isApprox(T_reg, 0.0));
  EXPECT_TRUE(loop::loopPose(wellConditioned(T_reg), T_odom, true).isApprox(T_reg, 0.0));
  RegistrationResult not_analysed = degenerate;
  not_analysed.conditioning.analysed = false;
  EXPECT_TRUE(loop::loopPose(not_analysed, T_odom, true).isApprox(T_reg, 0.0));
}

// --- odometryGates --------------------------------------------------------------------------

TEST(TbvLoopJudging, YawGateAcceptsUpToItsDriftAllowanceAndRejectsBeyond) {
  loop::OdometryGateConfig config;
  config.max_yaw_disagreement_deg = 5.0;
  config.yaw_drift_deg_per_100m = 2.0;
  const double travelled_m = 150.0;
  const double limit_deg = 5.0 + 2.0 * travelled_m / 100.0;  // 8 deg
  const double eps_deg = 1e-6;
  const Eigen::Isometry3d T_odom = pose(3.0, 0.0, 0.0, 10.0);
  for (const double sign : {1.0, -1.0}) {
    const RegistrationResult inside = wellConditioned(pose(3.0, 0.0, 0.0, 10.0 + sign * (limit_deg - eps_deg)));
    const RegistrationResult outside = wellConditioned(pose(3.0, 0.0, 0.0, 10.0 + sign * (limit_deg + eps_deg)));
    const loop::OdometryGateResult in = loop::odometryGates(config, T_odom, inside, travelled_m);
    const loop::OdometryGateResult out = loop::odometryGates(config, T_odom, outside, travelled_m);
    EXPECT_NEAR(in.yaw_disagreement_deg, limit_deg - eps_deg, 1e-9);
    EXPECT_NEAR(out.yaw_disagreement_deg, limit_deg + eps_deg, 1e-9);
    EXPECT_TRUE(in.odometry_consistent);
    EXPECT_TRUE(in.passed());
    EXPECT_FALSE(out.odometry_consistent);
    EXPECT_FALSE(out.passed());
    EXPECT_TRUE(out.within_odometry_reach);  // the other gate is off
  }
  // The allowance grows with the path: 100 m more allows the 8 + ε deg disagreement.
  const RegistrationResult outside = wellConditioned(pose(3.0, 0.0, 0.0, 10.0 + limit_deg + eps_deg));
  EXPECT_TRUE(loop::odometryGates(config, T_odom, outside, travelled_m + 100.0).passed());
  // Off (0): any disagreement passes, and it is still measured.
  config.max_yaw_disagreement_deg = 0.0;
  const loop::OdometryGateResult off =
      loop::odometryGates(config, T_odom, wellConditioned(pose(3.0, 0.0, 0.0, 150.0)), travelled_m);
  EXPECT_TRUE(off.passed());
  EXPECT_NEAR(off.yaw_disagreement_deg, 140.0, 1e-9);
}

TEST(TbvLoopJudging, DegenerateGateRejectsOnlyDegenerateRegistrationsBeyondItsPath) {
  loop::OdometryGateConfig config;
  config.degenerate_max_travelled_m = 50.0;
  const Eigen::Isometry3d T = pose(3.0, 1.0, 0.0, 20.0);
  const RegistrationResult degenerate = degenerateAlong(T, Eigen::Vector3d::UnitX());
  const RegistrationResult observable = wellConditioned(T);
  RegistrationResult not_analysed = degenerate;
  not_analysed.conditioning.analysed = false;

  EXPECT_TRUE(loop::odometryGates(config, T, degenerate, 49.9).passed());
  EXPECT_TRUE(loop::odometryGates(config, T, degenerate, 50.0).passed());
  const loop::OdometryGateResult beyond = loop::odometryGates(config, T, degenerate, 50.1);
  EXPECT_FALSE(beyond.within_odometry_reach);
  EXPECT_FALSE(beyond.passed());
  EXPECT_TRUE(beyond.odometry_consistent);  // the yaw gate is off
  EXPECT_TRUE(loop::odometryGates(config, T, observable, 500.0).passed());
  EXPECT_TRUE(loop::odometryGates(config, T, not_analysed, 500.0).passed());
  // Off (0): degenerate registrations pass at any distance.
  config.degenerate_max_travelled_m = 0.0;
  EXPECT_TRUE(loop::odometryGates(config, T, degenerate, 500.0).passed());
}

// --- registrationMeasures -------------------------------------------------------------------

TEST(TbvLoopJudging, RegistrationMeasuresReportTheUnobservableAxis) {
  loop::LoopCandidate c;
  c.d_sc = 0.25;
  c.d_odom = 0.125;
  c.joint_cost = 0.375;
  RegistrationResult reg = degenerateAlong(pose(1, 2, 3, 40), Eigen::Vector3d(0.6, 0.8, 0.0));
  reg.final_cost = 7.5;
  reg.correspondences = 42;
  auto m = loop::registrationMeasures(c, reg);
  EXPECT_EQ(m.at("d_sc"), 0.25);
  EXPECT_EQ(m.at("d_odom"), 0.125);
  EXPECT_EQ(m.at("joint_cost"), 0.375);
  EXPECT_EQ(m.at("registration_cost"), 7.5);
  EXPECT_EQ(m.at("registration_correspondences"), 42.0);
  EXPECT_NEAR(m.at("reg_unobservable_axis_x"), 0.6, 1e-15);
  EXPECT_NEAR(m.at("reg_unobservable_axis_y"), 0.8, 1e-15);
  EXPECT_EQ(m.at("reg_unobservable_axis_z"), 0.0);
  EXPECT_EQ(m.at("reg_unobservable"), 1.0);
  m = loop::registrationMeasures(c, wellConditioned(pose(1, 2, 3, 40)));
  EXPECT_EQ(m.at("reg_unobservable_axis_x"), 0.0);
  EXPECT_EQ(m.at("reg_unobservable_axis_y"), 0.0);
  EXPECT_EQ(m.at("reg_unobservable"), 0.0);
}

// --- moveEdge -------------------------------------------------------------------------------

// A full-rank information over [δt, δθ] with correlations between all entries.
Matrix6d correlatedInformation() {
  Eigen::Matrix<double, 6, 6> A;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A(i, j) = std::sin(1.0 + 3.0 * i + 7.0 * j);
  return A * A.transpose() + 0.5 * Matrix6d::Identity();
}

TEST(TbvLoopJudging, MovedEdgeClaimsTheSameUncertaintyOfAFixedWorldPoint) {
  const Eigen::Isometry3d T_qc = pose(2.0, -1.0, 0.4, 170.0, 3.0);
  const Eigen::Isometry3d T_c_k = pose(-12.0, 1.5, 0.2, -8.0, 2.0);  // k: 12 m behind the candidate
  const Matrix6d H_c = correlatedInformation();
  const loop::MovedEdge moved = loop::moveEdge(T_qc, H_c, T_c_k);
  const Eigen::Isometry3d T_qk = T_qc * T_c_k;
  EXPECT_TRUE(moved.T_query_keyframe.isApprox(T_qk, 1e-15));
  EXPECT_TRUE(moved.edge_information.isApprox(loop::edgeInformation(moved.information, T_qk), 1e-15));

  const Matrix6d cov_c = H_c.inverse();
  const Matrix6d cov_k = moved.information.inverse();
  // Points fixed in the world, given in k's frame: the origin of k, the candidate's, a wall point.
  for (const Eigen::Vector3d& p_k : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(T_c_k.inverse().translation()),
                                     Eigen::Vector3d(3.0, 4.0, 1.0)}) {
    const Eigen::Vector3d p_c = T_c_k * p_k;
    const Eigen::Matrix3d via_candidate = pointCovariance(T_qc, cov_c, p_c);
    const Eigen::Matrix3d via_keyframe = pointCovariance(T_qk, cov_k, p_k);
    EXPECT_LT((via_keyframe - via_candidate).norm(), 1e-9 * via_candidate.norm())
        << "p_k = " << p_k.transpose() << "\nvia candidate\n"
        << via_candidate << "\nvia keyframe\n"
        << via_keyframe;
  }
}

TEST(TbvLoopJudging, AdjointMapsAPerturbationOfTheCandidateEdgeToTheKeyframeEdge) {
  // T_qc·Exp(δ_c)·T_ck = T_qk·Exp(Ad δ_c) to first order in δ.
  const Eigen::Isometry3d T_qc = pose(2.0, -1.0, 0.4, 170.0, 3.0);
  const Eigen::Isometry3d T_c_k = pose(-12.0, 1.5, 0.2, -8.0, 2.0);
  const Matrix6d Ad = loop::rightPerturbationAdjoint(T_c_k);
  const double s = 1e-6;
  for (int i = 0; i < 6; ++i) {
    Eigen::Matrix<double, 6, 1> d_c = Eigen::Matrix<double, 6, 1>::Zero();
    d_c(i) = s;
    Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
    E.translation() = d_c.head<3>();
    if (i >= 3) E.linear() = Eigen::AngleAxisd(s, d_c.tail<3>() / s).toRotationMatrix();
    const Eigen::Isometry3d D = (T_qc * T_c_k).inverse() * (T_qc * E * T_c_k);  // Exp(δ_k)
    Eigen::Matrix<double, 6, 1> d_k;
    d_k.head<3>() = D.translation();
    const Eigen::AngleAxisd aa(D.linear());
    d_k.tail<3>() = aa.angle() * aa.axis();
    EXPECT_LT((d_k - Ad * d_c).norm(), 1e-4 * s)
        << "perturbation " << i << ": " << d_k.transpose() << " vs " << (Ad * d_c).transpose();
  }
}

// --- submaps and the facing keyframe ------------------------------------------------------------

std::shared_ptr<Keyframe> keyframeAt(std::int64_t id, double travelled_m, const Eigen::Isometry3d& T_world_base) {
  auto kf = std::make_shared<Keyframe>();
  kf->id = id;
  kf->distance_travelled_m = travelled_m;
  kf->T_world_base = T_world_base;
  return kf;
}

TEST(TbvLoopJudging, SubmapEndsAtTheNewestKeyframeByCountOrDistance) {
  loop::KeyframeMap kfs;
  for (int i = 0; i < 6; ++i) kfs[i] = keyframeAt(i, 4.0 * i, pose(4.0 * i, 0, 0, 0));
  loop::SubmapSpec spec;
  spec.keyframes = 3;
  auto sub = loop::submapEndingAt(kfs, *kfs.at(4), spec);
  ASSERT_EQ(sub.size(), 3u);
  EXPECT_EQ(sub.front()->id, 2);
  EXPECT_EQ(sub.back()->id, 4);
  spec.distance_m = 8.0;  // 16 m back to 8 m (inclusive), not 4 m
  sub = loop::submapEndingAt(kfs, *kfs.at(4), spec);
  ASSERT_EQ(sub.size(), 3u);
  EXPECT_EQ(sub.front()->id, 2);
  spec.distance_m = 7.9;
  EXPECT_EQ(loop::submapEndingAt(kfs, *kfs.at(4), spec).size(), 2u);
}

TEST(TbvLoopJudging, ReanchorTargetIsTheNearestKeyframeWithinReachOfTheCandidateOrFollowedOn) {
  // A straight pass along x, one keyframe every 2 m; the candidate is at x = 10, the loop says
  // the query is 6 m ahead of it (the keyframe at x = 16 is where the query is).
  loop::KeyframeMap kfs;
  for (int i = 0; i <= 20; ++i) kfs[i] = keyframeAt(i, 2.0 * i, pose(2.0 * i, 0, 0, 0));
  const Keyframe& candidate = *kfs.at(5);
  const auto query = keyframeAt(1000, 500.0, pose(16.0, 0.3, 0, 0));
  const Eigen::Isometry3d T_qc = pose(-6.0, -0.3, 0, 0);
  EXPECT_EQ(loop::reanchorTarget(kfs, *query, candidate, T_qc, 8.0, 0.0)->id, 8);
  EXPECT_EQ(loop::reanchorTarget(kfs, *query, candidate, T_qc, 4.0, 0.0)->id, 7);  // x = 14: as far as reach goes
  EXPECT_EQ(loop::reanchorTarget(kfs, *query, candidate, T_qc, 0.5, 0.0), &candidate);
  // Keyframes within submap_distance_m + 10 m of the query's path are not loop partners.
  const auto near_query = keyframeAt(1001, 25.0, pose(16.0, 0.3, 0, 0));
  EXPECT_EQ(loop::reanchorTarget(kfs, *near_query, candidate, T_qc, 8.0, 0.0)->id, 7);  // 16 m (x = 16) excluded
  // Following (a moved edge): with 4 m of reach the first step stops at x = 14, the second reaches
  // x = 16 (beside the query) and stays there; one step is reanchorTarget.
  EXPECT_EQ(loop::reanchorTargetFollowing(kfs, *query, candidate, T_qc, 4.0, 0.0, 3)->id, 8);
  EXPECT_EQ(loop::reanchorTargetFollowing(kfs, *query, candidate, T_qc, 4.0, 0.0, 1)->id, 7);
  EXPECT_EQ(loop::reanchorTargetFollowing(kfs, *query, candidate, T_qc, 4.0, 0.0, 0), &candidate);
  EXPECT_EQ(loop::reanchorTargetFollowing(kfs, *query, *kfs.at(8), pose(0.0, -0.3, 0, 0), 4.0, 0.0, 3)->id, 8);
}

TEST(TbvLoopJudging, FacingKeyframeIsTheOneWhoseCloudOverlapsTheQuerys) {
  // The query sees a wall 10 m ahead; of the candidate's submap only keyframe 2 (10 m further
  // along the candidate's x axis) sees the same wall.
  auto wall = std::make_shared<RadarCloud>();
  for (int j = -5; j <= 5; ++j) wall->push_back(Eigen::Vector3f(10.0f, static_cast<float>(j), 0.0f), 0.0f, 0.0f);
  auto elsewhere = std::make_shared<RadarCloud>();
  for (int j = -5; j <= 5; ++j) elsewhere->push_back(Eigen::Vector3f(-30.0f, static_cast<float>(j), 0.0f), 0.0f, 0.0f);
  auto query = keyframeAt(100, 500.0, pose(0, 0, 0, 0));
  query->cloud = wall;
  std::vector<std::shared_ptr<const Keyframe>> submap;
  for (int i = 0; i < 4; ++i) {
    auto k = keyframeAt(i, 5.0 * i, pose(5.0 * i, 0, 0, 0));
    // Keyframe 2 at x = 10 sees the wall at its own x = 0.6: within the 1 m radius of the query's.
    if (i == 2) {
      auto own = std::make_shared<RadarCloud>();
      for (int j = -5; j <= 5; ++j) own->push_back(Eigen::Vector3f(0.6f, static_cast<float>(j), 0.0f), 0.0f, 0.0f);
      k->cloud = own;
    } else {
      k->cloud = elsewhere;
    }
    submap.push_back(k);
  }
  const Keyframe& candidate = *submap.front();  // co-located with the query
  const loop::FacingKeyframe f = loop::facingKeyframe(submap, *query, candidate, Eigen::Isometry3d::Identity(), 1.0);
  ASSERT_NE(f.keyframe, nullptr);
  EXPECT_EQ(f.keyframe->id, 2);
  EXPECT_DOUBLE_EQ(f.overlap, 1.0);
  EXPECT_DOUBLE_EQ(loop::estimatedOverlap(*query, *submap[1], Eigen::Isometry3d::Identity(), 1.0), 0.0);
}

TEST(TbvLoopJudging, FacingKeyframeWithAnAxisMarginIsTheOneWhoseOverlapSurvivesTheShift) {
  // A tunnel wall along x. Keyframe A saw exactly the query's stretch (x = 10..20), keyframe B a
  // longer one (x = 0..30): both overlap the query fully under T_qc, A comes first. Moved 4 m
  // along the axis A keeps 8 of 11 points, B all: with the margin B is chosen.
  auto wallFrom = [](int from_m, int to_m) {
    auto c = std::make_shared<RadarCloud>();
    for (int x = from_m; x <= to_m; ++x) c->push_back(Eigen::Vector3f(static_cast<float>(x), 2.0f, 0.0f), 0.0f, 0.0f);
    return c;
  };
  auto query = keyframeAt(100, 500.0, pose(0, 0, 0, 0));
  query->cloud = wallFrom(10, 20);
  auto a = keyframeAt(1, 0.0, pose(0, 0, 0, 0));
  a->cloud = wallFrom(10, 20);
  auto b = keyframeAt(2, 1.0, pose(0, 0, 0, 0));
  b->cloud = wallFrom(0, 30);
  const std::vector<std::shared_ptr<const Keyframe>> submap{a, b};
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const loop::FacingKeyframe plain = loop::facingKeyframe(submap, *query, *a, I, 1.0);
  ASSERT_NE(plain.keyframe, nullptr);
  EXPECT_EQ(plain.keyframe->id, 1);
  const std::vector<Eigen::Vector3d> shifts{Eigen::Vector3d(4, 0, 0), Eigen::Vector3d(-4, 0, 0)};
  const loop::FacingKeyframe robust = loop::facingKeyframe(submap, *query, *a, I, 1.0, shifts);
  ASSERT_NE(robust.keyframe, nullptr);
  EXPECT_EQ(robust.keyframe->id, 2);
  EXPECT_DOUBLE_EQ(robust.overlap, 1.0);
  // A alone: its overlap is the least over the shifts, 8 of 11.
  const loop::FacingKeyframe only_a = loop::facingKeyframe({a}, *query, *a, I, 1.0, shifts);
  EXPECT_NEAR(only_a.overlap, 8.0 / 11.0, 1e-12);
}

TEST(TbvLoopJudging, FacingKeyframeWithATargetSeparationIsTheNearestThatOverlapsEnough) {
  // Keyframes 4 m apart along x, each seeing the query's wall (world x = 10..20, y = 2) in its own
  // frame: every one overlaps fully, except keyframe 2 (x = 8), which saw only x = 10..14.
  auto wallAt = [](int from_m, int to_m, double own_x) {
    auto c = std::make_shared<RadarCloud>();
    for (int x = from_m; x <= to_m; ++x)
      c->push_back(Eigen::Vector3f(static_cast<float>(x - own_x), 2.0f, 0.0f), 0.0f, 0.0f);
    return c;
  };
  auto query = keyframeAt(100, 500.0, pose(0, 0, 0, 0));
  query->cloud = wallAt(10, 20, 0.0);
  std::vector<std::shared_ptr<const Keyframe>> submap;
  for (int i = 0; i < 5; ++i) {
    auto k = keyframeAt(i, 4.0 * i, pose(4.0 * i, 0, 0, 0));
    k->cloud = i == 2 ? wallAt(10, 14, 4.0 * i) : wallAt(10, 20, 4.0 * i);
    submap.push_back(k);
  }
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Keyframe& candidate = *submap.front();
  // Nearest 9 m is keyframe 2 (8 m): chosen without a least overlap, its overlap 6 of 11 (x = 15 is
  // within the 1 m radius of its x = 14).
  const loop::FacingKeyframe any = loop::facingKeyframe(submap, *query, candidate, I, 1.0, {}, 9.0, 0.0);
  ASSERT_NE(any.keyframe, nullptr);
  EXPECT_EQ(any.keyframe->id, 2);
  EXPECT_NEAR(any.overlap, 6.0 / 11.0, 1e-12);
  // Needing 60 % of the query's points: the next nearest, keyframe 3 (12 m; keyframe 1 is 5 m off).
  const loop::FacingKeyframe enough = loop::facingKeyframe(submap, *query, candidate, I, 1.0, {}, 9.0, 0.6);
  ASSERT_NE(enough.keyframe, nullptr);
  EXPECT_EQ(enough.keyframe->id, 3);
  EXPECT_DOUBLE_EQ(enough.overlap, 1.0);
  // Without a target the first full overlap wins (keyframe 0).
  EXPECT_EQ(loop::facingKeyframe(submap, *query, candidate, I, 1.0).keyframe->id, 0);
  // At most 10 m from the query: keyframe 3 (12 m) is out, keyframe 1 (4 m) is next nearest 9 m.
  const loop::FacingKeyframe near = loop::facingKeyframe(submap, *query, candidate, I, 1.0, {}, 9.0, 0.6, 10.0);
  ASSERT_NE(near.keyframe, nullptr);
  EXPECT_EQ(near.keyframe->id, 1);
  // Without a target the limit holds too: keyframes 3 and 4 (12 and 16 m) are both beyond it.
  EXPECT_EQ(loop::facingKeyframe({submap[3], submap[4]}, *query, candidate, I, 1.0, {}, 0.0, 0.0, 10.0).keyframe,
            nullptr);
  // At least 6 m from the query as well: keyframe 1 (4 m) is out too, keyframe 2 (8 m) falls short of
  // 60 %: nothing left that reaches it, and of what is left (keyframe 2) the largest overlap, below it.
  const loop::FacingKeyframe window = loop::facingKeyframe(submap, *query, candidate, I, 1.0, {}, 9.0, 0.6, 10.0, 6.0);
  ASSERT_NE(window.keyframe, nullptr);
  EXPECT_EQ(window.keyframe->id, 2);
  EXPECT_LT(window.overlap, 0.6);
  // Without a target the lower limit holds alone: keyframes 0 and 1 (0 and 4 m) are out, 2 (8 m)
  // overlaps less than 3 and 4, so 3 (12 m) wins.
  EXPECT_EQ(loop::facingKeyframe(submap, *query, candidate, I, 1.0, {}, 0.0, 0.0, 0.0, 6.0).keyframe->id, 3);
  EXPECT_EQ(loop::facingKeyframe({submap[0], submap[1]}, *query, candidate, I, 1.0, {}, 0.0, 0.0, 0.0, 6.0).keyframe,
            nullptr);
  // Nothing reaches the least overlap: the largest-overlap keyframe, below it (the caller rejects).
  const loop::FacingKeyframe none = loop::facingKeyframe({submap[2]}, *query, candidate, I, 1.0, {}, 9.0, 0.9);
  ASSERT_NE(none.keyframe, nullptr);
  EXPECT_LT(none.overlap, 0.9);
}

TEST(TbvLoopJudging, AnchoredPriorChainsTheOdometryThroughTheNearestFullyObservedLoop) {
  // The candidate pass drove +x from x = 0 (travelled = x); the query pass drives back (-x) from
  // x = 100 at travelled 200 (true x = 300 - travelled), and its odometry has drifted 7 m along the
  // tunnel by then (odometry x = 307 - travelled). An anchor (a loop at a junction) tied the passes
  // at true x = 80: query travelled 220, candidate travelled 80, registered relative pose a turn by
  // 180 deg in place.
  auto cand = [](double t) { return keyframeAt(static_cast<std::int64_t>(t), t, pose(t, 0, 0, 0)); };
  auto back = [](double t) { return keyframeAt(1000 + static_cast<std::int64_t>(t), t, pose(307.0 - t, 0, 0, 180)); };
  const auto qa = back(220), ca = cand(80), q = back(240), c = cand(50);
  const auto far_q = back(290), far_c = cand(10);
  std::vector<loop::AnchorLoop> anchors;
  EXPECT_FALSE(loop::anchoredPrior(anchors, *q, *c).found);
  // A farther anchor (path 50 + 40 = 90 m) with a pose 3 m off must not be the one used.
  anchors.push_back({far_q.get(), far_c.get(), pose(3, 0, 0, 180)});
  anchors.push_back({qa.get(), ca.get(), pose(0, 0, 0, 180)});
  const loop::AnchoredPrior a = loop::anchoredPrior(anchors, *q, *c);
  ASSERT_TRUE(a.found);
  EXPECT_DOUBLE_EQ(a.path_m, 20.0 + 30.0);
  // Truth: the query (true x = 60, facing -x) has the candidate (x = 50) 10 m ahead; the odometry
  // alone says 17 m (its 7 m of drift), the anchored prior 10 m (the drift between q and qa is 0).
  const Eigen::Isometry3d T_odom = q->T_world_base.inverse() * c->T_world_base;
  EXPECT_NEAR(T_odom.translation().x(), 17.0, 1e-9);
  EXPECT_NEAR(a.T_qc.translation().x(), 10.0, 1e-9);
  EXPECT_NEAR(a.T_qc.translation().y(), 0.0, 1e-9);
  EXPECT_TRUE(a.T_qc.linear().isApprox(pose(0, 0, 0, 180).linear(), 1e-12));
}

TEST(TbvLoopJudging, RescaledAnchoredPriorReintegratesBothPassesWithTheNewestScale) {
  // True motion as measured (the Doppler's scale is 1). The candidate pass drove +x from x = 0
  // (travelled = x) while the odometry's online scale estimate was still 1.25, so its keyframes lie
  // at 0.8 x; the query pass drives back (-x) from true x = 100 at travelled 200 (true x = 300 -
  // travelled) with the estimate settled at 1. An anchor tied the passes at true x = 80 (query
  // travelled 220, candidate travelled 80) with a turn by 180 deg in place.
  std::vector<std::shared_ptr<Keyframe>> kfs;
  for (int t = 0; t <= 100; t += 10) {
    kfs.push_back(keyframeAt(t, t, pose(0.8 * t, 0, 0, 0)));
    kfs.back()->velocity_scale = 1.25;
  }
  for (int t = 200; t <= 300; t += 10)
    kfs.push_back(keyframeAt(1000 + t, t, pose(80.0 + 100.0 - (t - 200), 0, 0, 180)));
  auto at = [&](std::int64_t id) {
    for (const auto& k : kfs)
      if (k->id == id) return k;
    return std::shared_ptr<Keyframe>();
  };
  const auto q = at(1240), c = at(50), qa = at(1220), ca = at(80);
  const std::vector<loop::AnchorLoop> anchors = {{qa.get(), ca.get(), pose(0, 0, 0, 180)}};
  loop::RescaledOdometry odometry;
  EXPECT_DOUBLE_EQ(odometry.newestScale(), 1.0);
  for (const auto& k : kfs) odometry.add(*k);
  odometry.add(*kfs.front());  // seen again: ignored
  EXPECT_DOUBLE_EQ(odometry.newestScale(), 1.0);
  // Truth: the query (true x = 60, facing -x) has the candidate (x = 50) 10 m ahead. Chaining the
  // keyframe poses takes the candidate pass's 30 m as 24 m: 4 m ahead.
  const loop::AnchoredPrior plain = loop::anchoredPrior(anchors, *q, *c);
  ASSERT_TRUE(plain.found);
  EXPECT_NEAR(plain.T_qc.translation().x(), 4.0, 1e-9);
  const loop::AnchoredPrior rescaled = loop::anchoredPrior(anchors, *q, *c, &odometry);
  ASSERT_TRUE(rescaled.found);
  EXPECT_DOUBLE_EQ(rescaled.path_m, plain.path_m);
  EXPECT_NEAR(rescaled.T_qc.translation().x(), 10.0, 1e-9);
  EXPECT_NEAR(rescaled.T_qc.translation().y(), 0.0, 1e-9);
  EXPECT_TRUE(rescaled.T_qc.linear().isApprox(plain.T_qc.linear(), 1e-12));
  // Within one pass of one scale it is the odometry's own; a keyframe never added falls back to it.
  EXPECT_TRUE(odometry.relative(*q, *qa, 1.0).isApprox(q->T_world_base.inverse() * qa->T_world_base, 1e-12));
  const auto stranger = keyframeAt(7, 7, pose(5, 0, 0, 0));
  EXPECT_TRUE(
      odometry.relative(*stranger, *c, 1.0).isApprox(stranger->T_world_base.inverse() * c->T_world_base, 1e-12));
  // The candidate pass re-integrated with its own scale is again its keyframe poses.
  EXPECT_NEAR(odometry.relative(*ca, *c, 1.25).translation().x(), -24.0, 1e-9);
}

TEST(TbvLoopJudging, LoopConsistencyRejectsALoopItsRevisitsRecentLoopsContradict) {
  // A same-direction revisit of a tunnel along +x. The first pass: keyframe i at x = i (travelled
  // i). The second pass from travelled 1000, its odometry 5 m ahead along the axis by then (odometry
  // x = true x + 5; the offset cancels between loops of the same revisit). The loops of queries at
  // true x = 10 … 18 tie each query to the first-pass keyframe at its x: T_qc in truth.
  auto first = [](int x) { return keyframeAt(x, x, pose(x, 0, 0, 0)); };
  auto second = [](int x) { return keyframeAt(1000 + x, 1000 + x, pose(x + 5.0, 0.3, 0, 0)); };
  std::vector<std::shared_ptr<Keyframe>> keep;
  auto truthLoop = [&](int qx, int cx) {
    keep.push_back(second(qx));
    keep.push_back(first(cx));
    const auto& q = keep[keep.size() - 2];
    const auto& c = keep.back();
    // In truth the query at x = qx sees the candidate at x = cx ahead by cx − qx.
    return loop::AnchorLoop{q.get(), c.get(), pose(cx - qx, 0, 0, 0)};
  };
  std::vector<loop::AnchorLoop> recent;
  for (int x = 10; x <= 18; x += 2) recent.push_back(truthLoop(x, x));
  const auto q = second(20), right = first(20), wrong = first(27);
  loop::LoopConsistencyConfig off;
  const loop::LoopConsistency none = loop::loopConsistency(off, recent, *q, *wrong, pose(0, 0, 0, 0));
  EXPECT_EQ(none.comparable, 0);
  EXPECT_TRUE(none.passed);

  loop::LoopConsistencyConfig config;
  config.window_m = 10.0;  // queries at x = 10 … 18: all five within 10 m of path
  // The right loop agrees with every recent one.
  const loop::LoopConsistency ok = loop::loopConsistency(config, recent, *q, *right, pose(0, 0, 0, 0));
  EXPECT_EQ(ok.comparable, 5);
  EXPECT_EQ(ok.consistent, 5);
  EXPECT_TRUE(ok.passed);
  // A registration locked onto the stretch 7 m ahead says the query sits at keyframe 27: every
  // recent loop predicts it 7 m behind there, beyond 2 m + 5 % of the ≤ 2 · 10 m chained.
  const loop::LoopConsistency bad = loop::loopConsistency(config, recent, *q, *wrong, pose(0, 0, 0, 0));
  EXPECT_EQ(bad.comparable, 5);
  EXPECT_EQ(bad.consistent, 0);
  EXPECT_FALSE(bad.passed);
  // The same loop placed right on keyframe 27 (7 m ahead) is consistent.
  EXPECT_TRUE(loop::loopConsistency(config, recent, *q, *wrong, pose(7, 0, 0, 0)).passed);

  // A shorter window compares with fewer loops; below min_loops there is no judgement.
  config.window_m = 3.0;  // x = 18 only
  const loop::LoopConsistency one = loop::loopConsistency(config, recent, *q, *wrong, pose(0, 0, 0, 0));
  EXPECT_EQ(one.comparable, 1);
  EXPECT_TRUE(one.passed);
  config.min_loops = 1;
  EXPECT_FALSE(loop::loopConsistency(config, recent, *q, *wrong, pose(0, 0, 0, 0)).passed);

  // One wrong recent loop does not veto the next right one: a majority must disagree.
  config = loop::LoopConsistencyConfig{};
  config.window_m = 10.0;
  recent[4] = truthLoop(18, 18);
  recent[4].T_qc = pose(-7, 0, 0, 0);  // the loop of x = 18 placed 7 m wrong
  const loop::LoopConsistency after = loop::loopConsistency(config, recent, *q, *right, pose(0, 0, 0, 0));
  EXPECT_EQ(after.comparable, 5);
  EXPECT_EQ(after.consistent, 4);
  EXPECT_TRUE(after.passed);
  // The drift allowance grows with the odometry chained: 20 m of it allow 3 m.
  config.tolerance_m = 0.0;
  config.drift_per_m = 0.15;
  const loop::LoopConsistency drift = loop::loopConsistency(config, recent, *q, *right, pose(2.5, 0, 0, 0));
  EXPECT_EQ(drift.consistent, 1);  // only the loop of x = 10 (2 · 10 m chained: 3 m ≥ 2.5 m)
  EXPECT_FALSE(drift.passed);
}

TEST(TbvLoopJudging, ContendersThatAgreeOutvoteTheOlderLoopsTheyContradict) {
  // The revisit of the test above, its first loops (queries at x = 10 … 14) all placed 6 m wrong
  // along the axis by one prior: each ties its query to the first-pass keyframe 6 m ahead of its
  // place while saying the two are co-located. From x = 16 the right loops come; each is rejected
  // by the wrong ones before it until the rejected ones, counted as contenders, outnumber them.
  auto first = [](int x) { return keyframeAt(x, x, pose(x, 0, 0, 0)); };
  auto second = [](int x) { return keyframeAt(1000 + x, 1000 + x, pose(x + 5.0, 0.3, 0, 0)); };
  std::vector<std::shared_ptr<Keyframe>> keep;
  auto loopOf = [&](int qx, int cx, double edge_x) {
    keep.push_back(second(qx));
    keep.push_back(first(cx));
    return loop::AnchorLoop{keep[keep.size() - 2].get(), keep.back().get(), pose(edge_x, 0, 0, 0)};
  };
  std::vector<loop::AnchorLoop> recent;
  for (int x = 10; x <= 14; x += 2) recent.push_back(loopOf(x, x + 6, 0.0));  // wrong: 6 m off
  loop::LoopConsistencyConfig config;
  config.window_m = 9.0;  // the wrong loop of x = 10 leaves the window at x = 20
  std::vector<loop::AnchorLoop> contenders;
  // x = 16: three wrong recent loops disagree, no contender agrees: rejected (either rule).
  const loop::AnchorLoop right16 = loopOf(16, 16, 0.0);
  const loop::LoopConsistency c16 =
      loop::loopConsistency(config, recent, *right16.query, *right16.candidate, right16.T_qc, contenders);
  EXPECT_EQ(c16.comparable, 3);
  EXPECT_EQ(c16.consistent, 0);
  EXPECT_TRUE(c16.supporting_contenders.empty());
  EXPECT_FALSE(c16.passed);
  contenders.push_back(right16);
  // A wrong loop between two wrong ones is not helped by a contender that contradicts it.
  const loop::AnchorLoop wrong17 = loopOf(17, 23, 0.0);
  EXPECT_TRUE(loop::loopConsistency(config, recent, *wrong17.query, *wrong17.candidate, wrong17.T_qc, contenders)
                  .supporting_contenders.empty());
  // x = 18: one contender agrees, three recent loops disagree: still rejected.
  const loop::AnchorLoop right18 = loopOf(18, 18, 0.0);
  EXPECT_FALSE(
      loop::loopConsistency(config, recent, *right18.query, *right18.candidate, right18.T_qc, contenders).passed);
  contenders.push_back(right18);
  // x = 20: two contenders agree; the wrong loop of x = 10 has left the window (two remain): passed,
  // naming both contenders. Without contenders the same loop is rejected.
  const loop::AnchorLoop right20 = loopOf(20, 20, 0.0);
  const loop::LoopConsistency c20 =
      loop::loopConsistency(config, recent, *right20.query, *right20.candidate, right20.T_qc, contenders);
  EXPECT_EQ(c20.comparable, 2);
  EXPECT_EQ(c20.consistent, 0);
  EXPECT_EQ(c20.supporting_contenders, (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(c20.passed);
  EXPECT_TRUE(c20.decided_by_contenders);
  EXPECT_FALSE(c16.decided_by_contenders);
  EXPECT_FALSE(loop::loopConsistency(config, recent, *right20.query, *right20.candidate, right20.T_qc).passed);
  // A lone wrong loop amid right ones (the recent loops right, itself 7 m off) gains nothing from
  // contenders that are right too.
  std::vector<loop::AnchorLoop> right_recent;
  for (int x = 10; x <= 18; x += 2) right_recent.push_back(loopOf(x, x, 0.0));
  const loop::AnchorLoop wrong20 = loopOf(20, 27, 0.0);
  const loop::LoopConsistency w =
      loop::loopConsistency(config, right_recent, *wrong20.query, *wrong20.candidate, wrong20.T_qc, contenders);
  EXPECT_TRUE(w.supporting_contenders.empty());
  EXPECT_FALSE(w.passed);
  // A right loop that the recent loops agree with passes by them, not by the contenders that agree
  // too: it accepts none of them (a contender within the tolerance of both may be metres off).
  const loop::AnchorLoop right20b = loopOf(20, 20, 0.0);
  const loop::LoopConsistency both =
      loop::loopConsistency(config, right_recent, *right20b.query, *right20b.candidate, right20b.T_qc, contenders);
  EXPECT_EQ(both.consistent, both.comparable);
  EXPECT_EQ(both.supporting_contenders.size(), 2u);
  EXPECT_TRUE(both.passed);
  EXPECT_FALSE(both.decided_by_contenders);
  // Below min_loops there is no judgement, and nothing is decided by contenders.
  config.min_loops = 5;
  const loop::LoopConsistency few =
      loop::loopConsistency(config, recent, *right20.query, *right20.candidate, right20.T_qc, contenders);
  EXPECT_TRUE(few.passed);
  EXPECT_FALSE(few.decided_by_contenders);
}

}  // namespace
