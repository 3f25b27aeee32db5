// Bad input gives one clear paragraph naming the file and what exists: a missing file, a topic
// or field the bag does not have, a truncated bag, a damaged chunk.
#include <gtest/gtest.h>

#include <fstream>

#include "rosbag_test_support.hpp"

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

TEST(BadInput, NotABagFailsAtOpen) {
  const std::string path = (scratchDir() / "text.bag").string();
  std::ofstream(path) << "hello\n";
  const std::string e = errorOf([&] { BagReader(path, BagReaderOptions{}); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("cannot be opened as a ROS1 bag"), std::string::npos) << e;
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
  EXPECT_NE(errorOf([] { isometryFromList({1, 2, 3}, "T_base_radar"); }).find("expected 7 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf([] { isometryFromList({0, 0, 0, 0, 0, 0, 0}, "T_base_radar"); }).find("zero"), std::string::npos);
  const Eigen::Isometry3d T = isometryFromList({0, 0, 0, 0, 0, -0.7071067811865476, 0.7071067811865476}, "T");
  EXPECT_TRUE(T.isApprox(huginToBaseRotation(), 1e-12));
  // x_std = y_hugin, y_std = −x_hugin
  EXPECT_TRUE((T * Eigen::Vector3d(0, 1, 0)).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE((T * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
}
