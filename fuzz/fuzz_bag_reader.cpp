// ROS1 bag reader (BagReader): the input is a whole bag file. rosbag_storage opens files by path,
// so it goes through a scratch file. Each input is opened twice, with the TI mmWave topics and
// trigger stamping (the shared real bag's layout) and with the Mine-and-Forest defaults and header
// stamps, so seeds of either kind reach the message decoding. Reindexing is off: it would spawn
// `rosbag reindex` per input. std::exception is the expected failure for a damaged bag.
#include <rslam/rosbag/bag_reader.hpp>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_support.hpp"

namespace {

void readAll(const std::string& path, rslam::bagio::BagReaderOptions options) {
  options.reindex_tool.clear();
  options.on_corrupt = rslam::bagio::CorruptPolicy::Stop;
  try {
    rslam::bagio::BagReader reader(path, options);
    // Bounded: a bag of a few KiB cannot hold more messages than this.
    for (int k = 0; k < 100000; ++k)
      if (!reader.next()) break;
    (void)reader.progress();
    (void)rslam::bagio::describeTopics(reader.topics());
  } catch (const std::exception&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = rslam::fuzz::writeScratch(".bag", data, size);

  rslam::bagio::BagReaderOptions ti;
  ti.radar_topic = "/ti_mmwave/radar_scan_pcl";
  ti.imu_topic = "/sensor_platform/imu";
  ti.fields.doppler = "velocity";
  ti.fields.power = "intensity";
  ti.stamp_source = rslam::bagio::StampSource::Trigger;
  ti.trigger_topic = "/sensor_platform/radar_right/trigger";
  readAll(path, ti);

  readAll(path, rslam::bagio::BagReaderOptions{});
  return 0;
}
