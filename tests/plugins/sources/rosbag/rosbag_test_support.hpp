// Helpers of the bag tests: where the real TI bag is, scratch folders, reading a whole bag, and
// a minimal Context (a harness for logging, counters and paths only; data always come from bags).
#pragma once
#include <gtest/gtest.h>
#include <rslam/sdk.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "rslam/bagio/bag_reader.hpp"
#include <rslam/testing.hpp>
#include "rslam/testing/scratch.hpp"

namespace rslam::bagio::test {

inline std::string tiBagPath() { return std::string(RSLAM_SHARED_DIR) + "/data/real/ti_mmwave_rospkg_demo.bag"; }

#define RSLAM_REQUIRE_TI_BAG()                                                      \
  do {                                                                              \
    if (!std::filesystem::exists(::rslam::bagio::test::tiBagPath()))                \
      GTEST_SKIP() << "real bag " << ::rslam::bagio::test::tiBagPath()              \
                   << " is absent (shared/ lives beside the repository); skipping"; \
  } while (0)

// The options that read the TI bag: its topics and field names, and trigger stamps because its
// radar header stamps are all zero.
inline BagReaderOptions tiOptions() {
  BagReaderOptions o;
  o.radar_topic = "/ti_mmwave/radar_scan_pcl";
  o.imu_topic = "/sensor_platform/imu";
  o.fields.doppler = "velocity";
  o.fields.power = "intensity";
  o.stamp_source = StampSource::Trigger;
  o.trigger_topic = "/sensor_platform/radar_right/trigger";
  return o;
}

// A fresh folder per test under the gtest temporary folder.
inline std::filesystem::path scratchDir() { return rslam::testing::scratchDir("rslam_rosbag"); }

struct ReadResult {
  std::vector<Message> messages;
  std::vector<std::shared_ptr<const RadarCloud>> clouds;
  std::vector<std::shared_ptr<const ImuSample>> imu;
};

inline ReadResult readAll(BagReader& reader) {
  ReadResult r;
  while (auto m = reader.next()) {
    if (auto c = m->share<RadarCloud>()) r.clouds.push_back(c);
    if (auto i = m->share<ImuSample>()) r.imu.push_back(i);
    r.messages.push_back(std::move(*m));
  }
  return r;
}

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

using rslam::testing::paramsFrom;
using rslam::testing::RecordingEmitter;
using rslam::testing::TestContext;

}  // namespace rslam::bagio::test
