// Why a file is not a readable bag, said before rosbag_storage is asked (internal to
// rslam_rosbag_io): the folder's bags, the version line, the layout Bag::open trusts, and a cap on
// the library's own console output.
#pragma once
#include <console_bridge/console.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>

#include "rslam/bagio/bag_reader.hpp"

namespace rslam::bagio::detail {

// What the user can pick instead of a missing bag: the bags beside where they pointed.
std::string describeFolder(const std::filesystem::path& path);

// Why `path` is not a ROS1 bag, or "" if it starts like one. rosbag_storage's own message for
// these ("Error reading version line") reads like a damaged bag and sends the user to reindex.
std::string notABagReason(const std::string& path, std::uintmax_t size);

// What is wrong with the parts of the bag Bag::open reads. `header`: the bag header record is
// impossible (nothing can be recovered from such a file); `index`: the index is (a reindex rebuilds
// it from the chunks). A bag cut short — its index beyond the end — is neither: the reindex path
// handles it as before.
struct LayoutDamage {
  std::string header, index;
};

LayoutDamage damagedLayout(const std::string& path, std::uintmax_t size);

// rosbag_storage and cpp_common report every bad record header through console_bridge, two
// lines each on stderr by default; a damaged bag can print thousands before the exception that
// names the damage. This handler prints the first kMaxLibraryLogLines per bag, one line each,
// and counts the rest (BagReaderStats::library_log_lines). console_bridge has one handler per
// process, so it is installed once and never removed (the library may log until exit).
class CappedLibraryLog : public console_bridge::OutputHandler {
 public:
  static CappedLibraryLog& instance() {
    static CappedLibraryLog* handler = [] {
      auto* h = new CappedLibraryLog;  // leaked on purpose, see above
      console_bridge::useOutputHandler(h);
      return h;
    }();
    return *handler;
  }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    std::lock_guard<std::mutex> lock(mutex_);
    ++total_;
    if (printed_ >= kMaxLibraryLogLines) return;
    ++printed_;
    const char* name = level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR  ? "error"
                       : level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN ? "warning"
                                                                          : "info";
    std::cerr << "rosbag_storage " << name << ": " << text << (bag_.empty() ? "" : " (reading '" + bag_ + "')")
              << (printed_ == kMaxLibraryLogLines ? "; further lines are counted, not printed" : "") << "\n";
  }
  // Starts a bag: its first lines are printed again. Returns the running total, the bag's origin.
  std::size_t begin(const std::string& bag) {
    std::lock_guard<std::mutex> lock(mutex_);
    printed_ = 0;
    bag_ = bag;
    return total_;
  }
  std::size_t total() {
    std::lock_guard<std::mutex> lock(mutex_);
    return total_;
  }

 private:
  std::mutex mutex_;
  std::size_t total_ = 0, printed_ = 0;
  std::string bag_;
};

}  // namespace rslam::bagio::detail
