#include "rslam/framework/run_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <boost/filesystem.hpp>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace fs = boost::filesystem;

namespace rslam {
namespace {

bool sameFile(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

// The file our stdout/stderr write into, when it is inside the folder: not a previous run's file.
bool isOurOutput(const fs::path& entry) {
  struct stat e {};
  if (::lstat(entry.c_str(), &e) != 0 || !S_ISREG(e.st_mode)) return false;
  for (int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    struct stat s {};
    if (::fstat(fd, &s) == 0 && sameFile(e, s)) return true;
  }
  return false;
}

// a == b, or a is a parent of b (both absolute and normalised).
bool coversPath(const fs::path& a, const fs::path& b) {
  const std::string as = a.string(), bs = b.string();
  if (as == bs || as == "/") return true;
  return bs.size() > as.size() && bs.compare(0, as.size(), as) == 0 && bs[as.size()] == '/';
}

std::string listing(const std::vector<fs::path>& entries) {
  std::string s;
  for (std::size_t i = 0; i < entries.size() && i < 5; ++i) s += (i ? ", " : "") + entries[i].filename().string();
  if (entries.size() > 5) s += ", ... (" + std::to_string(entries.size()) + " entries)";
  return s;
}

}  // namespace

std::string prepareOutputFolder(const std::string& dir, bool overwrite, const OutputFolderRules& rules) {
  if (dir.empty()) throw OutputFolderError("the " + rules.what + " is an empty path");
  boost::system::error_code ec;
  const fs::path abs = fs::absolute(dir).lexically_normal();
  const fs::file_status st = fs::status(abs, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw OutputFolderError("the " + rules.what + " '" + abs.string() + "' exists and is not a folder");
  if (!fs::exists(st)) {
    fs::create_directories(abs, ec);
    if (ec) throw OutputFolderError("cannot create the " + rules.what + " '" + abs.string() + "': " + ec.message());
    return fs::canonical(abs).string();
  }
  const fs::path real = fs::canonical(abs, ec);
  if (ec) throw OutputFolderError("cannot resolve the " + rules.what + " '" + abs.string() + "': " + ec.message());
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(real, ec), end; !ec && it != end; it.increment(ec))
    if (!isOurOutput(it->path())) entries.push_back(it->path());
  if (ec) throw OutputFolderError("cannot list the " + rules.what + " '" + real.string() + "': " + ec.message());
  if (entries.empty()) return real.string();
  if (!overwrite)
    throw OutputFolderError("the " + rules.what + " '" + real.string() + "' is not empty (" + listing(entries) +
                            "); choose a new folder, or pass " + rules.flag +
                            " to delete its contents first (one folder holds one run)");
  // --overwrite deletes; be sure it is what we think.
  std::vector<std::pair<fs::path, std::string>> protect = {{"/", "the root folder"}};
  if (const char* home = std::getenv("HOME"); home && *home)
    protect.emplace_back(fs::weakly_canonical(home, ec), "the home folder");
  protect.emplace_back(fs::current_path(ec), "the working folder");
  for (const auto& [p, label] : protect)
    if (!p.empty() && coversPath(real, p))
      throw OutputFolderError(rules.flag + " refused: the " + rules.what + " '" + real.string() + "' is " +
                              (real == p ? label : "a parent of " + label + " '" + p.string() + "'") +
                              "; name the run's own folder");
  bool marked = false;
  for (const auto& m : rules.markers) marked = marked || fs::exists(real / m, ec);
  if (!marked) {
    std::string names;
    for (const auto& m : rules.markers) names += (names.empty() ? "" : " or ") + m;
    throw OutputFolderError(rules.flag + " refused: '" + real.string() + "' does not look like a " + rules.what +
                            " (no " + names + "), it holds " + listing(entries) +
                            "; delete it yourself if it really is to go");
  }
  for (const auto& e : entries) {
    fs::remove_all(e, ec);  // does not follow symbolic links: nothing outside the folder is touched
    if (ec) throw OutputFolderError(rules.flag + ": cannot delete '" + e.string() + "': " + ec.message());
  }
  return real.string();
}

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal);
  }
}

}  // namespace rslam
