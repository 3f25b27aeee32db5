// Trajectory readers of rslam_io: TUM, KITTI and the Mine-and-Forest CSV (stream overloads), and
// the decimal-seconds stamp parser. Properties checked beyond "no crash": a stamp that parses
// prints and parses back to the same nanoseconds, and every TUM pose read, written with
// formatTumLine, reads back with the same stamp (rslam writes TUM files that evo and rslam read).
#include <rslam/io/trajectory_io.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::istringstream in(text);
    const auto poses = rslam::io::readTum(in, "fuzz.tum");
    for (const auto& p : poses) {
      const std::string line = rslam::io::formatTumLine(p);
      std::istringstream again(line + "\n");
      std::vector<rslam::StampedPose> back;
      try {
        back = rslam::io::readTum(again, "roundtrip.tum");
      } catch (const std::exception& e) {
        fail("formatTumLine output does not read back: '" + line + "': " + e.what());
      }
      if (back.size() != 1 || back[0].stamp_ns != p.stamp_ns) fail("TUM round trip changed the stamp: '" + line + "'");
    }
  } catch (const std::exception&) {}
  try {
    std::istringstream in(text);
    (void)rslam::io::readKitti(in, "fuzz.kitti");
  } catch (const std::exception&) {}
  try {
    std::istringstream in(text);
    (void)rslam::io::readDatasetCsv(in, "fuzz.csv");
  } catch (const std::exception&) {}
  const std::string first = text.substr(0, text.find_first_of(" \t\n"));
  try {
    const rslam::StampNs ns = rslam::io::parseStampSeconds(first);
    const std::string printed = rslam::io::formatStampSeconds(ns);
    if (rslam::io::parseStampSeconds(printed) != ns) fail("stamp round trip: '" + first + "' -> '" + printed + "'");
  } catch (const std::invalid_argument&) {}
  return 0;
}
