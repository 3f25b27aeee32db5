// Files of a run folder written so that a run that dies keeps what it wrote (internal to the
// framework library).
#pragma once
#include <fcntl.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <boost/filesystem.hpp>
#include <string>

namespace rslam::detail {

// A file written with one write(2) per line. After a failed write (a full disk) it is cut back to
// its last complete line, so a reader never sees half a pose, and the error is kept to report.
class LineFile {
 public:
  LineFile() = default;
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;
  ~LineFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool open(const boost::filesystem::path& path) {
    path_ = path;
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) error_ = std::strerror(errno);
    return fd_ >= 0;
  }
  bool isOpen() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  bool failed() const { return !error_.empty(); }
  // `text`: whole lines.
  bool write(const std::string& text) {
    if (fd_ < 0 || failed()) return false;
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? std::strerror(errno) : "the system wrote nothing";
        if (::ftruncate(fd_, size_) != 0) {
          // Nothing more to do: the error above is what gets reported.
        }
        return false;
      }
      done += static_cast<std::size_t>(n);
    }
    size_ += static_cast<off_t>(done);
    return true;
  }
  // With `durable`, fsync first: for a file whose presence says the run is complete.
  bool close(bool durable = false) {
    if (fd_ < 0) return !failed();
    if (durable && !failed() && ::fsync(fd_) != 0) error_ = std::strerror(errno);
    if (::close(fd_) != 0 && !failed()) error_ = std::strerror(errno);
    fd_ = -1;
    return !failed();
  }
  std::string describe() const { return "cannot write '" + path_.string() + "': " + error_; }
  const std::string& reason() const { return error_; }

 private:
  boost::filesystem::path path_;
  int fd_ = -1;
  off_t size_ = 0;
  std::string error_;
};

// Writes a whole file; returns "" or the error naming the file. A file that could not be written in
// full is removed, and with `atomic` it appears only complete (written beside, then renamed).
std::string writeWholeFile(const boost::filesystem::path& path, const std::string& text, bool atomic = false);

}  // namespace rslam::detail
