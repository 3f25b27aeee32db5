// Bags written by BagWriter in the Mine-and-Forest layout, read back by BagReader: the round
// trip, non-finite points, empty scans, field datatypes, reordering and duplicates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "rosbag_test_support.hpp"
#include "rslam/bagio/bag_writer.hpp"

using namespace rslam;
using namespace rslam::bagio;
using namespace rslam::bagio::test;

namespace {

constexpr StampNs kT0 = 1700000000LL * 1000000000LL + 123456789LL;  // sub-µs digits must survive

RadarCloud makeCloud(StampNs stamp_ns, int n, int seed) {
  RadarCloud c;
  c.stamp_ns = stamp_ns;
  for (int i = 0; i < n; ++i) {
    const float a = 0.37f * static_cast<float>(i + seed);
    const Eigen::Vector3f p(10.0f * std::cos(a), 10.0f * std::sin(a), 0.1f * static_cast<float>(i % 7) - 0.3f);
    c.push_back(p, 0.25f * static_cast<float>((i + seed) % 9) - 1.0f, 40.0f + static_cast<float>(i));
    c.extra["range"].push_back(p.norm());
  }
  return c;
}

ImuSample makeImu(StampNs stamp_ns, bool with_orientation) {
  ImuSample s;
  s.stamp_ns = stamp_ns;
  s.gyro_radps = Eigen::Vector3d(0.01, -0.02, 0.3 + 1e-9 * static_cast<double>(stamp_ns % 1000));
  s.accel_mps2 = Eigen::Vector3d(0.1, 0.2, 9.81);
  if (with_orientation)
    s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  return s;
}

BagReaderOptions rawOptions() {
  BagReaderOptions o;  // Hugin defaults: topics, field names
  o.base_frame = "";   // keep the bag's frame_id
  return o;
}

}  // namespace

TEST(HuginLayout, EncodesExactlyTheMineAndForestFields) {
  const EncodedCloud e = encodeCloud(makeCloud(kT0, 3, 0), CloudLayout::huginMineAndForest());
  EXPECT_EQ(describeFields(e.fields),
            "x@0 float32, y@4 float32, z@8 float32, doppler@12 float32, power@16 float32, range@20 float32");
  EXPECT_EQ(e.point_step, 24u);
  EXPECT_EQ(e.width, 3u);
  EXPECT_EQ(e.data.size(), 72u);
}

TEST(HuginLayout, RangeIsComputedWhenTheCloudHasNone) {
  RadarCloud c;
  c.push_back(Eigen::Vector3f(3, 4, 0), 0.0f, 1.0f);
  const EncodedCloud e = encodeCloud(c, CloudLayout::huginMineAndForest());
  float range = 0;
  std::memcpy(&range, e.data.data() + 20, 4);
  EXPECT_EQ(range, 5.0f);
}

TEST(WriteRead, HuginBagRoundTripsPointsFieldsStampsAndImuExactly) {
  const auto path = (scratchDir() / "hugin.bag").string();
  std::vector<RadarCloud> clouds;
  std::vector<ImuSample> imus;
  {
    BagWriterOptions w;
    w.radar_receive_delay_s = 0.1;  // like the dataset: radar messages arrive ~0.1 s late
    BagWriter writer(path, w);
    for (int k = 0; k < 20; ++k) {
      clouds.push_back(makeCloud(kT0 + k * 100000000LL, 50 + k, k));
      writer.write(clouds.back());
      for (int j = 0; j < 10; ++j) {
        imus.push_back(makeImu(kT0 + k * 100000000LL + j * 10000000LL + 1, (j % 2) == 0));
        writer.write(imus.back());
      }
    }
  }
  BagReader reader(path, rawOptions());
  const ReadResult r = readAll(reader);
  ASSERT_EQ(r.clouds.size(), clouds.size());
  ASSERT_EQ(r.imu.size(), imus.size());
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    const RadarCloud& a = clouds[k];
    const RadarCloud& b = *r.clouds[k];
    EXPECT_EQ(b.stamp_ns, a.stamp_ns);
    EXPECT_EQ(b.frame_id, "hugin_raf_1");
    ASSERT_EQ(b.size(), a.size());
    EXPECT_EQ(b.xyz_m, a.xyz_m);
    EXPECT_EQ(b.doppler_mps, a.doppler_mps);
    EXPECT_EQ(b.power_db, a.power_db);
    EXPECT_EQ(b.extra, a.extra);  // exactly one extra: range
  }
  for (std::size_t k = 0; k < imus.size(); ++k) {
    const ImuSample& a = imus[k];
    const ImuSample& b = *r.imu[k];
    EXPECT_EQ(b.stamp_ns, a.stamp_ns);
    EXPECT_EQ(b.gyro_radps, a.gyro_radps);
    EXPECT_EQ(b.accel_mps2, a.accel_mps2);
    ASSERT_EQ(b.orientation.has_value(), a.orientation.has_value());
    if (a.orientation) {
      EXPECT_NEAR(b.orientation->angularDistance(*a.orientation), 0.0, 1e-12);
    }
  }
  for (std::size_t k = 1; k < r.messages.size(); ++k) ASSERT_LE(r.messages[k - 1].stamp_ns, r.messages[k].stamp_ns);
  const auto& t = reader.topics();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].topic, "/hugin_raf_1/radar_data");
  EXPECT_EQ(t[0].datatype, "sensor_msgs/PointCloud2");
  EXPECT_EQ(t[1].topic, "/imu/data");
  EXPECT_EQ(t[1].datatype, "sensor_msgs/Imu");
}

TEST(WriteRead, ExtrinsicsAndDopplerSignInvertOnWrite) {
  const auto path = (scratchDir() / "extrinsic.bag").string();
  Eigen::Isometry3d T_base_radar = huginToBaseRotation();
  T_base_radar.translation() = Eigen::Vector3d(0.5, 0.0, 1.2);
  Eigen::Isometry3d T_base_imu = huginToBaseRotation();
  const RadarCloud cloud = makeCloud(kT0, 30, 3);
  const ImuSample imu = makeImu(kT0 + 5, true);
  {
    BagWriterOptions w;
    w.T_base_radar = T_base_radar;
    w.T_base_imu = T_base_imu;
    w.doppler_sign = -1.0;
    BagWriter writer(path, w);
    writer.write(cloud);
    writer.write(imu);
  }
  BagReaderOptions o = rawOptions();
  o.T_base_radar = T_base_radar;
  o.T_base_imu = T_base_imu;
  o.doppler_sign = -1.0;
  o.base_frame = "base_link";
  BagReader reader(path, o);
  const ReadResult r = readAll(reader);
  ASSERT_EQ(r.clouds.size(), 1u);
  ASSERT_EQ(r.imu.size(), 1u);
  EXPECT_EQ(r.clouds[0]->frame_id, "base_link");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_NEAR((r.clouds[0]->xyz_m[i] - cloud.xyz_m[i]).norm(), 0.0, 1e-5);
    EXPECT_EQ(r.clouds[0]->doppler_mps[i], cloud.doppler_mps[i]);
  }
  EXPECT_NEAR((r.imu[0]->gyro_radps - imu.gyro_radps).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.imu[0]->accel_mps2 - imu.accel_mps2).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.imu[0]->orientation->angularDistance(*imu.orientation), 0.0, 1e-9);
}

TEST(WriteRead, NonFinitePointsAreDroppedAndCounted) {
  const auto path = (scratchDir() / "nan.bag").string();
  RadarCloud c = makeCloud(kT0, 10, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  c.xyz_m[1].x() = nan;
  c.xyz_m[4].z() = inf;
  c.doppler_mps[6] = nan;
  c.power_db[8] = -inf;
  c.extra["range"][9] = nan;  // an extra field's NaN does not invalidate the point
  {
    BagWriter writer(path);
    writer.write(c);
  }
  BagReaderOptions o = rawOptions();
  o.imu_topic = "";
  BagReader reader(path, o);
  const ReadResult r = readAll(reader);
  ASSERT_EQ(r.clouds.size(), 1u);
  EXPECT_EQ(r.clouds[0]->size(), 6u);
  EXPECT_EQ(reader.stats().nonfinite_points_dropped, 4u);
  r.clouds[0]->checkConsistent();
  EXPECT_EQ(r.clouds[0]->xyz_m[0], c.xyz_m[0]);
  EXPECT_EQ(r.clouds[0]->xyz_m[1], c.xyz_m[2]);
  EXPECT_TRUE(std::isnan(r.clouds[0]->extra.at("range").back()));
}

TEST(WriteRead, EmptyScansAreEmittedAndCounted) {
  const auto path = (scratchDir() / "empty.bag").string();
  {
    BagWriter writer(path);
    writer.write(makeCloud(kT0, 5, 0));
    RadarCloud empty;
    empty.stamp_ns = kT0 + 100000000;
    writer.write(empty);
    writer.write(makeCloud(kT0 + 200000000, 5, 0));
  }
  BagReaderOptions o = rawOptions();
  o.imu_topic = "";
  BagReader reader(path, o);
  const ReadResult r = readAll(reader);
  ASSERT_EQ(r.clouds.size(), 3u);
  EXPECT_TRUE(r.clouds[1]->empty());
  EXPECT_EQ(r.clouds[1]->stamp_ns, kT0 + 100000000);
  EXPECT_EQ(reader.stats().empty_scans, 1u);
}

TEST(WriteRead, IntegerAndDoubleFieldsAreConvertedAndExtraFloatsKeptByName) {
  const auto path = (scratchDir() / "types.bag").string();
  CloudLayout layout{{{"x", PointType::Float64, "x"},
                      {"y", PointType::Float64, "y"},
                      {"z", PointType::Float32, "z"},
                      {"vel", PointType::Int16, "doppler"},
                      {"snr", PointType::UInt8, "power"},
                      {"noise_db", PointType::Float64, "noise"},
                      {"ring", PointType::UInt16, "ring"}}};
  RadarCloud c;
  c.stamp_ns = kT0;
  c.push_back(Eigen::Vector3f(1.5f, -2.25f, 0.5f), -3.0f, 200.0f);
  c.push_back(Eigen::Vector3f(4.0f, 5.0f, 6.0f), 7.0f, 12.0f);
  c.extra["noise"] = {-90.5f, -91.25f};
  c.extra["ring"] = {3.0f, 4.0f};
  {
    BagWriterOptions w;
    w.layout = layout;
    BagWriter writer(path, w);
    writer.write(c);
  }
  BagReaderOptions o = rawOptions();
  o.imu_topic = "";
  o.fields.doppler = "vel";
  o.fields.power = "snr";
  BagReader reader(path, o);
  const ReadResult r = readAll(reader);
  ASSERT_EQ(r.clouds.size(), 1u);
  const RadarCloud& b = *r.clouds[0];
  EXPECT_EQ(b.xyz_m, c.xyz_m);
  EXPECT_EQ(b.doppler_mps, c.doppler_mps);
  EXPECT_EQ(b.power_db, c.power_db);
  ASSERT_EQ(b.extra.size(), 1u);  // float64 noise_db kept, uint16 ring skipped
  EXPECT_EQ(b.extra.at("noise_db"), c.extra.at("noise"));
}

TEST(Decode, BigEndianPaddedRowsAreReadByName) {
  // Two rows of one point each, point_step 16 with padding, row_step 20, big-endian, fields in
  // an unusual order: the decoder must use names, steps and byte order, never assume a layout.
  std::vector<FieldDesc> fields{
      {"power", 0, 7, 1}, {"z", 4, 7, 1}, {"doppler", 8, 7, 1}, {"y", 12, 3, 1}, {"x", 14, 2, 1}};
  std::vector<std::uint8_t> data(40, 0xAB);
  auto putBE = [&](std::size_t at, const void* v, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(v);
    for (std::size_t i = 0; i < n; ++i) data[at + i] = b[n - 1 - i];
  };
  for (int row = 0; row < 2; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * 20;
    const float power = 10.0f + row, z = -1.5f * (row + 1), doppler = 0.75f;
    const std::int16_t y = static_cast<std::int16_t>(-7 - row);
    const std::uint8_t x = static_cast<std::uint8_t>(200 + row);
    putBE(base + 0, &power, 4);
    putBE(base + 4, &z, 4);
    putBE(base + 8, &doppler, 4);
    putBE(base + 12, &y, 2);
    data[base + 14] = x;
  }
  CloudView v;
  v.stamp_ns = 42;
  v.height = 2;
  v.width = 1;
  v.point_step = 16;
  v.row_step = 20;
  v.is_bigendian = true;
  v.fields = fields;
  v.data = data.data();
  v.data_size = data.size();
  const RadarCloud c = decodeCloud(v, DecodeOptions{});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.xyz_m[0], Eigen::Vector3f(200, -7, -1.5f));
  EXPECT_EQ(c.xyz_m[1], Eigen::Vector3f(201, -8, -3.0f));
  EXPECT_EQ(c.doppler_mps[1], 0.75f);
  EXPECT_EQ(c.power_db[1], 11.0f);

  v.data_size = 30;  // the second row is cut
  const std::string e = errorOf([&] { decodeCloud(v, DecodeOptions{}); });
  EXPECT_NE(e.find("30 bytes"), std::string::npos) << e;
}

TEST(Ordering, LateMessagesWithinTheWindowAreReorderedBeyondItDropped) {
  const auto path = (scratchDir() / "order.bag").string();
  const StampNs ms = 1000000;
  {
    BagWriter writer(path);
    // Receive order (second argument) differs from stamp order.
    writer.write(makeImu(kT0 + 0 * ms, false), kT0 + 1 * ms);
    writer.write(makeImu(kT0 + 10 * ms, false), kT0 + 11 * ms);
    writer.write(makeCloud(kT0 + 5 * ms, 3, 0), kT0 + 105 * ms);  // 100 ms late: reordered
    writer.write(makeImu(kT0 + 20 * ms, false), kT0 + 21 * ms);
    for (int k = 3; k < 200; ++k) writer.write(makeImu(kT0 + k * 10 * ms, false), kT0 + (k * 10 + 1) * ms);
    writer.write(makeCloud(kT0 + 100 * ms, 3, 1), kT0 + 1500 * ms);  // 1.4 s late: beyond 0.5 s
    writer.write(makeImu(kT0 + 1500 * ms, false), kT0 + 1600 * ms);  // duplicate stamp, still buffered
    writer.write(makeImu(kT0 + 1990 * ms, false), kT0 + 1995 * ms);  // duplicate stamp, in time
  }
  BagReader reader(path, rawOptions());
  const ReadResult r = readAll(reader);
  for (std::size_t k = 1; k < r.messages.size(); ++k) ASSERT_LE(r.messages[k - 1].stamp_ns, r.messages[k].stamp_ns);
  ASSERT_EQ(r.clouds.size(), 1u);
  EXPECT_EQ(r.clouds[0]->stamp_ns, kT0 + 5 * ms);
  EXPECT_EQ(r.messages[1].kind(), DataKind::RadarCloud);  // between IMU at 0 and 10 ms
  EXPECT_EQ(r.imu.size(), 200u);
  EXPECT_EQ(reader.stats().dropped_out_of_order, 1u);
  EXPECT_EQ(reader.stats().dropped_duplicate_stamp, 2u);
}

TEST(Ordering, ZeroWindowEmitsInArrivalOrderAndDropsWhatIsLate) {
  const auto path = (scratchDir() / "zero.bag").string();
  const StampNs ms = 1000000;
  {
    BagWriter writer(path);
    writer.write(makeImu(kT0, false), kT0 + 1 * ms);
    writer.write(makeImu(kT0 + 10 * ms, false), kT0 + 11 * ms);
    writer.write(makeCloud(kT0 + 5 * ms, 3, 0), kT0 + 12 * ms);
  }
  BagReaderOptions o = rawOptions();
  o.reorder_window_s = 0.0;
  BagReader reader(path, o);
  const ReadResult r = readAll(reader);
  EXPECT_EQ(r.imu.size(), 2u);
  EXPECT_EQ(r.clouds.size(), 0u);
  EXPECT_EQ(reader.stats().dropped_out_of_order, 1u);
}

TEST(WriteRead, CompressedBagsReadTheSame) {
  for (auto compression : {BagWriterOptions::Compression::Lz4, BagWriterOptions::Compression::Bz2}) {
    const auto path = (scratchDir() / "compressed.bag").string();
    const RadarCloud cloud = makeCloud(kT0, 100, 2);
    {
      BagWriterOptions w;
      w.compression = compression;
      BagWriter writer(path, w);
      writer.write(cloud);
      writer.write(makeImu(kT0 + 1, true));
    }
    BagReader reader(path, rawOptions());
    const ReadResult r = readAll(reader);
    ASSERT_EQ(r.clouds.size(), 1u);
    EXPECT_EQ(r.clouds[0]->xyz_m, cloud.xyz_m);
    EXPECT_EQ(r.imu.size(), 1u);
  }
}
