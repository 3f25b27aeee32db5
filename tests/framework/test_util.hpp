// Shared helpers of the runtime tests.
#pragma once
#include <boost/filesystem.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace rslam::test {

inline void setTestEnvironment() { ::setenv("RSLAM_TEST_PLUGIN_DIR", RSLAM_TEST_PLUGIN_DIR, 1); }
inline std::string configPath(const std::string& name) { return std::string(RSLAM_TEST_CONFIG_DIR) + "/" + name; }
inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
inline std::string tempDir(const std::string& tag) {
  auto p = boost::filesystem::temp_directory_path() / boost::filesystem::unique_path("rslam-" + tag + "-%%%%%%");
  boost::filesystem::create_directories(p);
  return p.string();
}
inline int countLines(const std::string& text, char skip_prefix = '#') {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != skip_prefix) ++n;
  return n;
}

}  // namespace rslam::test
