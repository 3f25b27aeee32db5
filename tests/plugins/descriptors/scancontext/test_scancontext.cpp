// Mainly descriptor.scancontext; the Retrieval/Evaluation cases also cover loop.tbv's rslam_loop_retrieval.
// ScanContext descriptor, retrieval (rslam_loop_retrieval through the SDK Descriptor interface, as
// a loop node uses it) and evaluation on hand-built data with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

#include "rslam/geometry.hpp"
#include "rslam/loop/place_retrieval.hpp"
#include "rslam/loop/retrieval_evaluation.hpp"
#include "rslam/scancontext/descriptor.hpp"
#include "rslam/scancontext/params.hpp"
#include "rslam/scancontext/place_descriptor.hpp"
#include "rslam/testing/sc_world.hpp"

namespace sc = rslam::scancontext;
namespace lp = rslam::loop;
using rslam::Keyframe;
using rslam::RadarCloud;

namespace {

using rslam::kPi;  // rslam/geometry.hpp
double deg(double d) { return d * kPi / 180.0; }

// Small grid with round numbers: rings of 2 m, sectors of 45°.
sc::DescriptorConfig smallGrid(sc::Encoding e) {
  sc::DescriptorConfig c;
  c.rings = 4;
  c.sectors = 8;
  c.max_range_m = 8.0;
  c.encoding = e;
  return c;
}

sc::LevelledPoints points(std::vector<Eigen::Vector3f> xyz, std::vector<float> power) {
  sc::LevelledPoints p;
  p.xyz_m = std::move(xyz);
  p.intensity = std::move(power);
  return p;
}

// Point at the centre of cell (ring, sector) of a circular grid, at height z.
Eigen::Vector3f cellCentre(const sc::DescriptorConfig& c, int ring, int sector, float z) {
  const double r = (ring + 0.5) * c.max_range_m / c.rings;
  const double a = (sector + 0.5) * c.sectorWidthRad() - (c.fov_only ? c.spanRad() / 2 : 0.0);
  return Eigen::Vector3f(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), z);
}

// A random cloud with one point in ~30% of the cells, each at its cell centre so rotations by
// whole sectors map cells exactly onto cells.
sc::LevelledPoints cellCloud(const sc::DescriptorConfig& c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  sc::LevelledPoints p;
  for (int r = 0; r < c.rings; ++r)
    for (int s = 0; s < c.sectors; ++s)
      if (u(rng) < 0.3f) {
        p.xyz_m.push_back(cellCentre(c, r, s, 3.0f * u(rng)));
        p.intensity.push_back(10.0f + 90.0f * u(rng));
      }
  return p;
}

sc::LevelledPoints rotated(const sc::LevelledPoints& in, double yaw_rad) {
  sc::LevelledPoints out = in;
  const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(yaw_rad), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  for (auto& p : out.xyz_m) p = R * p;
  return out;
}

std::shared_ptr<RadarCloud> toCloud(const sc::LevelledPoints& p) {
  auto c = std::make_shared<RadarCloud>();
  for (std::size_t i = 0; i < p.xyz_m.size(); ++i) c->push_back(p.xyz_m[i], 0.0f, p.intensity[i]);
  return c;
}

std::shared_ptr<Keyframe> kfAt(std::int64_t id, const Eigen::Isometry3d& T, std::shared_ptr<const RadarCloud> cloud,
                               double travelled_m = 0.0) {
  auto kf = std::make_shared<Keyframe>();
  kf->id = id;
  kf->stamp_ns = id;
  kf->T_world_base = T;
  kf->cloud = std::move(cloud);
  kf->distance_travelled_m = travelled_m;
  return kf;
}

}  // namespace

// ---- encodings -------------------------------------------------------------------------------

TEST(ScanContextEncoding, SumIntensityCells) {
  const sc::ScanContextDescriptor d(smallGrid(sc::Encoding::SumIntensity));
  // (1, 0.5) and (1.5, 0.2): ring 0, sector 0; (−3, 2.9): r 4.17 → ring 2, az 136° → sector 3;
  // (0, −5): ring 2, az 270° → sector 6; (9, 0) is beyond 8 m.
  const auto s = d.fromPoints(
      points({{1, 0.5f, 0}, {1.5f, 0.2f, 1}, {-3, 2.9f, 0}, {0.3f, -5, 0}, {9, 0, 0}}, {500, 300, 250, 1000, 77}));
  EXPECT_NEAR(s.cells(0, 0), 0.8f, 1e-6);
  EXPECT_NEAR(s.cells(2, 3), 0.25f, 1e-6);
  EXPECT_NEAR(s.cells(2, 6), 1.0f, 1e-6);
  int occupied = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 8; ++c)
      if (s.cells(r, c) != -1.0f) ++occupied;
  EXPECT_EQ(occupied, 3);
  EXPECT_NEAR(s.ring_key(0), (0.8f - 7.0f) / 8.0f, 1e-6);  // row mean includes the empty cells
  EXPECT_NEAR(s.ring_key(1), -1.0f, 1e-6);
  EXPECT_NEAR(s.sector_key(6), (1.0f - 3.0f) / 4.0f, 1e-6);
  EXPECT_EQ(s.toPlaceDescriptor().key, s.ring_key);
  EXPECT_EQ(s.column_occupied, (std::vector<std::uint8_t>{1, 0, 0, 1, 0, 0, 1, 0}));
}

TEST(ScanContextEncoding, ZMaxAddsSensorHeight) {
  auto c = smallGrid(sc::Encoding::ZMax);
  c.sensor_height_m = 1.5;
  c.empty_value = 0.0f;
  const sc::ScanContextDescriptor d(c);
  const auto s = d.fromPoints(points({{1, 0.5f, 0.2f}, {1.5f, 0.2f, -0.5f}, {0.3f, -5, 2.0f}}, {1, 1000, 1}));
  EXPECT_NEAR(s.cells(0, 0), 1.7f, 1e-6);
  EXPECT_NEAR(s.cells(2, 6), 3.5f, 1e-6);
  EXPECT_EQ(s.cells(1, 1), 0.0f);
}

TEST(ScanContextEncoding, PMaxTakesStrongest) {
  const sc::ScanContextDescriptor d(smallGrid(sc::Encoding::PMax));
  const auto s = d.fromPoints(points({{1, 0.5f, 0}, {1.5f, 0.2f, 0}, {0.3f, -5, 0}}, {12, 40, -3}));
  EXPECT_FLOAT_EQ(s.cells(0, 0), 40.0f);
  EXPECT_FLOAT_EQ(s.cells(2, 6), -3.0f);
  EXPECT_FLOAT_EQ(s.cells(3, 7), -1.0f);
}

TEST(ScanContextEncoding, OccupiedCellNeverEqualsEmptyValue) {
  // A p_max cell whose value is exactly the empty value must still read as occupied.
  const sc::ScanContextDescriptor d(smallGrid(sc::Encoding::PMax));
  const auto s = d.fromPoints(points({{1, 0.5f, 0}}, {-1.0f}));
  EXPECT_NE(s.cells(0, 0), -1.0f);
  EXPECT_NEAR(s.cells(0, 0), -1.0f, 1e-6);
  EXPECT_EQ(s.column_occupied[0], 1);
}

TEST(ScanContextEncoding, FovOnlySectorSpan) {
  auto c = smallGrid(sc::Encoding::PMax);
  c.sectors = 4;
  c.fov_only = true;
  c.fov_deg = 90.0;  // sectors of 22.5° from −45°
  const sc::ScanContextDescriptor d(c);
  auto at = [](double r, double a_deg) {
    return Eigen::Vector3f(static_cast<float>(r * std::cos(deg(a_deg))), static_cast<float>(r * std::sin(deg(a_deg))),
                           0);
  };
  const auto s = d.fromPoints(points({at(1, -40), at(3, 30), at(3, 60), at(3, 180)}, {5, 6, 7, 8}));
  EXPECT_FLOAT_EQ(s.cells(0, 0), 5.0f);
  EXPECT_FLOAT_EQ(s.cells(1, 3), 6.0f);
  int occupied = 0;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) occupied += s.cells(r, k) != -1.0f;
  EXPECT_EQ(occupied, 2);  // 60° and 180° are outside ±45°
  EXPECT_NEAR(d.yawOfShift(1), deg(22.5), 1e-12);
}

// ---- matching --------------------------------------------------------------------------------

TEST(ScanContextMatch, RotationByWholeSectorsIsExact) {
  const sc::ScanContextDescriptor d{sc::DescriptorConfig{}};  // TBV: 40 × 120, 3° sectors
  const auto cloud = cellCloud(d.config(), 7);
  for (int k : {0, 1, 5, -6, 10, 47, -60, 60, 119}) {
    // Candidate = the query's points rotated by yaw: p_candidate = Rz(yaw) p_query.
    const double yaw = k * deg(3.0);
    const auto m = d.compare(d.fromPoints(cloud), d.fromPoints(rotated(cloud, yaw)));
    EXPECT_NEAR(m.distance, 0.0, 1e-5) << "k " << k;
    EXPECT_NEAR(std::remainder(m.yaw_rad - yaw, 2 * kPi), 0.0, 1e-9) << "k " << k;
  }
}

TEST(ScanContextMatch, ArbitraryRotationOfWorldCloudWithinOneSector) {
  for (bool exhaustive : {false, true}) {
    sc::DescriptorConfig c;
    c.exhaustive = exhaustive;
    const sc::ScanContextDescriptor d(c);
    const auto kf_q = sc::testing::keyframe(1, {10, 20, 0.0}, sc::testing::observe({10, 20, 0.0}));
    double worst_same = 0.0;
    for (double yaw_deg : {13.7, -41.2, 100.4, 179.0}) {
      // The same place seen with the robot turned by yaw: candidate base = query base · Rz(yaw)
      // ⇒ p_candidate = Rz(−yaw) p_query, so the expected descriptor yaw is −yaw.
      const auto kf_c = sc::testing::keyframe(2, {10, 20, deg(yaw_deg)}, sc::testing::observe({10, 20, deg(yaw_deg)}));
      const auto m = d.compare(d.compute({kf_q}), d.compute({kf_c}));
      EXPECT_LT(m.distance, 0.2) << yaw_deg;  // sparse cloud: points cross sector borders
      worst_same = std::max(worst_same, m.distance);
      EXPECT_LE(std::abs(std::remainder(m.yaw_rad + deg(yaw_deg), 2 * kPi)), deg(3.0) + 1e-9) << yaw_deg;
    }
    // A different place is far worse (with empty −1 most of a sparse column is the shared empty
    // value, so even unrelated places stay below ~0.3: the margin, not the level, matters).
    const auto kf_o = sc::testing::keyframe(3, {300, -200, 0.0}, sc::testing::observe({300, -200, 0.0}));
    const double other = d.compare(d.compute({kf_q}), d.compute({kf_o})).distance;
    std::printf("same place (rotated) worst %.3f, other place %.3f\n", worst_same, other);
    EXPECT_GT(other, 1.5 * worst_same);
  }
}

TEST(ScanContextMatch, FovOnlyShiftDoesNotWrap) {
  sc::DescriptorConfig c;
  c.fov_only = true;
  c.fov_deg = 113.0;
  c.sectors = 40;
  c.exhaustive = true;
  const sc::ScanContextDescriptor d(c);
  const auto cloud = cellCloud(c, 3);
  const double w = c.sectorWidthRad();
  for (int k : {0, 2, -3}) {
    const auto m = d.compare(d.fromPoints(cloud), d.fromPoints(rotated(cloud, k * w)));
    EXPECT_EQ(m.shift, k);
    EXPECT_NEAR(m.yaw_rad, k * w, 1e-9);
    EXPECT_NEAR(m.distance, 0.0, 1e-5);
  }
}

TEST(ScanContextMatch, EmptyAndOnePointAreDefined) {
  const sc::ScanContextDescriptor d{sc::DescriptorConfig{}};
  const auto empty_kf = kfAt(1, Eigen::Isometry3d::Identity(), std::make_shared<RadarCloud>());
  const auto null_kf = kfAt(2, Eigen::Isometry3d::Identity(), nullptr);
  auto one = std::make_shared<RadarCloud>();
  one->push_back({5, 4, 0}, 0, 40);
  const auto one_kf = kfAt(3, Eigen::Isometry3d::Identity(), one);

  const auto e = d.compute({empty_kf});
  const auto n = d.compute({null_kf});
  const auto o = d.compute({one_kf});
  EXPECT_TRUE((e.cells.array() == -1.0f).all());
  EXPECT_TRUE((n.cells.array() == -1.0f).all());
  EXPECT_TRUE(e.ring_key.allFinite());
  EXPECT_EQ(o.keyframe_id, 3);
  for (const auto& [a, b, expected] : std::vector<std::tuple<sc::ScanContext, sc::ScanContext, double>>{
           {e, e, 1.0}, {e, o, 1.0}, {o, e, 1.0}, {n, o, 1.0}, {o, o, 0.0}}) {
    const auto m = d.compare(a, b);
    EXPECT_TRUE(std::isfinite(m.distance));
    EXPECT_TRUE(std::isfinite(m.yaw_rad));
    EXPECT_NEAR(m.distance, expected, 1e-6);
  }
  EXPECT_EQ(d.compare(e, e).yaw_rad, 0.0);
  // One point each, in different sectors: the exhaustive search finds the rotation onto it.
  auto c = d.config();
  c.exhaustive = true;
  const sc::ScanContextDescriptor dx(c);
  auto other = std::make_shared<RadarCloud>();
  other->push_back({-4, 5, 0}, 0, 40);  // 90° further counter-clockwise
  const auto m = dx.compare(o, dx.compute({kfAt(4, Eigen::Isometry3d::Identity(), other)}));
  EXPECT_NEAR(m.distance, 0.0, 1e-6);
  EXPECT_NEAR(m.yaw_rad, deg(90), 1e-9);
  // Empty value 0 (TBV's code): empty descriptors are all zero, still defined.
  c.empty_value = 0.0f;
  const sc::ScanContextDescriptor d0(c);
  EXPECT_NEAR(d0.compare(d0.compute({empty_kf}), d0.compute({empty_kf})).distance, 1.0, 1e-12);
}

TEST(ScanContextMatch, PluginRoundTripThroughPlaceDescriptor) {
  const sc::ScanContextDescriptor d{sc::DescriptorConfig{}};
  const auto cloud = cellCloud(d.config(), 11);
  const auto q = d.fromPoints(cloud);
  const auto c = d.fromPoints(rotated(cloud, deg(30)));
  const auto back = d.fromPlaceDescriptor(c.toPlaceDescriptor());
  EXPECT_EQ(back.ring_key, c.ring_key);
  EXPECT_EQ(back.column_occupied, c.column_occupied);
  EXPECT_NEAR(d.compare(q, back).yaw_rad, deg(30), 1e-9);
  rslam::PlaceDescriptor wrong;
  wrong.cells = Eigen::MatrixXf::Zero(20, 60);
  EXPECT_THROW(d.fromPlaceDescriptor(wrong), std::invalid_argument);
}

// ---- submaps -------------------------------------------------------------------------------------

TEST(ScanContextSubmap, TwoKeyframesEqualHandMergedCloud) {
  const sc::ScanContextDescriptor d{sc::DescriptorConfig{}};
  const Eigen::Isometry3d T1 = Eigen::Translation3d(3, -1, 0.2) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d T2 = Eigen::Translation3d(4.5, 0.5, 0.25) * Eigen::AngleAxisd(0.45, Eigen::Vector3d::UnitZ());
  const auto a = cellCloud(d.config(), 21);
  const auto b = cellCloud(d.config(), 22);
  // By hand: cloud 1 into frame 2 is T2⁻¹·T1·p; cloud 2 stays.
  sc::LevelledPoints merged = b;
  const Eigen::Isometry3f T21 = (T2.inverse() * T1).cast<float>();
  for (std::size_t i = 0; i < a.xyz_m.size(); ++i) {
    merged.xyz_m.push_back(T21 * a.xyz_m[i]);
    merged.intensity.push_back(a.intensity[i]);
  }
  const auto expected = d.fromPoints(merged);
  const auto got = d.compute({kfAt(1, T1, toCloud(a)), kfAt(2, T2, toCloud(b))});
  EXPECT_EQ(got.keyframe_id, 2);
  EXPECT_LT((got.cells - expected.cells).cwiseAbs().maxCoeff(), 1e-5f);
  // Order matters only through "newest last": the submap is in the last keyframe's frame.
  const auto from1 = d.compute({kfAt(2, T2, toCloud(b)), kfAt(1, T1, toCloud(a))});
  EXPECT_EQ(from1.keyframe_id, 1);
}

TEST(ScanContextSubmap, PitchedKeyframeEqualsLevelOne) {
  sc::DescriptorConfig c;
  c.encoding = sc::Encoding::ZMax;
  c.sensor_height_m = 1.0;
  c.empty_value = 0.0f;
  const sc::ScanContextDescriptor d(c);
  const auto level = cellCloud(c, 5);
  const Eigen::Quaterniond lev(Eigen::AngleAxisd(deg(8), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(deg(-3), Eigen::Vector3d::UnitX()));
  // The pitched sensor sees level points p as R_lev⁻¹·p in its base frame.
  sc::LevelledPoints pitched = level;
  const Eigen::Matrix3f Rinv = lev.toRotationMatrix().transpose().cast<float>();
  for (auto& p : pitched.xyz_m) p = Rinv * p;
  auto kf_level = kfAt(1, Eigen::Isometry3d::Identity(), toCloud(level));
  auto kf_pitched = kfAt(1, Eigen::Isometry3d::Identity(), toCloud(pitched));
  kf_pitched->levelling = lev;
  const auto a = d.compute({kf_level});
  const auto b = d.compute({kf_pitched});
  EXPECT_LT((a.cells - b.cells).cwiseAbs().maxCoeff(), 1e-4f);
  // Without levelling the heights differ: the test would notice a missing levelling step.
  kf_pitched->levelling = Eigen::Quaterniond::Identity();
  EXPECT_GT((a.cells - d.compute({kf_pitched}).cells).cwiseAbs().maxCoeff(), 0.5f);
}

TEST(ScanContextSubmap, AugmentationShiftsOriginLaterally) {
  sc::DescriptorConfig c;
  c.augmentation_offsets_m = {0.0, 2.0, -4.0};
  const sc::ScanContextDescriptor d(c);
  const auto kf = sc::testing::keyframe(1, {0, 0, 0}, sc::testing::observe({0, 0, 0}));
  const auto aug = d.computeAugmented({kf});
  ASSERT_EQ(aug.size(), 3u);
  EXPECT_DOUBLE_EQ(aug[1].lateral_offset_m, 2.0);
  // The +2 m descriptor is what a robot 2 m to the left (same heading) would see, but limited to
  // the points the original robot had (its 80 m disc): compare on the shared points only.
  const auto shifted =
      d.fromPoints(sc::accumulateSubmap({sc::testing::keyframe(2, {0, 2, 0}, sc::testing::observe({0, 2, 0}))}));
  EXPECT_LT(d.compare(aug[1], shifted).distance, 0.1);
  EXPECT_LT(d.compare(aug[1], shifted).distance, d.compare(aug[0], shifted).distance);
  sc::DescriptorConfig off;
  EXPECT_EQ(sc::ScanContextDescriptor(off).computeAugmented({kf}).size(), 1u);
}

// A retrieval database as a loop node holds it: the ScanContext behind the SDK Descriptor
// interface (ScanContextPlace), entries and queries as PlaceDescriptors with the prepared data.
class Db {
 public:
  Db(const sc::ScanContextDescriptor& d, lp::RetrievalConfig rc) : place_(d.config()), r_(place_, rc) {}
  void add(const sc::ScanContext& s, const Eigen::Vector3d& p, double travelled) {
    r_.add(place_.wrap(s), p, travelled);
  }
  std::vector<lp::LoopCandidate> query(const sc::ScanContext& q, const Eigen::Vector3d& p, double travelled) const {
    return r_.query(place_.wrap(q), p, travelled);
  }
  std::vector<lp::KeyHit> keySearch(const Eigen::VectorXf& key, const Eigen::Vector3d& p, double travelled,
                                    std::size_t count, lp::KeyIndex index) const {
    return r_.keySearch(key, p, travelled, count, index);
  }
  std::size_t eligibleCount(double travelled) const { return r_.eligibleCount(travelled); }

 private:
  sc::ScanContextPlace place_;
  lp::PlaceRetriever r_;
};

// ---- odometry similarity and retrieval -------------------------------------------------------------

TEST(ScanContextRetrieval, OdometrySimilarityFormula) {
  // 100 m travelled, 12 m apart: err = 7 m, ratio 0.07, d = 1 − exp(−0.0049 / 0.005).
  EXPECT_NEAR(lp::odometrySimilarity({12, 0, 0}, {0, 0, 0}, 100.0, 5.0, 0.05), 1.0 - std::exp(-0.98), 1e-12);
  EXPECT_EQ(lp::odometrySimilarity({4, 3, 0}, {0, 0, 0}, 100.0, 5.0, 0.05), 0.0);  // within slack
  EXPECT_EQ(lp::odometrySimilarity({9, 0, 0}, {0, 0, 0}, 0.0, 5.0, 0.05), 1.0);
  EXPECT_EQ(lp::odometrySimilarity({1, 0, 0}, {0, 0, 0}, 0.0, 5.0, 0.05), 0.0);

  // On a constructed path: a 200 m square loop whose odometry ends 15 m from the start.
  lp::RetrievalConfig rc;
  rc.candidates = 10;
  rc.max_d_odom = 1.0;
  Db retriever(sc::ScanContextDescriptor{}, rc);
  const auto desc = sc::ScanContextDescriptor{}.fromPoints(cellCloud(sc::DescriptorConfig{}, 1));
  std::vector<Eigen::Vector3d> pos;
  for (int i = 0; i <= 40; ++i) {
    const double s = 5.0 * i;  // travelled
    Eigen::Vector3d p = s <= 50    ? Eigen::Vector3d(s, 0, 0)
                        : s <= 100 ? Eigen::Vector3d(50, s - 50, 0)
                        : s <= 150 ? Eigen::Vector3d(150 - s, 50, 0)
                                   : Eigen::Vector3d(0, 200 - s, 0);
    p.x() += 0.1 * s;  // odometry drift in x grows with distance
    pos.push_back(p);
    auto d = desc;
    d.keyframe_id = i;
    retriever.add(d, p, s);
  }
  const Eigen::Vector3d now = pos.back();
  const auto result = retriever.query(desc, now, 200.0);
  ASSERT_EQ(result.size(), 10u);
  for (const auto& c : result) {
    const double traveled = 200.0 - 5.0 * c.keyframe_id;
    const double err = std::max((now - pos[static_cast<std::size_t>(c.keyframe_id)]).norm() - 5.0, 0.0);
    const double expected = 1.0 - std::exp(-std::pow(err / traveled, 2) / (2 * 0.05 * 0.05));
    EXPECT_NEAR(c.d_odom, expected, 1e-12) << c.keyframe_id;
    EXPECT_NEAR(c.joint_cost, c.d_sc + c.d_odom, 1e-12);
  }
}

TEST(ScanContextRetrieval, RecentKeyframesExcludedByDistanceTravelled) {
  for (auto index : {lp::KeyIndex::BruteForce, lp::KeyIndex::KdTree}) {
    lp::RetrievalConfig rc;
    rc.index = index;
    rc.kd_rebuild_min = 4;
    rc.candidates = 100;
    rc.key_candidates = 100;
    rc.max_d_odom = 1.0;
    Db r(sc::ScanContextDescriptor{}, rc);
    const sc::ScanContextDescriptor d;
    for (int i = 0; i <= 20; ++i) {  // 1.5 m apart, each its own appearance
      auto desc = d.fromPoints(cellCloud(d.config(), 100 + i));
      desc.keyframe_id = i;
      r.add(desc, {1.5 * i, 0, 0}, 1.5 * i);
    }
    // Now at 30 m travelled: entries with travelled ≤ 20 m are eligible (0..13).
    EXPECT_EQ(r.eligibleCount(30.0), 14u);
    EXPECT_EQ(r.eligibleCount(5.0), 0u);
    auto q = d.fromPoints(cellCloud(d.config(), 120));  // looks exactly like the newest (id 20)
    const auto res = r.query(q, {30, 0, 0}, 30.0);
    EXPECT_EQ(res.size(), 14u);
    for (const auto& c : res) EXPECT_LE(c.keyframe_id, 13);
    EXPECT_TRUE(r.query(q, {5, 0, 0}, 5.0).empty());
  }
  Db r(sc::ScanContextDescriptor{}, {});
  const auto desc = sc::ScanContextDescriptor{}.fromPoints(cellCloud(sc::DescriptorConfig{}, 1));
  r.add(desc, {0, 0, 0}, 10.0);
  EXPECT_THROW(r.add(desc, {0, 0, 0}, 9.0), std::invalid_argument);
}

TEST(ScanContextRetrieval, TopKOrderOnConstructedDatabase) {
  const sc::ScanContextDescriptor d;
  const auto base = cellCloud(d.config(), 42);
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  lp::RetrievalConfig rc;
  rc.candidates = 3;
  rc.key_candidates = 10;
  rc.max_d_odom = 1.0;
  for (auto coupling : {lp::Coupling::None, lp::Coupling::Odometry}) {
    rc.coupling = coupling;
    Db r(d, rc);
    std::vector<sc::ScanContext> stored;
    for (int i = 0; i < 12; ++i) {
      // Entry i: the base place with intensity noise growing with i, at a growing odometry
      // inconsistency (positions 3·i m off a straight path of 10 m steps).
      auto p = base;
      for (auto& v : p.intensity) v = std::max(1.0f, v + 4.0f * i * noise(rng));
      auto desc = d.fromPoints(p);
      desc.keyframe_id = i;
      stored.push_back(desc);
      r.add(desc, {10.0 * i, 3.0 * (11 - i), 0}, 10.0 * i);
    }
    const auto q = d.fromPoints(base);
    const Eigen::Vector3d now(130, 0, 0);
    const auto res = r.query(q, now, 130.0);
    ASSERT_EQ(res.size(), 3u);
    // Expected: every eligible entry scored by hand, top 3 by the ranking cost. With 12 entries
    // and 10 key candidates the key stage may legitimately drop two; score exactly the ones the
    // key search would keep.
    std::vector<std::pair<double, std::int64_t>> expected;
    const auto hits = r.keySearch(q.ring_key, now, 130.0, 10, lp::KeyIndex::BruteForce);
    for (const auto& h : hits) {
      const auto& e = stored[h.database_index];
      const double dsc = d.compare(q, e).distance;
      const double dodom = lp::odometrySimilarity(now, {10.0 * e.keyframe_id, 3.0 * (11 - e.keyframe_id), 0},
                                                  130.0 - 10.0 * e.keyframe_id, 5.0, 0.05);
      expected.push_back({coupling == lp::Coupling::Odometry ? dsc + dodom : dsc, e.keyframe_id});
    }
    std::sort(expected.begin(), expected.end());
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(res[k].keyframe_id, expected[k].second) << k;
    for (std::size_t k = 1; k < 3; ++k) {
      if (coupling == lp::Coupling::Odometry) {
        EXPECT_LE(res[k - 1].joint_cost, res[k].joint_cost);
      } else {
        EXPECT_LE(res[k - 1].d_sc, res[k].d_sc);
      }
    }
    if (coupling == lp::Coupling::None) {
      EXPECT_EQ(res[0].keyframe_id, 0);  // least noise
    }
  }
}

TEST(ScanContextRetrieval, KdTreeEqualsBruteForce) {
  // Random ring keys from world places; exactness of the KD search with the odometry coordinate.
  const sc::ScanContextDescriptor d;
  for (auto coupling : {lp::Coupling::None, lp::Coupling::Odometry}) {
    lp::RetrievalConfig rc;
    rc.coupling = coupling;
    rc.index = lp::KeyIndex::KdTree;
    rc.kd_rebuild_min = 50;
    Db r(d, rc);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1000, 1000);
    for (int i = 0; i < 700; ++i) {
      const Eigen::Vector3d pose(u(rng), u(rng), 0.0);
      auto desc =
          d.fromPoints(sc::accumulateSubmap({sc::testing::keyframe(i, pose, sc::testing::observe(pose, 80, 3, 8))}));
      r.add(desc, pose, 3.0 * i);
    }
    for (int t = 0; t < 20; ++t) {
      const Eigen::Vector3d pose(u(rng), u(rng), 0.0);
      const auto q =
          d.fromPoints(sc::accumulateSubmap({sc::testing::keyframe(0, pose, sc::testing::observe(pose, 80, 3, 8))}));
      const double travelled = 2000.0 + 7 * t;  // some entries are still excluded
      const auto a = r.keySearch(q.ring_key, pose, travelled, 10, lp::KeyIndex::KdTree);
      const auto b = r.keySearch(q.ring_key, pose, travelled, 10, lp::KeyIndex::BruteForce);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].database_index, b[k].database_index);
        EXPECT_NEAR(a[k].key_distance_sq, b[k].key_distance_sq, 1e-4 * (1 + b[k].key_distance_sq));
      }
    }
  }
}

TEST(ScanContextRetrieval, CouplingResolvesAliasing) {
  // Two identical places 400 m apart (A at the origin, B at x = 400). The robot drives a loop
  // and comes back to A; odometry (drift 2 %) says it is near A. The query looks marginally more
  // like B (B is an exact copy of what the robot sees now, A was seen with some noise), so the
  // appearance-only ranking picks B: wrong. The coupled ranking knows B is implausible.
  const sc::ScanContextDescriptor d;
  const auto place = cellCloud(d.config(), 77);
  auto seen_at_a = place;
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, 3.0f);
  for (auto& v : seen_at_a.intensity) v = std::max(1.0f, v + noise(rng));

  auto run = [&](lp::Coupling coupling) {
    lp::RetrievalConfig rc;
    rc.coupling = coupling;
    Db r(d, rc);
    std::int64_t id = 0;
    auto add = [&](const sc::LevelledPoints& p, const Eigen::Vector3d& pos, double s) {
      auto desc = d.fromPoints(p);
      desc.keyframe_id = id++;
      r.add(desc, pos, s);
    };
    add(seen_at_a, {0, 0, 0}, 0.0);  // id 0: A
    for (int i = 1; i < 40; ++i) add(cellCloud(d.config(), 1000 + i), {10.0 * i, 0, 0}, 10.0 * i);
    add(place, {400, 0, 0}, 400.0);  // id 40: B
    for (int i = 1; i < 40; ++i) add(cellCloud(d.config(), 2000 + i), {400 - 10.0 * i, 5, 0}, 400 + 10.0 * i);
    return r.query(d.fromPoints(place), {16, 3, 0}, 800.0);  // back at A, 16 m odometry drift
  };
  const auto none = run(lp::Coupling::None);
  const auto coupled = run(lp::Coupling::Odometry);
  ASSERT_FALSE(none.empty());
  ASSERT_FALSE(coupled.empty());
  EXPECT_EQ(none.front().keyframe_id, 40);                 // aliased to B
  EXPECT_EQ(coupled.front().keyframe_id, 0);               // the right place
  EXPECT_LT(coupled.front().d_odom, 0.05);                 // 16.3 m off after 800 m: 0.04
  for (const auto& c : coupled) EXPECT_LE(c.d_odom, 0.7);  // B (d_odom ≈ 1) is dropped
}

TEST(ScanContextRetrieval, InitialGuessFromYaw) {
  const sc::ScanContextDescriptor d;
  const auto cloud = cellCloud(d.config(), 8);
  lp::RetrievalConfig rc;
  Db r(d, rc);
  auto c = d.fromPoints(rotated(cloud, deg(-24)));  // candidate sees query points rotated by −24°
  c.keyframe_id = 5;
  r.add(c, {0, 0, 0}, 0.0);
  const auto res = r.query(d.fromPoints(cloud), {1, 0, 0}, 50.0);
  ASSERT_EQ(res.size(), 1u);
  EXPECT_NEAR(res[0].yaw_rad, deg(-24), 1e-9);
  // T_query_candidate maps candidate points into the query frame: Rz(+24°).
  const Eigen::Vector3d p_candidate(10, 0, 0);
  const Eigen::Vector3d p_query = res[0].T_query_candidate * p_candidate;
  EXPECT_NEAR(std::atan2(p_query.y(), p_query.x()), deg(24), 1e-9);
}

// ---- evaluation ----------------------------------------------------------------------------------

TEST(ScanContextEvaluation, RecallAndPrecisionOnConstructedSequence) {
  // Keyframes 0..5 along a line 20 m apart, then 6..9 revisiting 0..3 (within 2 m).
  std::vector<lp::EvalQuery> seq;
  for (int i = 0; i < 6; ++i) seq.push_back({i, i, {20.0 * i, 0, 0}, 20.0 * i, {}});
  for (int i = 6; i < 10; ++i) seq.push_back({i, i, {20.0 * (i - 6), 2, 0}, 20.0 * i, {}});
  auto cand = [](std::int64_t id, double dsc, double joint) {
    lp::LoopCandidate c;
    c.keyframe_id = id;
    c.d_sc = dsc;
    c.joint_cost = joint;
    return c;
  };
  seq[6].results = {cand(0, 0.10, 0.10), cand(3, 0.3, 0.9)};    // right at 1
  seq[7].results = {cand(4, 0.15, 0.40), cand(1, 0.20, 0.22)};  // wrong at 1, right at 2
  seq[8].results = {cand(5, 0.30, 0.95), cand(4, 0.4, 1.0)};    // wrong
  seq[9].results = {};                                          // nothing returned
  seq[5].results = {cand(0, 0.12, 0.95)};                       // no true loop: false positive
  const auto rep = lp::evaluateRetrieval(seq, {6.0, 10.0, 3});
  EXPECT_EQ(rep.queries, 10);
  EXPECT_EQ(rep.queries_with_loop, 4);
  EXPECT_EQ(rep.correct_at_1, 1);
  EXPECT_EQ(rep.correct_at_k, 2);
  EXPECT_DOUBLE_EQ(rep.recall_at_1, 0.25);
  EXPECT_DOUBLE_EQ(rep.recall_at_k, 0.5);
  // d_sc: best-by-d_sc predictions: 0.10 ✓, 0.12 ✗, 0.15 ✗, 0.30 ✗.
  ASSERT_EQ(rep.pr_d_sc.points.size(), 4u);
  EXPECT_DOUBLE_EQ(rep.pr_d_sc.points[0].precision, 1.0);
  EXPECT_DOUBLE_EQ(rep.pr_d_sc.points[0].recall, 0.25);
  EXPECT_DOUBLE_EQ(rep.pr_d_sc.points[1].precision, 0.5);
  EXPECT_DOUBLE_EQ(rep.pr_d_sc.points[3].precision, 0.25);
  // joint: 0.10 ✓, 0.22 ✓ (kf 1 is the joint-best of query 7), 0.95 ✗ (q5), 0.95 ✗ (q8).
  ASSERT_EQ(rep.pr_joint.points.size(), 3u);
  EXPECT_DOUBLE_EQ(rep.pr_joint.points[1].precision, 1.0);
  EXPECT_DOUBLE_EQ(rep.pr_joint.points[1].recall, 0.5);
  EXPECT_DOUBLE_EQ(rep.pr_joint.points[2].precision, 0.5);
  EXPECT_DOUBLE_EQ(rep.pr_joint.average_precision, 0.5);
  EXPECT_GT(rep.pr_joint.max_f1, rep.pr_d_sc.max_f1);
  seq[6].results[0].keyframe_id = 99;
  EXPECT_THROW(lp::evaluateRetrieval(seq), std::invalid_argument);
}

TEST(ScanContextEvaluation, EndToEndOnSimulatedLoop) {
  // A 400 m square driven twice with 1.5 m keyframes; odometry drifts 1 %. Recall@1 on the second
  // lap must be high with the TBV settings.
  const sc::ScanContextDescriptor d;
  Db r(d, {});
  std::vector<lp::EvalQuery> seq;
  const double side = 100.0, step = 1.5;
  std::int64_t id = 0;
  for (double s = 0.0; s < 8 * side; s += step, ++id) {
    const double u = std::fmod(s, 4 * side);
    const int leg = static_cast<int>(u / side);
    const double t = u - leg * side;
    const double yaw = leg * kPi / 2;
    Eigen::Vector3d gt = leg == 0   ? Eigen::Vector3d(t, 0, yaw)
                         : leg == 1 ? Eigen::Vector3d(side, t, yaw)
                         : leg == 2 ? Eigen::Vector3d(side - t, side, yaw)
                                    : Eigen::Vector3d(0, side - t, yaw);
    gt.y() += s > 4 * side ? 1.0 : 0.0;  // second lap 1 m to the side
    const Eigen::Vector3d odom(gt.x() + 0.01 * s, gt.y(), 0.0);
    auto kf = sc::testing::keyframe(id, gt, sc::testing::observe(gt, 80.0, 5));
    const auto desc = d.compute({kf});
    lp::EvalQuery q{id, kf->stamp_ns, {gt.x(), gt.y(), 0.0}, s, r.query(desc, odom, s)};
    seq.push_back(q);
    r.add(desc, odom, s);
  }
  const auto rep = lp::evaluateRetrieval(seq);
  EXPECT_GT(rep.queries_with_loop, 200);
  EXPECT_GT(rep.recall_at_1, 0.9);
  EXPECT_GE(rep.recall_at_k, rep.recall_at_1);
}

TEST(ScanContextParams, SchemaDefaultsMatchConfigs) {
  rslam::ParamSchema s;
  sc::addDescriptorParams(s);
  lp::addRetrievalParams(s);
  rslam::Params p;
  for (const auto& spec : s.specs()) p.set(spec.key, spec.default_value);
  const auto dc = sc::descriptorConfigFromParams(p);
  const auto rc = lp::retrievalConfigFromParams(p);
  EXPECT_EQ(dc.rings, 40);
  EXPECT_EQ(dc.sectors, 120);
  EXPECT_EQ(dc.encoding, sc::Encoding::SumIntensity);
  EXPECT_EQ(dc.empty_value, -1.0f);
  EXPECT_DOUBLE_EQ(dc.fov_deg, 113.0);
  EXPECT_TRUE(dc.augmentation_offsets_m.empty());
  EXPECT_EQ(rc.coupling, lp::Coupling::Odometry);
  EXPECT_EQ(rc.key_candidates, 10);
  EXPECT_DOUBLE_EQ(rc.max_d_odom, 0.7);
  p.set("encoding", std::string("nonsense"));
  EXPECT_THROW(sc::descriptorConfigFromParams(p), std::invalid_argument);
}
