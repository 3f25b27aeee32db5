// Crashing inputs found by the libFuzzer targets in fuzz/, reduced to what triggers the bug.
// Without a sanitizer most of these "pass" even unfixed (the undefined behaviour is silent), which
// is why they also run under make test-sanitize.
#include <gtest/gtest.h>
#include <rslam/oxford/polar_png.hpp>
#include <rslam/bagio/bag_reader.hpp>
#include <rslam/bagio/cloud_codec.hpp>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using rslam::bagio::CloudView;
using rslam::bagio::FieldDesc;

std::vector<FieldDesc> huginFields() {
  std::vector<FieldDesc> fields;
  std::uint32_t offset = 0;
  for (const char* name : {"x", "y", "z", "doppler", "power"}) {
    fields.push_back({name, offset, 7, 1});  // float32
    offset += 4;
  }
  return fields;
}

// fuzz_cloud_codec: width 0 with a huge height and no data walked ~10^9 rows, offsetting a null
// data pointer (UBSan: "applying non-zero offset to null pointer").
TEST(FuzzRegression, CloudWidthZeroHugeHeightNoData) {
  CloudView view;
  view.height = 998817024;
  view.width = 0;
  view.point_step = 20;
  view.row_step = 889192448;
  view.fields = huginFields();
  view.data = nullptr;
  view.data_size = 0;
  const rslam::RadarCloud cloud = rslam::bagio::decodeCloud(view, rslam::bagio::DecodeOptions{});
  EXPECT_EQ(cloud.size(), 0u);
}

// fuzz_polar_png: a valid row whose capture time (int64 µs) times 1000 overflows int64 ns.
TEST(FuzzRegression, PolarRowStampOverflowIsAnError) {
  const std::int64_t stamp_us = 4613233149291289457LL;
  std::vector<std::uint8_t> row(12, 0);
  for (int b = 0; b < 8; ++b) row[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(stamp_us >> (8 * b));
  row[10] = rslam::oxford::kValidRow;  // encoder 0, valid
  EXPECT_THROW(rslam::oxford::decodePolarImage(row.data(), 1, 12, 1000, rslam::oxford::PolarFormat{}, "fuzz"),
               std::runtime_error);
}

// fuzz_oxford_text: gt/radar_odometry.csv with a 17-digit source stamp (µs) that overflows in ns.
TEST(FuzzRegression, OdometryCsvStampOverflowIsAnError) {
  const auto path =
      std::filesystem::temp_directory_path() / ("rslam_fuzz_regression_" + std::to_string(getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << "source_radar_timestamp,destination_radar_timestamp,x,y,z,roll,pitch,yaw\n"
        << "15471131046603776,1547131046353776,1,0,0,0,0,0\n";
  }
  EXPECT_THROW(rslam::oxford::readRadarOdometryCsv(path.string(), rslam::oxford::GroundTruthAxes::ForwardRightDown),
               std::runtime_error);
  std::filesystem::remove(path);
}

// The same overflow through a scan file's name (readPolarPng takes the stamp from it).
TEST(FuzzRegression, FileNameStampOverflowIsAnError) {
  EXPECT_THROW(rslam::oxford::fromMicroseconds(9223372036854775LL + 1), std::range_error);
  EXPECT_THROW(rslam::oxford::fromMicroseconds(-9223372036854775LL - 1), std::range_error);
  EXPECT_EQ(rslam::oxford::fromMicroseconds(9223372036854775LL), 9223372036854775000LL);
}

// fuzz_bag_reader: the bag's file header record is 69 bytes, but its first field claims 261892
// bytes. ros::Header::parse (Debian's roscpp_core, called by rosbag_storage's Bag::open) copies
// the claimed length: an ASan heap-buffer-overflow read inside the library, before rslam sees any
// of it. BagReader now walks the record layout against the file before rosbag_storage opens it.
TEST(FuzzRegression, BagHeaderFieldLongerThanHeaderIsAnError) {
  std::string bag = "#ROSBAG V2.0\n";
  auto put32 = [&](std::uint32_t v) {
    for (int b = 0; b < 4; ++b) bag.push_back(static_cast<char>(v >> (8 * b)));
  };
  std::string header;
  auto field = [&](std::uint32_t claimed, const std::string& text) {
    for (int b = 0; b < 4; ++b) header.push_back(static_cast<char>(claimed >> (8 * b)));
    header += text;
  };
  field(0x0003ff04, std::string("op=\x03", 4));  // claims 261892 bytes, has 4
  field(18, std::string("index_pos=\x91\x7c\0\0\0\0\0\0", 18));
  field(15, std::string("conn_count=\x03\0\0\0", 15));
  field(16, std::string("chunk_count=\x03\0\0\0", 16));
  put32(static_cast<std::uint32_t>(header.size()));
  bag += header;
  put32(4027);
  bag += std::string(4027, ' ');
  const auto path =
      std::filesystem::temp_directory_path() / ("rslam_fuzz_regression_" + std::to_string(getpid()) + ".bag");
  {
    std::ofstream out(path, std::ios::binary);
    out << bag;
  }
  rslam::bagio::BagReaderOptions options;
  options.reindex_tool.clear();
  try {
    rslam::bagio::BagReader reader(path.string(), options);
    ADD_FAILURE() << "a bag whose header field overruns its header was opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is damaged: the record at byte 13: a header field claims 261892 bytes"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
