// Bad input gives one clear paragraph naming the file and what exists: a missing file, a topic
// or field the bag does not have, a truncated bag, a damaged chunk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "rosbag_test_support.hpp"
#include "rslam/bagio/bag_writer.hpp"

using namespace rslam;
using namespace rslam::bagio;
using namespace rslam::bagio::test;
namespace fs = std::filesystem;

namespace {

std::vector<char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
void writeBytes(const std::string& path, const std::vector<char>& bytes, std::size_t n) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(n));
}

}  // namespace

TEST(BadInput, MissingFileNamesItAndTheBagsBesideIt) {
  const fs::path dir = scratchDir();
  std::ofstream(dir / "forest_1.bag") << "x";
  const std::string missing = (dir / "forest.bag").string();
  const std::string e = errorOf([&] { BagReader(missing, BagReaderOptions{}); });
  EXPECT_NE(e.find(missing), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  EXPECT_NE(e.find("forest_1.bag"), std::string::npos) << e;
}

TEST(BadInput, MissingTopicListsTheBagsTopicsWithTypes) {
  RSLAM_REQUIRE_TI_BAG();
  const std::string e = errorOf([&] { BagReader(tiBagPath(), BagReaderOptions{}); });  // Hugin topics
  EXPECT_NE(e.find(tiBagPath()), std::string::npos) << e;
  EXPECT_NE(e.find("has no topic '/hugin_raf_1/radar_data'"), std::string::npos) << e;
  EXPECT_NE(e.find("/ti_mmwave/radar_scan_pcl (sensor_msgs/PointCloud2, 412 messages)"), std::string::npos) << e;
  EXPECT_NE(e.find("/sensor_platform/imu (sensor_msgs/Imu, 8270 messages)"), std::string::npos) << e;
  EXPECT_NE(e.find("/sensor_platform/baro (sensor_msgs/FluidPressure"), std::string::npos) << e;
  EXPECT_NE(e.find("/sensor_platform/radar_right/trigger (std_msgs/Header"), std::string::npos) << e;
}

TEST(BadInput, TopicOfTheWrongTypeSaysWhichTypeItHas) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions o = tiOptions();
  o.imu_topic = "/sensor_platform/baro";
  const std::string e = errorOf([&] { BagReader(tiBagPath(), o); });
  EXPECT_NE(e.find("of type sensor_msgs/FluidPressure, not sensor_msgs/Imu"), std::string::npos) << e;
  EXPECT_NE(e.find("imu_topic"), std::string::npos) << e;
}

TEST(BadInput, MissingFieldListsTheCloudsFields) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions o = tiOptions();
  o.fields.doppler = "doppler";  // the Hugin name; the TI driver calls it velocity
  BagReader reader(tiBagPath(), o);
  const std::string e = errorOf([&] { readAll(reader); });
  EXPECT_NE(e.find(tiBagPath()), std::string::npos) << e;
  EXPECT_NE(e.find("/ti_mmwave/radar_scan_pcl"), std::string::npos) << e;
  EXPECT_NE(e.find("no field 'doppler'"), std::string::npos) << e;
  EXPECT_NE(e.find("x@0 float32, y@4 float32, z@8 float32, intensity@16 float32, velocity@20 float32"),
            std::string::npos)
      << e;
}

// A bag cut in the middle has lost the index at its end: rosbag_storage's Bag::open seeks to the
// index position written in the file header, now past the end, and throws. The reader rebuilds
// the index of the intact chunks in a copy (`rosbag reindex`, Debian's python3-rosbag), delivers
// that part exactly as the whole bag would, and then fails naming the cut.
namespace {
std::string cutCopy(const fs::path& dir, std::size_t* original_size = nullptr) {
  const auto bytes = readBytes(tiBagPath());
  if (original_size) *original_size = bytes.size();
  const std::string cut = (dir / "cut.bag").string();
  writeBytes(cut, bytes, bytes.size() / 2);
  return cut;
}
}  // namespace

TEST(BadInput, TruncatedBagDeliversItsIntactChunksThenFails) {
  RSLAM_REQUIRE_TI_BAG();
  const fs::path dir = scratchDir();
  std::size_t size = 0;
  const std::string cut = cutCopy(dir, &size);
  BagReaderOptions o = tiOptions();
  o.recovery_dir = (dir / "run").string();
  std::vector<Message> got;
  std::string e;
  {
    BagReader reader(cut, o);
    try {
      while (auto m = reader.next()) got.push_back(std::move(*m));
    } catch (const std::runtime_error& ex) {
      e = ex.what();
    }
    EXPECT_TRUE(reader.stats().corrupt);
    EXPECT_FALSE(reader.stats().recovered_copy.empty());
    EXPECT_TRUE(fs::exists(reader.stats().recovered_copy));
  }
  EXPECT_NE(e.find(cut), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find("recovered"), std::string::npos) << e;
  EXPECT_NE(e.find("on_corrupt: stop"), std::string::npos) << e;
  // The first half of the bag holds two of its five chunks intact (rosbag info: 166 scans).
  std::size_t scans = 0;
  for (const auto& m : got) scans += m.kind() == DataKind::RadarCloud ? 1 : 0;
  EXPECT_EQ(scans, 166u);
  // What was recovered is the start of the whole bag, message for message — up to the last
  // reorder window, where the whole bag sorts in messages of the lost chunks stamped earlier.
  BagReader whole(tiBagPath(), tiOptions());
  ASSERT_FALSE(got.empty());
  const StampNs settled_ns = got.back().stamp_ns - secondsToNs(2.0 * tiOptions().reorder_window_s);
  std::size_t compared = 0;
  for (std::size_t i = 0; i < got.size() && got[i].stamp_ns < settled_ns; ++i, ++compared) {
    auto m = whole.next();
    ASSERT_TRUE(m.has_value());
    ASSERT_EQ(m->stamp_ns, got[i].stamp_ns) << "message " << i;
    ASSERT_EQ(m->kind(), got[i].kind()) << "message " << i;
    if (m->kind() == DataKind::RadarCloud) {
      ASSERT_EQ(m->get<RadarCloud>()->size(), got[i].get<RadarCloud>()->size());
    }
  }
  EXPECT_GT(compared, got.size() - 400);  // ~215 messages per second
  // The original is left as it was.
  EXPECT_EQ(fs::file_size(cut), size / 2);
}

TEST(BadInput, TruncatedBagWithStopPolicyIsAShorterSequence) {
  RSLAM_REQUIRE_TI_BAG();
  const fs::path dir = scratchDir();
  BagReaderOptions o = tiOptions();
  o.on_corrupt = CorruptPolicy::Stop;
  o.recovery_dir = (dir / "run").string();
  BagReader reader(cutCopy(dir), o);
  const ReadResult r = readAll(reader);
  EXPECT_GT(r.messages.size(), 3000u);
  EXPECT_TRUE(reader.stats().corrupt);
  EXPECT_NE(reader.stats().corrupt_message.find("truncated"), std::string::npos);
}

TEST(BadInput, TruncatedBagWithoutAReindexToolFailsAtOpenWithTheRemedy) {
  RSLAM_REQUIRE_TI_BAG();
  const fs::path dir = scratchDir();
  std::size_t size = 0;
  const std::string cut = cutCopy(dir, &size);
  BagReaderOptions o = tiOptions();
  o.reindex_tool = "";
  std::string e = errorOf([&] { BagReader(cut, o); });
  EXPECT_NE(e.find(cut), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(size / 2) + " bytes"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find("python3-rosbag"), std::string::npos) << e;
  o.reindex_tool = "/nonexistent/rosbag";
  o.recovery_dir = (dir / "run").string();
  e = errorOf([&] { BagReader(cut, o); });
  EXPECT_NE(e.find(cut), std::string::npos) << e;
  EXPECT_NE(e.find("failed"), std::string::npos) << e;
  EXPECT_NE(e.find("/nonexistent/rosbag"), std::string::npos) << e;
}

TEST(BadInput, BagCutBeforeItsFirstChunkNamesWhatSurvived) {
  RSLAM_REQUIRE_TI_BAG();
  const fs::path dir = scratchDir();
  const auto bytes = readBytes(tiBagPath());
  const std::string cut = (dir / "stub.bag").string();
  writeBytes(cut, bytes, 100);
  BagReaderOptions o = tiOptions();
  o.recovery_dir = (dir / "run").string();
  const std::string e = errorOf([&] { BagReader(cut, o); });
  EXPECT_NE(e.find(cut), std::string::npos) << e;
  EXPECT_NE(e.find("Nothing of /ti_mmwave/radar_scan_pcl survived"), std::string::npos) << e;
}

// A file that does not start with the ROS1 version line is refused as such, without the
// reindex attempt (whose advice, "install python3-rosbag", and Python traceback misled).
TEST(BadInput, NotABagFailsAtOpenSayingWhy) {
  const fs::path dir = scratchDir();
  BagReaderOptions o;
  o.recovery_dir = (dir / "run").string();
  const std::string text = (dir / "text.bag").string();
  std::ofstream(text) << "hello\n";
  std::string e = errorOf([&] { BagReader(text, o); });
  EXPECT_NE(e.find("'" + text +
                   "' (6 bytes) is not a ROS1 bag: it does not start with the ROS1 bag version line "
                   "'#ROSBAG V2.0' (its first bytes: 'hello\\x0A')"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("python3-rosbag"), std::string::npos) << e;

  const std::string empty = (dir / "empty.bag").string();
  std::ofstream{empty};
  e = errorOf([&] { BagReader(empty, o); });
  EXPECT_NE(e.find("'" + empty + "' (0 bytes) is not a ROS1 bag: the file is empty"), std::string::npos) << e;
  EXPECT_EQ(e.find("python3-rosbag"), std::string::npos) << e;

  const std::string db3 = (dir / "ros2.bag").string();
  std::ofstream(db3, std::ios::binary) << std::string("SQLite format 3\0", 16) << std::string(4000, '\x01');
  e = errorOf([&] { BagReader(db3, o); });
  EXPECT_NE(e.find("not a ROS1 bag"), std::string::npos) << e;
  EXPECT_NE(e.find("perhaps a ROS2 bag"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir / "run" / "recovered_bags")) << "no repair is attempted";
}

// The version line, then noise: it looks like a bag, reindexing fails, and the error says so in
// a sentence, not with the reindex tool's Python traceback.
TEST(BadInput, BagBeyondRepairFailsWithoutATraceback) {
  const fs::path dir = scratchDir();
  std::string bytes = "#ROSBAG V2.0\n";
  std::uint32_t x = 12345;
  for (int i = 0; i < 5000; ++i) bytes += static_cast<char>((x = x * 1664525u + 1013904223u) >> 24);
  const std::string path = (dir / "noise.bag").string();
  std::ofstream(path, std::ios::binary) << bytes;
  BagReaderOptions o;
  o.recovery_dir = (dir / "run").string();
  const std::string e = errorOf([&] { BagReader(path, o); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_EQ(e.find("most recent call last"), std::string::npos) << e;
  EXPECT_EQ(e.find("File \""), std::string::npos) << e;
  EXPECT_NE(e.find("copy the bag again"), std::string::npos) << e;
}

namespace {
// The real bag with its middle overwritten: the index (at the end) is intact, one chunk is not.
std::string damagedCopy() {
  auto bytes = readBytes(tiBagPath());
  const std::size_t mid = bytes.size() / 2;
  for (std::size_t i = mid; i < mid + 4096; ++i) bytes[i] = static_cast<char>(0xFF);
  const std::string path = (scratchDir() / "damaged.bag").string();
  writeBytes(path, bytes, bytes.size());
  return path;
}
}  // namespace

TEST(BadInput, DamagedChunkDeliversTheIntactPartThenFails) {
  RSLAM_REQUIRE_TI_BAG();
  const std::string path = damagedCopy();
  BagReader reader(path, tiOptions());
  std::size_t delivered = 0;
  StampNs last = 0;
  std::string e;
  try {
    while (auto m = reader.next()) {
      ASSERT_GE(m->stamp_ns, last);
      last = m->stamp_ns;
      ++delivered;
    }
  } catch (const std::runtime_error& ex) {
    e = ex.what();
  }
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("damaged"), std::string::npos) << e;
  EXPECT_NE(e.find("on_corrupt: stop"), std::string::npos) << e;
  // The damage sits in the third of five chunks: the first two (~40 % of the bag) come through.
  EXPECT_GT(delivered, 3000u);
  EXPECT_LT(delivered, 8682u);
  EXPECT_TRUE(reader.stats().corrupt);
  EXPECT_FALSE(reader.next().has_value());  // the error is raised once
}

TEST(BadInput, DamagedChunkWithStopPolicyEndsTheDataAndFlagsIt) {
  RSLAM_REQUIRE_TI_BAG();
  const std::string path = damagedCopy();
  BagReaderOptions o = tiOptions();
  o.on_corrupt = CorruptPolicy::Stop;
  BagReader reader(path, o);
  const ReadResult r = readAll(reader);
  EXPECT_GT(r.messages.size(), 3000u);
  EXPECT_TRUE(reader.stats().corrupt);
  EXPECT_NE(reader.stats().corrupt_message.find(path), std::string::npos);
  EXPECT_DOUBLE_EQ(reader.progress(), 1.0);
}

TEST(BadInput, StartBeyondTheBagIsAnError) {
  RSLAM_REQUIRE_TI_BAG();
  BagReaderOptions o = tiOptions();
  o.start_s = 100.0;
  const std::string e = errorOf([&] { BagReader(tiBagPath(), o); });
  EXPECT_NE(e.find("start_s"), std::string::npos) << e;
  EXPECT_NE(e.find("40.2"), std::string::npos) << e;
}

TEST(BadInput, ExtrinsicListsAreChecked) {
  EXPECT_NE(errorOf([] {
              rslam::poseFromList({1, 2, 3}, "T_base_radar");
            }).find("expected 7 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              rslam::poseFromList({0, 0, 0, 0, 0, 0, 0}, "T_base_radar");
            }).find("not unit (norm 0"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              rslam::poseFromList({0, 0, 0, 0, 0, 0, 2}, "T_base_radar");
            }).find("not unit (norm 2"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              rslam::poseFromList({0, 0, NAN, 0, 0, 0, 1}, "T_base_radar");
            }).find("NaN"),
            std::string::npos);
  const Eigen::Isometry3d T = rslam::poseFromList({0, 0, 0, 0, 0, -0.7071067811865476, 0.7071067811865476}, "T");
  EXPECT_TRUE(T.isApprox(huginToBaseRotation(), 1e-12));
  // x_std = y_hugin, y_std = −x_hugin
  EXPECT_TRUE((T * Eigen::Vector3d(0, 1, 0)).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE((T * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
}

// Malformed or implausible data inside a well-formed bag, written with the repo's BagWriter.
namespace {

constexpr StampNs kT0 = 1'600'000'000'000'000'000LL;

struct RawCloud {
  std::vector<FieldDesc> fields;
  std::uint32_t height = 1, width = 0, point_step = 0;
  std::vector<std::uint8_t> data;
};

void writeRawClouds(BagWriter& w, const RawCloud& c, int n) {
  for (int k = 0; k < n; ++k) {
    CloudView v;
    v.stamp_ns = kT0 + k * 100'000'000LL;
    v.fields = c.fields;
    v.height = c.height;
    v.width = c.width;
    v.point_step = c.point_step;
    v.row_step = c.point_step * c.width;
    v.data = c.data.data();
    v.data_size = c.data.size();
    w.writeRaw(v);
  }
}

BagReaderOptions radarOnly() {
  BagReaderOptions o;
  o.imu_topic = "";
  return o;
}

}  // namespace

TEST(BadInput, OverlappingFieldsNameTheTopicAndBothFields) {
  // z written as float64 at offset 8 covers doppler@12: z would be read from half of each.
  RawCloud c;
  c.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 8, 1}, {"doppler", 12, 7, 1}, {"power", 16, 7, 1}};
  c.width = 3;
  c.point_step = 20;
  c.data.assign(60, 0);
  const std::string path = (scratchDir() / "overlap.bag").string();
  {
    BagWriter w(path);
    writeRawClouds(w, c, 2);
  }
  BagReader reader(path, radarOnly());
  const std::string e = errorOf([&] { readAll(reader); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("topic '/hugin_raf_1/radar_data'"), std::string::npos) << e;
  EXPECT_NE(e.find("fields 'z'@8 float64 (bytes 8–15) and 'doppler'@12 float32 (bytes 12–15) overlap"),
            std::string::npos)
      << e;
}

TEST(BadInput, HeightZeroCloudsAreAnErrorNotEmptyScans) {
  RawCloud c;
  c.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"doppler", 12, 7, 1}, {"power", 16, 7, 1}};
  c.height = 0;
  c.width = 4;
  c.point_step = 20;
  c.data.assign(80, 0);
  const std::string path = (scratchDir() / "height0.bag").string();
  {
    BagWriter w(path);
    writeRawClouds(w, c, 3);
  }
  BagReader reader(path, radarOnly());
  const std::string e = errorOf([&] { readAll(reader); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("topic '/hugin_raf_1/radar_data'"), std::string::npos) << e;
  EXPECT_NE(e.find("height 0 but width 4 and 80 bytes of data"), std::string::npos) << e;

  // A truly empty scan (width 0, no data) stays an empty scan.
  c.height = 1;
  c.width = 0;
  c.data.clear();
  const std::string empty = (scratchDir() / "empty_scans.bag").string();
  {
    BagWriter w(empty);
    writeRawClouds(w, c, 3);
  }
  BagReader ok(empty, radarOnly());
  const ReadResult r = readAll(ok);
  EXPECT_EQ(r.clouds.size(), 3u);
  EXPECT_EQ(ok.stats().empty_scans, 3u);
}

namespace {
// 200 IMU samples at 100 Hz and a scan every 0.1 s; samples [first_bad, first_bad + bad) get a
// NaN gyro (nan_orientation: a NaN AHRS quaternion instead).
std::string imuBag(const std::string& name, int first_bad, int bad, bool nan_orientation) {
  const std::string path = (scratchDir() / name).string();
  BagWriter w(path);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 200; ++k) {
    ImuSample s;
    s.stamp_ns = kT0 + k * 10'000'000LL;
    s.gyro_radps = Eigen::Vector3d(0.01, 0.0, 0.1);
    s.accel_mps2 = Eigen::Vector3d(0.0, 0.0, 9.81);
    s.orientation = Eigen::Quaterniond::Identity();
    if (k >= first_bad && k < first_bad + bad) {
      if (nan_orientation)
        s.orientation = Eigen::Quaterniond(nan, nan, nan, nan);
      else
        s.gyro_radps = Eigen::Vector3d(nan, nan, nan);
    }
    w.write(s);
    if (k % 10 == 0) {
      RadarCloud c;
      c.stamp_ns = s.stamp_ns + 1;
      c.push_back(Eigen::Vector3f(10, 0, 0), 0.0f, 30.0f);
      w.write(c);
    }
  }
  return path;
}
}  // namespace

TEST(BadInput, NanImuIsCountedAndAnErrorAboveTheDeclaredFraction) {
  // An AHRS sending NaN for every sample: the error comes at the 100th message, naming the topic.
  {
    BagReader reader(imuBag("nan_ahrs.bag", 0, 200, true), BagReaderOptions{});
    const std::string e = errorOf([&] { readAll(reader); });
    EXPECT_NE(e.find("topic '/imu/data': 100 of the first 100 IMU messages (100.00 %) have a NaN or infinite gyro, "
                     "accelerometer or orientation"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("max_nonfinite_imu_fraction 0.05"), std::string::npos) << e;
  }
  // NaN gyro in 20 of 200 (from the 150th on). Accepted on request, and counted.
  {
    const std::string path = imuBag("nan_gyro.bag", 150, 20, false);
    BagReader reader(path, BagReaderOptions{});
    const std::string e = errorOf([&] { readAll(reader); });
    // Checked as it goes: 8 NaN samples in the first 158 are the first share above 5 %.
    EXPECT_NE(e.find("8 of the first 158 IMU messages (5.06 %)"), std::string::npos) << e;
    EXPECT_NE(e.find("(8 without a finite gyro and accelerometer)"), std::string::npos) << e;
    BagReaderOptions o;
    o.max_nonfinite_imu_fraction = 1.0;
    BagReader accepting(path, o);
    const ReadResult r = readAll(accepting);
    EXPECT_EQ(r.imu.size(), 180u);  // the NaN samples are dropped
    EXPECT_EQ(accepting.stats().nonfinite_imu, 20u);
    EXPECT_EQ(accepting.stats().dropped_nonfinite_imu, 20u);
    for (const auto& s : r.imu) EXPECT_TRUE(s->gyro_radps.allFinite());
  }
  // A few NaN orientations (2 %): delivered without orientation, counted, no error.
  {
    BagReader reader(imuBag("few_nan.bag", 50, 4, true), BagReaderOptions{});
    const ReadResult r = readAll(reader);
    EXPECT_EQ(r.imu.size(), 200u);
    EXPECT_EQ(reader.stats().nonfinite_imu, 4u);
    EXPECT_EQ(reader.stats().dropped_nonfinite_imu, 0u);
    std::size_t without = 0;
    for (const auto& s : r.imu) without += s->orientation ? 0 : 1;
    EXPECT_EQ(without, 4u);
  }
}

TEST(BadInput, TriggersOutOfOrderAreCounted) {
  // Trigger k precedes scan k by 20 ms of receive time; triggers 3 and 6 carry stamps earlier
  // than the trigger before them.
  const std::string path = (scratchDir() / "triggers.bag").string();
  {
    BagWriter w(path);
    for (int k = 0; k < 10; ++k) {
      const StampNs receive = kT0 + k * 100'000'000LL;
      const StampNs stamp = (k == 3 || k == 6) ? receive - 150'000'000LL : receive;
      w.writeTrigger("/radar/trigger", stamp, receive);
      RadarCloud c;
      c.stamp_ns = receive + 20'000'000LL;
      c.push_back(Eigen::Vector3f(10, 0, 0), 0.0f, 30.0f);
      w.write(c, receive + 20'000'000LL);
    }
  }
  BagReaderOptions o = radarOnly();
  o.stamp_source = StampSource::Trigger;
  o.trigger_topic = "/radar/trigger";
  BagReader reader(path, o);
  const ReadResult r = readAll(reader);
  EXPECT_EQ(reader.stats().triggers_out_of_order, 2u);
  EXPECT_EQ(r.clouds.size(), 10u);
  for (std::size_t k = 1; k < r.clouds.size(); ++k) EXPECT_LE(r.clouds[k - 1]->stamp_ns, r.clouds[k]->stamp_ns);
}
