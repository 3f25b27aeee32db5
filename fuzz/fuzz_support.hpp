// Helpers shared by the fuzz targets. Several decoders take a path, not bytes (rosbag_storage
// opens files itself, OpenCV's imread too), so the input is written to a per-process scratch file.
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace rslam::fuzz {

// A scratch file under $TMPDIR (or /dev/shm, which avoids disk writes at thousands of runs a
// second), one per process and suffix so that libFuzzer's -jobs/-fork workers do not collide.
inline std::string scratchPath(const char* suffix) {
  const char* dir = std::getenv("TMPDIR");
  std::string base = dir && *dir ? dir : (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
  return base + "/rslam_fuzz_" + std::to_string(getpid()) + suffix;
}

// Writes the input; aborts on failure, since a fuzzer that silently feeds nothing finds nothing.
inline const std::string& writeScratch(const char* suffix, const std::uint8_t* data, std::size_t size) {
  static thread_local std::string path;
  path = scratchPath(suffix);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
  return path;
}

}  // namespace rslam::fuzz
