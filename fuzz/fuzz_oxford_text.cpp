// The Oxford dataset's text files: radar.timestamps (readTimestampsFile) and
// gt/radar_odometry.csv (readRadarOdometryCsv), plus file-name stamps (stampFromFileName). The
// readers take paths, so the input goes through a scratch file.
#include <rslam/oxford/polar_png.hpp>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = rslam::fuzz::writeScratch(".txt", data, size);
  try {
    (void)rslam::oxford::readTimestampsFile(path);
  } catch (const std::exception&) {}
  for (auto axes : {rslam::oxford::GroundTruthAxes::ForwardRightDown, rslam::oxford::GroundTruthAxes::ForwardLeftUp}) {
    try {
      rslam::oxford::OdometryCsvStats stats;
      (void)rslam::oxford::readRadarOdometryCsv(path, axes, &stats);
    } catch (const std::exception&) {}
  }
  const std::string name(reinterpret_cast<const char*>(data), size < 64 ? size : 64);
  if (const auto stamp = rslam::oxford::stampFromFileName(name)) (void)rslam::oxford::fileNameForStamp(*stamp);
  return 0;
}
