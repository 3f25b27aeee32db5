// Runs the bad-input catalogue (cases.yaml beside this file): for every case a fresh folder is
// made, its input files are written or made by recipe (from the real TI bag or from bytes), the
// real `rslam` binary runs there under a time and memory limit, and the exit code and message
// fragments are checked. A crash, a hang, an exit 0 where an error was due, or a message that
// does not say what is wrong fails the case. See cases.yaml for the format.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct MakeStep {
  std::string file;
  std::string from;  // copy this file first (after ${VAR} expansion)
  std::string text;  // or write this text
  bool have_text = false;
  std::string repeat;  // or write `prefix + repeat × count + suffix`
  long count = 0;
  std::string prefix, suffix;
  long truncate = -1;   // then cut to this many bytes
  long flip_every = 0;  // then invert one byte every N bytes (from offset flip_from)
  long flip_from = 0;
  long random_bytes = -1;  // or write this many pseudo-random bytes
  unsigned seed = 1;
  bool directory = false;  // or make a directory
  std::string tool;        // or run `make_bad_input <tool> <file>` (bad data in a valid container)
};

struct Case {
  std::string name;
  std::vector<MakeStep> make;
  std::vector<std::string> args;
  int exit_code = 0;
  std::vector<std::string> message, absent;
  bool needs_real_bag = false;
  int timeout_s = 120;
};

// gtest prints a parameter on failure: the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string realBag() { return std::string(RSLAM_SHARED_DIR) + "/data/real/ti_mmwave_rospkg_demo.bag"; }

std::string expand(std::string s) {
  const std::vector<std::pair<std::string, std::string>> vars = {
      {"${SRC}", RSLAM_SOURCE_DIR}, {"${REAL_BAG}", realBag()}, {"${BIN}", RSLAM_BINARY_DIR}};
  for (const auto& [k, v] : vars)
    for (std::size_t at = s.find(k); at != std::string::npos; at = s.find(k, at + v.size())) s.replace(at, k.size(), v);
  // ${REPEAT:c:n}: the character c, n times (huge arguments without a huge catalogue).
  for (std::size_t at = s.find("${REPEAT:"); at != std::string::npos; at = s.find("${REPEAT:", at)) {
    const std::size_t end = s.find('}', at);
    if (end == std::string::npos || end < at + 12) break;
    const char c = s[at + 9];
    const std::size_t n = std::stoul(s.substr(at + 11, end - at - 11));
    s.replace(at, end - at + 1, std::string(n, c));
    at += n;
  }
  return s;
}

std::vector<std::string> strings(const YAML::Node& n) {
  std::vector<std::string> out;
  if (!n) return out;
  if (n.IsScalar()) return {n.as<std::string>()};
  for (const auto& x : n) out.push_back(x.as<std::string>());
  return out;
}

std::vector<Case> loadCases() {
  std::vector<Case> cases;
  const YAML::Node root = YAML::LoadFile(RSLAM_CATALOGUE);
  for (const auto& c : root["cases"]) {
    Case k;
    k.name = c["name"].as<std::string>();
    k.args = strings(c["args"]);
    k.exit_code = c["exit"].as<int>();
    k.message = strings(c["message"]);
    k.absent = strings(c["absent"]);
    if (c["timeout_s"]) k.timeout_s = c["timeout_s"].as<int>();
    for (const auto& m : c["make"]) {
      MakeStep s;
      s.file = m["file"].as<std::string>();
      if (m["from"]) s.from = m["from"].as<std::string>();
      if (m["text"]) {
        s.text = m["text"].as<std::string>();
        s.have_text = true;
      }
      if (m["repeat"]) {
        s.repeat = m["repeat"].as<std::string>();
        s.count = m["count"].as<long>();
      }
      if (m["prefix"]) s.prefix = m["prefix"].as<std::string>();
      if (m["suffix"]) s.suffix = m["suffix"].as<std::string>();
      if (m["truncate"]) s.truncate = m["truncate"].as<long>();
      if (m["flip_every"]) s.flip_every = m["flip_every"].as<long>();
      if (m["flip_from"]) s.flip_from = m["flip_from"].as<long>();
      if (m["random_bytes"]) s.random_bytes = m["random_bytes"].as<long>();
      if (m["seed"]) s.seed = m["seed"].as<unsigned>();
      if (m["directory"]) s.directory = m["directory"].as<bool>();
      if (m["tool"]) s.tool = m["tool"].as<std::string>();
      k.needs_real_bag = k.needs_real_bag || s.from.find("${REAL_BAG}") != std::string::npos;
      k.make.push_back(s);
    }
    for (const auto& a : k.args) k.needs_real_bag = k.needs_real_bag || a.find("${REAL_BAG}") != std::string::npos;
    cases.push_back(k);
  }
  return cases;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The tool's exit code for a kind whose writer library this build lacks.
constexpr int kToolUnsupported = 77;

// Makes one input; returns why the case must be skipped (empty: made). A failure of the tool is
// a failed case, with the tool's message.
std::string make(const MakeStep& s, const fs::path& dir) {
  const fs::path path = dir / s.file;
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  if (s.directory) {
    fs::create_directories(path);
    return "";
  }
  if (!s.tool.empty()) {
    const std::string cmd = quote(RSLAM_MAKE_BAD_INPUT) + " " + quote(s.tool) + " " + quote(path.string()) + " 2>&1";
    std::string text;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) throw std::runtime_error("cannot run " + cmd);
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), p)) text += buf.data();
    const int status = pclose(p);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == kToolUnsupported) return text;
    if (code != 0) throw std::runtime_error(cmd + " failed (exit " + std::to_string(code) + "): " + text);
    return "";
  }
  if (!s.from.empty()) {
    fs::copy_file(expand(s.from), path, fs::copy_options::overwrite_existing);
  } else {
    std::ofstream f(path, std::ios::binary);
    if (s.have_text) f << s.text;
    if (!s.repeat.empty()) {
      f << s.prefix;
      for (long i = 0; i < s.count; ++i) f << s.repeat;
      f << s.suffix;
    }
    if (s.random_bytes >= 0) {
      std::mt19937 rng(s.seed);
      for (long i = 0; i < s.random_bytes; ++i) f.put(static_cast<char>(rng() & 0xff));
    }
  }
  if (s.truncate >= 0) fs::resize_file(path, static_cast<std::uintmax_t>(s.truncate));
  if (s.flip_every > 0) {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    const auto size = static_cast<long>(fs::file_size(path));
    for (long at = s.flip_from; at < size; at += s.flip_every) {
      f.seekg(at);
      const int c = f.get();
      f.seekp(at);
      f.put(static_cast<char>(~c));
    }
  }
  return "";
}

class Catalogue : public ::testing::TestWithParam<Case> {};

TEST_P(Catalogue, FailsCleanly) {
  const Case& c = GetParam();
  if (c.needs_real_bag && !fs::exists(realBag())) GTEST_SKIP() << "the real TI bag is not at " << realBag();
  const fs::path dir = fs::path(RSLAM_BINARY_DIR) / "tests" / "bad_input" / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& s : c.make) {
    std::string skip;
    try {
      skip = make(s, dir);
    } catch (const std::exception& e) {
      FAIL() << "making " << s.file << ": " << e.what();
    }
    if (!skip.empty()) GTEST_SKIP() << skip;
  }
  // A 4 GB address-space limit turns a runaway allocation into a failed case, not a dead machine;
  // `timeout` turns a hang into exit 124.
#if defined(__SANITIZE_ADDRESS__)
  // ASan reserves terabytes of shadow address space, which an address-space limit refuses.
  const std::string limit = "";
#else
  const std::string limit = "ulimit -v 4000000 && ";
#endif
  std::string cmd =
      "cd " + quote(dir.string()) + " && " + limit + "timeout " + std::to_string(c.timeout_s) + " " + quote(RSLAM_CLI);
  for (const auto& a : c.args) cmd += " " + quote(expand(a));
  cmd += " < /dev/null 2>&1";
  std::string text;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) text += buf.data();
  const int status = pclose(p);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // RSLAM_CATALOGUE_VERBOSE=1 prints every case's output (to review what users will read).
  if (std::getenv("RSLAM_CATALOGUE_VERBOSE")) std::cout << "[" << c.name << "] exit " << code << "\n" << text << "\n";
  SCOPED_TRACE("command: " + cmd + "\noutput:\n" + text.substr(0, 4000));
  EXPECT_EQ(code, c.exit_code) << "exit code (124: timed out; 134/139: crashed)";
  for (const auto& m : c.message) EXPECT_NE(text.find(expand(m)), std::string::npos) << "message lacks: " << m;
  for (const auto& m : c.absent)
    EXPECT_EQ(text.find(expand(m)), std::string::npos) << "message must not contain: " << m;
  // Whatever the case: no crash report, no sanitizer report, no uncaught exception.
  for (const char* bad : {"Segmentation fault", "terminate called", "Aborted", "AddressSanitizer", "runtime error:"})
    EXPECT_EQ(text.find(bad), std::string::npos) << bad;
  // Nothing floods the terminal.
  EXPECT_LT(std::count(text.begin(), text.end(), '\n'), 200) << "more than 200 lines of output";
  EXPECT_LT(text.size(), 20000u) << "more than 20 000 characters of output (a value quoted back in full?)";
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.name;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(BadInput, Catalogue, ::testing::ValuesIn(loadCases()), caseName);

}  // namespace
