// ROS1 bag reader (BagReader): the input is a whole bag file. rosbag_storage opens files by path,
// so it goes through a scratch file. Each input is opened twice, with the TI mmWave topics and
// trigger stamping (the shared real bag's layout) and with the Mine-and-Forest defaults and header
// stamps, so seeds of either kind reach the message decoding. Reindexing is off: it would spawn
// `rosbag reindex` per input. std::exception is the expected failure for a damaged bag.
#include <rslam/bagio/bag_reader.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>

#include "fuzz_support.hpp"

namespace {

// Two known faults of Debian's rosbag_storage / roscpp_core (not instrumented, not ours; see
// docs/testing.md), which rslam's reader does not guard against yet:
// - it allocates each record's buffer from the record's uint32 length fields before comparing
//   them with the file size, so a damaged length makes it ask for up to 4 GiB (under ASan ~1 s per
//   input: such inputs would take nearly all the fuzzing time);
// - ros::Header::parse reads a header field of the length the field claims even past the end of
//   the header: a heap over-read (tests/fuzz_regressions, DISABLED_ until the reader checks).
// Inputs that trip either in a top-level record are skipped, so the fuzzer spends its time past
// them; records inside chunks are left to the fuzzer (and to -malloc_limit_mb in run-fuzz.sh).
bool topLevelLengthsFit(const std::uint8_t* data, std::size_t size) {
  static const char kMagic[] = "#ROSBAG V2.0\n";
  const std::size_t magic = sizeof(kMagic) - 1;
  if (size < magic || std::memcmp(data, kMagic, magic) != 0) return true;  // refused before rosbag
  std::size_t pos = magic;
  auto u32 = [&](std::size_t at) {
    return std::uint32_t{data[at]} | std::uint32_t{data[at + 1]} << 8 | std::uint32_t{data[at + 2]} << 16 |
           std::uint32_t{data[at + 3]} << 24;
  };
  while (pos + 4 <= size) {
    const std::size_t header_len = u32(pos);
    if (header_len > size - pos - 4) return false;
    // Header fields: uint32 length + "name=value", each within the header.
    for (std::size_t f = pos + 4, end = pos + 4 + header_len; f < end;) {
      if (end - f < 4) return false;
      const std::size_t field_len = u32(f);
      if (field_len > end - f - 4) return false;
      f += 4 + field_len;
    }
    pos += 4 + header_len;
    if (pos + 4 > size) return true;
    const std::size_t data_len = u32(pos);
    if (data_len > size - pos - 4) return false;
    pos += 4 + data_len;
  }
  return true;
}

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
  } catch (const std::exception&) {}
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!topLevelLengthsFit(data, size)) return -1;  // -1: not added to the corpus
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
