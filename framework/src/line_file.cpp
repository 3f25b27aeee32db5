#include "line_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fs = boost::filesystem;

namespace rslam::detail {

std::string writeWholeFile(const fs::path& path, const std::string& text, bool atomic) {
  const fs::path target = atomic ? fs::path(path.string() + ".partial") : path;
  LineFile f;
  std::string error;
  // The error names the file the user looks for (metrics.json, not metrics.json.partial).
  if (!f.open(target) || !f.write(text) || !f.close(atomic))
    error = "cannot write '" + path.string() + "': " + f.reason();
  if (error.empty() && atomic && std::rename(target.c_str(), path.c_str()) != 0)
    error = "cannot rename '" + target.string() + "' to '" + path.string() + "': " + std::strerror(errno);
  if (!error.empty()) ::unlink(target.c_str());
  return error;
}

}  // namespace rslam::detail
