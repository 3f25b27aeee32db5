// k-strongest filter: exactly k bins per row above z_min (the strongest ones), nothing closer
// than min_distance_m, positions from the row's own azimuth and res·(bin + ½).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "rslam/features/kstrongest.hpp"

using namespace rslam;
using rslam::features::kStrongest;
using rslam::features::KStrongestOptions;

namespace {

PolarScan randomScan(int rows, int bins, double res, std::uint32_t seed) {
  PolarScan s;
  s.stamp_ns = 1'000'000'000;
  s.range_resolution_m = res;
  s.bins = bins;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> power(0.0f, 120.0f);
  for (int r = 0; r < rows; ++r) {
    s.azimuth_rad.push_back(2.0 * M_PI * (r + 1) / rows);
    s.azimuth_stamp_ns.push_back(s.stamp_ns + r * 625'000);  // 0.25 s per revolution
  }
  s.power.resize(static_cast<std::size_t>(rows) * bins);
  for (auto& p : s.power) p = std::round(power(rng));  // integer powers: plenty of ties
  // The near field is the strongest part of the image; the filter must ignore it anyway.
  for (int r = 0; r < rows; ++r)
    for (int b = 0; b < bins && s.binRange_m(b) < 2.5; ++b) s.power[static_cast<std::size_t>(r) * bins + b] = 250.0f;
  return s;
}

TEST(KStrongest, KeepsExactlyKStrongestPerRowAboveZmin) {
  const PolarScan scan = randomScan(400, 200, 0.175, 3);
  KStrongestOptions o;  // k 12, z_min 60, min distance 2.5 m
  const RadarCloud c = kStrongest(scan, o);
  c.checkConsistent();
  ASSERT_EQ(c.size(), 400u * 12u);
  const auto& rows = c.extra.at("azimuth_index");
  const auto& dt = c.extra.at("time_offset_s");
  for (int r = 0; r < scan.rows(); ++r) {
    // Reference: powers of eligible bins, sorted descending; the kept set must be the top k.
    std::vector<float> eligible;
    for (int b = 0; b < scan.bins; ++b)
      if (scan.binRange_m(b) >= 2.5 && scan.at(r, b) >= 60.0f) eligible.push_back(scan.at(r, b));
    std::sort(eligible.rbegin(), eligible.rend());
    std::vector<float> kept;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (static_cast<int>(rows[i]) != r) continue;
      kept.push_back(c.power_db[i]);
      const Eigen::Vector3f& p = c.xyz_m[i];
      const double range = std::hypot(p.x(), p.y());
      EXPECT_GE(range, 2.5 - 1e-4);
      EXPECT_GE(c.power_db[i], 60.0f);
      // range = res (bin + ½) for an integer bin; bearing = the row's azimuth.
      const double bin = range / scan.range_resolution_m - 0.5;
      EXPECT_NEAR(bin, std::round(bin), 1e-3);
      EXPECT_NEAR(c.power_db[i], scan.at(r, static_cast<int>(std::lround(bin))), 0.0f);
      const double da = std::remainder(std::atan2(p.y(), p.x()) - scan.azimuth_rad[r], 2.0 * M_PI);
      EXPECT_NEAR(da, 0.0, 1e-5);
      EXPECT_NEAR(dt[i], r * 625e-6, 1e-6);
      EXPECT_FLOAT_EQ(p.z(), 0.0f);
    }
    ASSERT_EQ(kept.size(), 12u) << "row " << r;
    std::sort(kept.rbegin(), kept.rend());
    for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], eligible[i]) << "row " << r;
  }
}

TEST(KStrongest, FewerThanKAboveZminKeepsOnlyThose) {
  PolarScan s;
  s.range_resolution_m = 0.5;
  s.bins = 40;
  s.azimuth_rad = {0.0, M_PI / 2};
  s.power.assign(80, 10.0f);
  s.power[3] = 200.0f;      // row 0, bin 3: 1.75 m < 2.5 m → dropped despite its power
  s.power[10] = 61.0f;      // row 0, bin 10: 5.25 m
  s.power[20] = 59.0f;      // below z_min
  s.power[40 + 7] = 60.0f;  // row 1, bin 7: 3.75 m, exactly z_min → kept
  const RadarCloud c = kStrongest(s, KStrongestOptions{});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c.xyz_m[0].x(), 5.25f, 1e-5);
  EXPECT_NEAR(c.xyz_m[0].y(), 0.0f, 1e-5);
  EXPECT_NEAR(c.xyz_m[1].x(), 0.0f, 1e-5);
  EXPECT_NEAR(c.xyz_m[1].y(), 3.75f, 1e-5);
  EXPECT_EQ(c.extra.at("time_offset_s")[0], 0.0f);  // rows without stamps
}

TEST(KStrongest, MinDistanceBoundaryAndValidation) {
  PolarScan s;
  s.range_resolution_m = 0.25;
  s.bins = 20;
  s.azimuth_rad = {0.0};
  s.power.assign(20, 100.0f);
  KStrongestOptions o;
  o.k = 100;
  o.min_distance_m = 2.625;  // bin 10 is exactly 2.625 m: kept, bin 9 (2.375 m) dropped
  const RadarCloud c = kStrongest(s, o);
  EXPECT_EQ(c.size(), 10u);
  EXPECT_NEAR(c.xyz_m.front().x(), 2.625f, 1e-6);
  o.max_distance_m = 3.2;  // bins 10..12 (2.625, 2.875, 3.125)
  EXPECT_EQ(kStrongest(s, o).size(), 3u);

  PolarScan bad = s;
  bad.power.pop_back();
  EXPECT_THROW(kStrongest(bad, o), std::invalid_argument);
  o.k = 0;
  EXPECT_THROW(kStrongest(s, o), std::invalid_argument);
}

TEST(KStrongest, Deterministic) {
  const PolarScan scan = randomScan(100, 300, 0.0438, 9);
  const RadarCloud a = kStrongest(scan, KStrongestOptions{});
  const RadarCloud b = kStrongest(scan, KStrongestOptions{});
  EXPECT_EQ(a.xyz_m, b.xyz_m);
  EXPECT_EQ(a.power_db, b.power_db);
}

}  // namespace
