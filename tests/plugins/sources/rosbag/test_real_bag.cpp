// The real TI mmWave recording (shared/data/real): data no one here wrote — other field names,
// padding in the point layout, empty frame_id, zero radar header stamps, a gyro-only IMU.
#include <gtest/gtest.h>

#include <set>

#include "rosbag_test_support.hpp"

using namespace rslam;
using namespace rslam::bagio;
using namespace rslam::bagio::test;

TEST(RealTiBag, GivesEveryScanPointAndImuSampleWithMappedFields) {
  RSLAM_REQUIRE_TI_BAG();
  BagReader reader(tiBagPath(), tiOptions());
  const ReadResult r = readAll(reader);

  EXPECT_EQ(r.clouds.size(), 412u);
  EXPECT_EQ(r.imu.size(), 8270u);
  std::size_t points = 0;
  for (const auto& c : r.clouds) points += c->size();
  EXPECT_EQ(points, 17872u);
  EXPECT_EQ(reader.stats().points, 17872u);
  EXPECT_EQ(reader.stats().nonfinite_points_dropped, 0u);
  EXPECT_EQ(reader.stats().dropped_out_of_order, 0u);
  EXPECT_EQ(reader.stats().dropped_duplicate_stamp, 0u);
  EXPECT_EQ(reader.stats().dropped_no_trigger, 0u);
  // 413 triggers for 412 scans: the first trigger's scan was published before the recording
  // subscribed to the radar topic.
  EXPECT_EQ(reader.stats().unused_triggers, 1u);
  EXPECT_DOUBLE_EQ(reader.progress(), 1.0);

  // velocity → doppler, intensity → power; nothing else is a float field of this layout.
  bool any_doppler = false;
  for (const auto& c : r.clouds) {
    c->checkConsistent();
    EXPECT_TRUE(c->extra.empty());
    EXPECT_EQ(c->frame_id, "base_link");
    EXPECT_GE(c->size(), 19u);
    EXPECT_LE(c->size(), 87u);
    for (std::size_t i = 0; i < c->size(); ++i) {
      any_doppler |= c->doppler_mps[i] != 0.0f;
      EXPECT_GT(c->power_db[i], 0.0f);  // TI intensity is a positive dB value
    }
  }
  EXPECT_TRUE(any_doppler);
  for (const auto& s : r.imu) EXPECT_FALSE(s->orientation.has_value());
  // At rest, the first sample measures gravity (+9.8 m/s² on z: the ADIS16448 is z up).
  EXPECT_NEAR(r.imu.front()->accel_mps2.norm(), 9.83, 0.1);
}

TEST(RealTiBag, StampsAreNonDecreasingAcrossTopicsAndRadarUsesTheImuClock) {
  RSLAM_REQUIRE_TI_BAG();
  BagReader reader(tiBagPath(), tiOptions());
  const ReadResult r = readAll(reader);
  ASSERT_FALSE(r.messages.empty());
  for (std::size_t k = 1; k < r.messages.size(); ++k)
    ASSERT_LE(r.messages[k - 1].stamp_ns, r.messages[k].stamp_ns) << "message " << k;
  // Trigger stamps share the IMU's clock: radar and IMU time spans overlap within a second.
  EXPECT_NEAR(nsToSeconds(r.clouds.front()->stamp_ns), nsToSeconds(r.imu.front()->stamp_ns), 1.0);
  EXPECT_NEAR(nsToSeconds(r.clouds.back()->stamp_ns), nsToSeconds(r.imu.back()->stamp_ns), 1.0);
  // 10.24 Hz radar: consecutive scans 97.7 ms apart.
  for (std::size_t k = 1; k < r.clouds.size(); ++k)
    EXPECT_NEAR(nsToSeconds(r.clouds[k]->stamp_ns - r.clouds[k - 1]->stamp_ns), 0.0977, 0.002);
}

TEST(RealTiBag, HeaderStampsAreZeroSoDefaultStampSourceExplainsTheAlternatives) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions o = tiOptions();
  o.stamp_source = StampSource::Header;
  BagReader reader(tiBagPath(), o);
  const std::string e = errorOf([&] { readAll(reader); });
  EXPECT_NE(e.find("header stamp is zero"), std::string::npos) << e;
  EXPECT_NE(e.find("trigger"), std::string::npos) << e;
  EXPECT_NE(e.find("receive"), std::string::npos) << e;
  EXPECT_NE(e.find(tiBagPath()), std::string::npos) << e;
}

TEST(RealTiBag, ReceiveStampsGiveTheSameMessages) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions o = tiOptions();
  o.stamp_source = StampSource::Receive;
  BagReader reader(tiBagPath(), o);
  const ReadResult r = readAll(reader);
  EXPECT_EQ(r.clouds.size(), 412u);
  EXPECT_EQ(r.imu.size(), 8270u);
  EXPECT_EQ(r.clouds.front()->stamp_ns, reader.bagBeginNs() + 56965516);  // first scan, 57 ms after the first message
}

TEST(RealTiBag, TimeWindowIsRelativeToTheFirstReceiveTime) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions o = tiOptions();
  o.start_s = 10.0;
  o.duration_s = 5.0;
  BagReader reader(tiBagPath(), o);
  std::size_t scans = 0;
  double last_progress = 0.0;
  while (auto m = reader.next()) {
    if (m->kind() == DataKind::RadarCloud) ++scans;
    EXPECT_GE(reader.progress(), last_progress);
    last_progress = reader.progress();
  }
  // 10.24 Hz × 5 s ≈ 51 scans (± one at each edge, ± the first one lacking its trigger).
  EXPECT_GE(scans, 49u);
  EXPECT_LE(scans, 53u);
  EXPECT_DOUBLE_EQ(reader.progress(), 1.0);
}

TEST(RealTiBag, ExtrinsicsTransformPointsAndImuIntoTheBaseFrame) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions plain = tiOptions();
  plain.duration_s = 2.0;
  BagReaderOptions moved = plain;
  moved.T_base_radar = huginToBaseRotation();
  moved.T_base_radar.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  moved.T_base_imu = huginToBaseRotation();
  BagReader a(tiBagPath(), plain), b(tiBagPath(), moved);
  const ReadResult ra = readAll(a), rb = readAll(b);
  ASSERT_EQ(ra.clouds.size(), rb.clouds.size());
  ASSERT_FALSE(ra.clouds.empty());
  const auto& ca = *ra.clouds.front();
  const auto& cb = *rb.clouds.front();
  for (std::size_t i = 0; i < ca.size(); ++i) {
    // x_std = y_hugin, y_std = −x_hugin, plus the translation; Doppler unchanged.
    EXPECT_NEAR(cb.xyz_m[i].x(), ca.xyz_m[i].y() + 1.0f, 1e-5);
    EXPECT_NEAR(cb.xyz_m[i].y(), -ca.xyz_m[i].x() + 2.0f, 1e-5);
    EXPECT_NEAR(cb.xyz_m[i].z(), ca.xyz_m[i].z() + 3.0f, 1e-5);
    EXPECT_EQ(cb.doppler_mps[i], ca.doppler_mps[i]);
  }
  const auto& ia = *ra.imu.front();
  const auto& ib = *rb.imu.front();
  EXPECT_NEAR(ib.accel_mps2.x(), ia.accel_mps2.y(), 1e-12);
  EXPECT_NEAR(ib.accel_mps2.y(), -ia.accel_mps2.x(), 1e-12);
  EXPECT_NEAR(ib.gyro_radps.z(), ia.gyro_radps.z(), 1e-12);
}

TEST(RealTiBag, DopplerSignFlipNegatesEveryValue) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions o = tiOptions();
  o.duration_s = 20.0;
  BagReaderOptions f = o;
  f.doppler_sign = -1.0;
  BagReader a(tiBagPath(), o), b(tiBagPath(), f);
  const ReadResult ra = readAll(a), rb = readAll(b);
  ASSERT_EQ(ra.clouds.size(), rb.clouds.size());
  for (std::size_t k = 0; k < ra.clouds.size(); ++k)
    for (std::size_t i = 0; i < ra.clouds[k]->size(); ++i)
      ASSERT_EQ(rb.clouds[k]->doppler_mps[i], -ra.clouds[k]->doppler_mps[i]);
}
