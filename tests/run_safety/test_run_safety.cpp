// The real rslam binary on small simulated runs, as a user hits it: Ctrl-C / kill / hang-up, a full
// disk, a reused --out, an interrupted `rslam sim`. Each test asserts what is on disk afterwards.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace fs = boost::filesystem;

namespace {

const std::string kRslam = std::string(RSLAM_BINARY_DIR) + "/bin/rslam";
const std::string kOdometry = std::string(RSLAM_SOURCE_DIR) + "/configs/radar4d/odometry.yaml";
const std::string kTbv = std::string(RSLAM_SOURCE_DIR) + "/configs/radar4d/tbv.yaml";
const std::vector<std::string> kSmall = {"--set", "nodes.data.params.world=small"};

std::string readFile(const fs::path& p) {
  std::ifstream in(p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tempDir(const std::string& tag) {
  const fs::path p = fs::temp_directory_path() / fs::unique_path("rslam-safety-" + tag + "-%%%%%%");
  fs::create_directories(p);
  return p.string();
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The real binary as a child process, its stdout+stderr into a file (no shell in between, so the
// signals reach rslam itself).
struct Child {
  pid_t pid = -1;
  std::string log;

  Child(const std::vector<std::string>& args, const std::string& log_path, const std::string& cwd = "",
        const std::string& home = "")
      : log(log_path) {
    pid = fork();
    if (pid != 0) return;
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    if (!home.empty()) setenv("HOME", home.c_str(), 1);
    std::vector<std::string> all = concat({kRslam}, args);
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  // Exit code; 1000 + n when killed by signal n (rslam must never die of the signals it handles).
  int wait() {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    pid = -1;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 1000 + WTERMSIG(status) : -1;
  }
  bool running() const { return pid > 0 && waitpid(pid, nullptr, WNOHANG) == 0; }
  std::string output() const { return readFile(log); }
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

int runRslam(const std::vector<std::string>& args, std::string& output, const std::string& cwd = "",
             const std::string& home = "") {
  const std::string log = tempDir("log") + "/out.txt";
  Child c(args, log, cwd, home);
  const int code = c.wait();
  output = c.output();
  return code;
}

int dataLines(const std::string& text) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') ++n;
  return n;
}

// Waits until `file` has at least `lines` data lines (the run has started writing).
bool waitForLines(const Child& c, const fs::path& file, int lines, double timeout_s = 120) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (fs::exists(file) && dataLines(readFile(file)) >= lines) return true;
    if (!c.running()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// Every line ends with a newline and every data line is a whole TUM pose: 8 numbers.
void expectWholeTumLines(const fs::path& file) {
  SCOPED_TRACE(file.string());
  ASSERT_TRUE(fs::exists(file));
  const std::string text = readFile(file);
  if (!text.empty()) {
    EXPECT_EQ(text.back(), '\n') << "the last line is cut";
  }
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double v = 0;
    int k = 0;
    while (fields >> v) ++k;
    EXPECT_TRUE(fields.eof()) << "line " << n + 1 << " is not numbers: " << line;
    EXPECT_EQ(k, 8) << "line " << n + 1 << ": " << line;
  }
}

YAML::Node metrics(const fs::path& dir) { return YAML::LoadFile((dir / "metrics.json").string()); }

void expectInterruptedRun(const fs::path& dir, const std::string& signal, const std::string& output) {
  ASSERT_TRUE(fs::exists(dir / "metrics.json")) << output;
  const YAML::Node m = metrics(dir);  // JSON is YAML: a parse error throws and fails the test
  EXPECT_EQ(m["status"].as<std::string>(), "interrupted");
  EXPECT_EQ(m["signal"].as<std::string>(), signal);
  EXPECT_GT(m["odometry"]["poses"].as<int>(), 0);
  EXPECT_TRUE(fs::exists(dir / "loops.csv"));
  expectWholeTumLines(dir / "trajectory_odom.tum");
  expectWholeTumLines(dir / "ground_truth.tum");
  const std::string log = readFile(dir / "log.txt");
  EXPECT_NE(log.find("interrupted by " + signal), std::string::npos) << log;
  EXPECT_NE(log.find("run interrupted"), std::string::npos) << log;
  EXPECT_NE(output.find("run interrupted by " + signal), std::string::npos) << output;
  EXPECT_NE(output.find("INTERRUPTED"), std::string::npos) << output;
}

struct SignalCase {
  int signal;
  const char* name;
  int exit_code;
};

void PrintTo(const SignalCase& s, std::ostream* os) { *os << s.name; }

class Signals : public ::testing::TestWithParam<SignalCase> {};

TEST_P(Signals, StopTheInputFinishTheNodesAndCloseTheRunFolder) {
  const SignalCase s = GetParam();
  const fs::path dir = fs::path(tempDir("signal")) / "run";
  Child c(concat({"run", kOdometry, "--quiet", "--no-plot", "--out", dir.string()}, kSmall), dir.string() + ".log");
  ASSERT_TRUE(waitForLines(c, dir / "trajectory_odom.tum", 30)) << c.output();
  ASSERT_EQ(::kill(c.pid, s.signal), 0);
  const int code = c.wait();
  const std::string out = c.output();
  EXPECT_EQ(code, s.exit_code) << out;
  expectInterruptedRun(dir, s.name, out);
  // Stopped early: fewer poses than the whole route (1352 scans).
  EXPECT_LT(metrics(dir)["odometry"]["poses"].as<int>(), 1352);
}

INSTANTIATE_TEST_SUITE_P(Run, Signals,
                         ::testing::Values(SignalCase{SIGINT, "SIGINT", 130}, SignalCase{SIGTERM, "SIGTERM", 143},
                                           SignalCase{SIGHUP, "SIGHUP", 129}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SignalsSlam, AnInterruptedSlamRunStillHasItsOptimisedTrajectory) {
  const fs::path dir = fs::path(tempDir("signal-slam")) / "run";
  Child c(concat({"run", kTbv, "--quiet", "--no-plot", "--out", dir.string()}, kSmall), dir.string() + ".log");
  // Past the first keyframes, so the optimizer has a graph to emit when it finishes.
  ASSERT_TRUE(waitForLines(c, dir / "trajectory_odom.tum", 150)) << c.output();
  ASSERT_EQ(::kill(c.pid, SIGTERM), 0);
  const int code = c.wait();
  const std::string out = c.output();
  EXPECT_EQ(code, 143) << out;
  expectInterruptedRun(dir, "SIGTERM", out);
  expectWholeTumLines(dir / "trajectory_slam.tum");
  EXPECT_GT(dataLines(readFile(dir / "trajectory_slam.tum")), 0);
  EXPECT_GT(metrics(dir)["slam"]["poses"].as<int>(), 0);
}

TEST(SignalsTwice, ASecondSignalQuitsAtOnceLeavingWholeLines) {
  const fs::path dir = fs::path(tempDir("signal-twice")) / "run";
  Child c(concat({"run", kTbv, "--quiet", "--no-plot", "--out", dir.string()}, kSmall), dir.string() + ".log");
  ASSERT_TRUE(waitForLines(c, dir / "trajectory_odom.tum", 150)) << c.output();
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  // The second arrives while the first is being handled (the flag is set): _exit(128 + SIGINT) at
  // once, wherever the run was; the streamed files still hold whole lines.
  const int code = c.wait();
  EXPECT_EQ(code, 130) << c.output();
  expectWholeTumLines(dir / "trajectory_odom.tum");
  expectWholeTumLines(dir / "ground_truth.tum");
  if (fs::exists(dir / "metrics.json")) {
    EXPECT_EQ(metrics(dir)["status"].as<std::string>(), "interrupted");
  }
}

// A small tmpfs: the run fills it.
class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs (running as uid " << geteuid() << ")";
    mount_ = tempDir("full");
    if (::mount("tmpfs", mount_.c_str(), "tmpfs", 0, "size=96k") != 0) {
      const std::string why = std::strerror(errno);
      mount_.clear();
      GTEST_SKIP() << "cannot mount a tmpfs (" << why << "), e.g. a container without CAP_SYS_ADMIN";
    }
  }
  void TearDown() override {
    if (!mount_.empty()) ::umount2(mount_.c_str(), MNT_DETACH);
  }
  std::string mount_;
};

TEST_F(FullDisk, TheRunFailsNamingTheFileAndNeverReportsSuccess) {
  const fs::path dir = fs::path(mount_) / "run";
  std::string out;
  const int code = runRslam(concat({"run", kOdometry, "--quiet", "--no-plot", "--out", dir.string()}, kSmall), out);
  EXPECT_NE(code, 0) << out;
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("No space left on device"), std::string::npos) << out;
  EXPECT_NE(out.find("cannot write '" + dir.string() + "/"), std::string::npos) << out;  // the file is named
  EXPECT_NE(out.find("run failed"), std::string::npos) << out;
  EXPECT_NE(out.find("FAILED"), std::string::npos) << out;
  // What is there is whole: TUM files end on a complete line; metrics.json is complete or absent.
  for (const char* f : {"trajectory_odom.tum", "ground_truth.tum"}) {
    if (fs::exists(dir / f)) expectWholeTumLines(dir / f);
  }
  if (fs::exists(dir / "metrics.json")) {
    EXPECT_EQ(metrics(dir)["status"].as<std::string>(), "failed");
  } else {
    EXPECT_NE(out.find("no metrics.json was written"), std::string::npos) << out;
  }
  EXPECT_FALSE(fs::exists(dir / "metrics.json.partial"));
}

TEST_F(FullDisk, ASimOnAFullDiskFailsAndIsMarked) {
  const fs::path dir = fs::path(mount_) / "sim";
  std::string out;
  const int code = runRslam({"sim", "small", "--out", dir.string(), "--quiet", "--set", "duration_s=20"}, out);
  EXPECT_EQ(code, 1) << out;  // reported, not a crash
  EXPECT_NE(out.find("No space left on device"), std::string::npos) << out;
  EXPECT_NE(out.find("sim failed: "), std::string::npos) << out;
  EXPECT_EQ(out.find("simulated small"), std::string::npos) << out;  // no success summary
}

TEST(ReusedRunFolder, ASecondRunIsRefusedAndOverwriteLeavesNoStaleFile) {
  const fs::path dir = fs::path(tempDir("reuse")) / "run";
  const std::vector<std::string> run = concat(
      {"run", kOdometry, "--quiet", "--no-plot", "--out", dir.string(), "--set", "nodes.data.params.duration_s=5"},
      kSmall);
  std::string out;
  ASSERT_EQ(runRslam(run, out), 0) << out;
  const std::string first_metrics = readFile(dir / "metrics.json");
  // A stale file of the first run that the second would not write (a SLAM trajectory).
  std::ofstream((dir / "trajectory_slam.tum").string()) << "# from the first run\n";

  EXPECT_EQ(runRslam(run, out), 2) << out;
  EXPECT_NE(out.find("the run folder '" + fs::canonical(dir).string() + "' is not empty"), std::string::npos) << out;
  EXPECT_NE(out.find("--overwrite"), std::string::npos) << out;
  EXPECT_EQ(readFile(dir / "metrics.json"), first_metrics) << "a refused run must not touch the folder";
  EXPECT_TRUE(fs::exists(dir / "trajectory_slam.tum"));

  ASSERT_EQ(runRslam(concat(run, {"--overwrite"}), out), 0) << out;
  EXPECT_FALSE(fs::exists(dir / "trajectory_slam.tum")) << "stale file of the first run left beside the second";
  EXPECT_EQ(metrics(dir)["status"].as<std::string>(), "ok");
}

TEST(ReusedRunFolder, OverwriteRefusesWhatIsNotARunFolder) {
  const std::string base = tempDir("refuse");
  std::string out;
  // Holds the user's data, no run files.
  const fs::path data = fs::path(base) / "data";
  fs::create_directories(data);
  std::ofstream((data / "notes.txt").string()) << "keep me\n";
  EXPECT_EQ(runRslam({"run", kOdometry, "--quiet", "--out", data.string(), "--overwrite"}, out), 2) << out;
  EXPECT_NE(out.find("does not look like a run folder"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(data / "notes.txt"));
  // The working folder, even when it holds a run's files.
  const fs::path cwd = fs::path(base) / "cwd";
  fs::create_directories(cwd);
  std::ofstream((cwd / "metrics.json").string()) << "{}\n";
  EXPECT_EQ(runRslam({"run", kOdometry, "--quiet", "--out", ".", "--overwrite"}, out, cwd.string()), 2) << out;
  EXPECT_NE(out.find("is the working folder"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(cwd / "metrics.json"));
  // The home folder (a pretend one) and its parents.
  const fs::path home = fs::path(base) / "home" / "user";
  fs::create_directories(home);
  std::ofstream((home / "metrics.json").string()) << "{}\n";
  EXPECT_EQ(runRslam({"run", kOdometry, "--quiet", "--out", home.string(), "--overwrite"}, out, "", home.string()), 2)
      << out;
  EXPECT_NE(out.find("is the home folder"), std::string::npos) << out;
  std::ofstream((home.parent_path() / "config.resolved.yaml").string()) << "x: 1\n";
  EXPECT_EQ(runRslam({"run", kOdometry, "--quiet", "--out", home.parent_path().string(), "--overwrite"}, out, "",
                     home.string()),
            2)
      << out;
  EXPECT_NE(out.find("is a parent of the home folder"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(home / "metrics.json"));
  EXPECT_EQ(runRslam({"run", kOdometry, "--quiet", "--out", "/", "--overwrite"}, out), 2) << out;
  EXPECT_NE(out.find("is the root folder"), std::string::npos) << out;
}

TEST(ReusedRunFolder, AnOutThatCannotBeCreatedIsNamedWithTheReason) {
  const std::string base = tempDir("nocreate");
  std::ofstream(base + "/a_file") << "not a folder\n";
  const std::string out_dir = base + "/a_file/run";
  std::string out;
  EXPECT_EQ(runRslam({"run", kOdometry, "--quiet", "--out", out_dir}, out), 2) << out;
  EXPECT_NE(out.find("cannot create the run folder '" + out_dir + "': "), std::string::npos) << out;
  EXPECT_EQ(out.find("metrics.json"), std::string::npos) << "names a metrics.json that does not exist: " << out;
  EXPECT_EQ(out.find("run folder \n"), std::string::npos) << out;
}

TEST(ReusedRunFolder, BenchRerunsUnfinishedJobsInCleanFolders) {
  const std::string base = tempDir("bench");
  const std::string suite = base + "/suite.yaml";
  std::ofstream(suite) << "rslam_suite: 1\nname: safety\npipelines:\n  - { name: odom, config: " << kOdometry
                       << " }\nsequences:\n  - { name: small, set: [nodes.data.params.world=small, "
                          "nodes.data.params.duration_s=4] }\n";
  const fs::path job = fs::path(base) / "out" / "jobs" / "odom__small";
  // An earlier, interrupted job: its folder holds a SLAM trajectory this pipeline does not write.
  fs::create_directories(job);
  std::ofstream((job / "metrics.json").string()) << "{\"status\": \"interrupted\"}\n";
  std::ofstream((job / "trajectory_slam.tum").string()) << "# stale\n";
  std::string out;
  ASSERT_EQ(runRslam({"bench", suite, "--out", base + "/out", "--no-plot"}, out), 0) << out;
  EXPECT_EQ(metrics(job)["status"].as<std::string>(), "ok") << readFile(job / "job.log");
  EXPECT_FALSE(fs::exists(job / "trajectory_slam.tum"));
  EXPECT_TRUE(fs::exists(job / "job.log"));  // the job's own output, not mistaken for an earlier run's
  // A second bench leaves the finished job alone.
  ASSERT_EQ(runRslam({"bench", suite, "--out", base + "/out", "--no-plot"}, out), 0) << out;
  EXPECT_NE(out.find("skipped"), std::string::npos) << out;
}

TEST(InterruptedSim, LeavesAnIndexedBagWithItsGroundTruthMarkedIncomplete) {
  const fs::path dir = fs::path(tempDir("sim")) / "small";
  Child c({"sim", "small", "--out", dir.string(), "--quiet"}, dir.string() + ".log");
  ASSERT_TRUE(waitForLines(c, dir / "run" / "ground_truth.tum", 400)) << c.output();
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  const int code = c.wait();
  const std::string out = c.output();
  EXPECT_EQ(code, 130) << out;
  EXPECT_NE(out.find("sim interrupted by SIGINT"), std::string::npos) << out;
  ASSERT_TRUE(fs::exists(dir / "INCOMPLETE")) << out;
  EXPECT_NE(readFile(dir / "INCOMPLETE").find("interrupted by SIGINT"), std::string::npos);
  expectWholeTumLines(dir / "ground_truth.tum");
  EXPECT_GT(dataLines(readFile(dir / "ground_truth.tum")), 0);
  // The bag is indexed: source.rosbag reads it through.
  const std::string read = dir.string() + "/read.yaml";
  std::ofstream(read) << "rslam: 1\nnodes:\n  - name: data\n    plugin: source.rosbag\n    params:\n"
                      << "      path: small.bag\n      ground_truth: ground_truth.csv\n"
                      << "  - {name: odom, plugin: odometry.doppler_imu, inputs: [data.radar, data.imu]}\n";
  std::string read_out;
  ASSERT_EQ(runRslam({"run", read, "--quiet", "--no-plot", "--out", dir.string() + "/read"}, read_out), 0) << read_out;
  const YAML::Node m = metrics(dir / "read");
  EXPECT_GT(m["odometry"]["poses"].as<int>(), 10);
  EXPECT_GT(m["odometry"]["matched"].as<int>(), 10) << "ground_truth.csv covers the bag";
}

TEST(InterruptedSim, ACompleteSimHasNoMarkerAndAReusedFolderIsRefused) {
  const fs::path dir = fs::path(tempDir("sim-ok")) / "small";
  const std::vector<std::string> sim = {"sim", "small", "--out", dir.string(), "--quiet", "--set", "duration_s=3"};
  std::string out;
  ASSERT_EQ(runRslam(sim, out), 0) << out;
  EXPECT_FALSE(fs::exists(dir / "INCOMPLETE"));
  EXPECT_EQ(runRslam(sim, out), 2) << out;
  EXPECT_NE(out.find("the sim folder '" + fs::canonical(dir).string() + "' is not empty"), std::string::npos) << out;
  std::ofstream((dir / "INCOMPLETE").string()) << "stale\n";
  ASSERT_EQ(runRslam(concat(sim, {"--overwrite"}), out), 0) << out;
  EXPECT_FALSE(fs::exists(dir / "INCOMPLETE"));
  EXPECT_TRUE(fs::exists(dir / "small.bag"));
}

}  // namespace

// Failures a plugin causes still leave a record (issue #14): something thrown that is not a
// std::exception fails the run normally; a crash (SIGSEGV, SIGABRT) leaves metrics.json written by
// the crash handler — status "crashed", the node, the phase, the message stamp — and the process
// still dies of its signal. The failing node is test.thrower, loaded from the test plugin folder.
namespace {

struct CrashCase {
  const char* failure;
  int exit_code;  // 1000 + signal: killed by it
  const char* status;
  const char* signal;  // "" when none
};
void PrintTo(const CrashCase& c, std::ostream* os) { *os << c.failure; }

class PluginFailure : public ::testing::TestWithParam<CrashCase> {};

TEST_P(PluginFailure, LeavesARunFolderThatNamesTheNodePhaseAndStamp) {
  const CrashCase k = GetParam();
  setenv("RSLAM_PLUGIN_PATH", RSLAM_TEST_PLUGIN_DIR, 1);
  const fs::path work = tempDir(std::string("crash-") + k.failure);
  const fs::path config = work / "crash.yaml";
  std::ofstream(config.string()) << "rslam: 1\npipeline: crash\nnodes:\n"
                                    "  - { name: data, plugin: test.circle_source, params: { scans: 10 } }\n"
                                    "  - { name: boom, plugin: test.thrower, inputs: [data.radar], params: "
                                    "{ throw_at: 3, failure: "
                                 << k.failure << " } }\n";
  const fs::path dir = work / "run";
  std::string out;
  const int code = runRslam({"run", config.string(), "--quiet", "--no-plot", "--out", dir.string()}, out);
  unsetenv("RSLAM_PLUGIN_PATH");
  EXPECT_EQ(code, k.exit_code) << out;
  ASSERT_TRUE(fs::exists(dir / "metrics.json")) << out;
  const YAML::Node m = metrics(dir);  // whole, valid JSON
  EXPECT_EQ(m["status"].as<std::string>(), k.status) << out;
  EXPECT_EQ(m["failed_node"].as<std::string>(), "boom");
  const std::string error = m["error"].as<std::string>();
  EXPECT_NE(error.find("node 'boom' (plugin test.thrower 1.0.0)"), std::string::npos) << error;
  EXPECT_NE(error.find("while processing"), std::string::npos) << error;
  EXPECT_NE(error.find("radar_cloud message at"), std::string::npos) << error;
  const std::string log = readFile(dir / "log.txt");
  EXPECT_NE(log.find("[error] runtime:"), std::string::npos) << log;
  EXPECT_NE(log.find("node 'boom'"), std::string::npos) << log;
  if (std::string(k.signal).empty()) {
    EXPECT_NE(error.find("not a std::exception"), std::string::npos) << error;
  } else {
    EXPECT_EQ(m["signal"].as<std::string>(), k.signal);
    EXPECT_EQ(m["phase"].as<std::string>(), "while processing");
    // The fourth scan of test.circle_source (10 Hz from its default start_s 100 s): 100.3 s.
    EXPECT_EQ(m["stamp_ns"].as<long long>(), 100300000000LL);
    EXPECT_NE(out.find("crashed (" + std::string(k.signal) + ")"), std::string::npos) << out;
    expectWholeTumLines(dir / "ground_truth.tum");
  }
}

INSTANTIATE_TEST_SUITE_P(Run, PluginFailure,
                         ::testing::Values(CrashCase{"int", 1, "failed", ""},
                                           CrashCase{"segfault", 1000 + SIGSEGV, "crashed", "SIGSEGV"},
                                           CrashCase{"abort", 1000 + SIGABRT, "crashed", "SIGABRT"}),
                         [](const auto& info) { return std::string(info.param.failure); });

}  // namespace

// A run folder can be rerun (issue #14): config.resolved.yaml holds absolute paths (models, data,
// plugin folders), so `rslam run RUN/config.resolved.yaml` from another working folder reads the
// same files and reproduces the run's metrics and loop decisions exactly.
TEST(RerunFromRunFolder, TheResolvedConfigReproducesTheRunFromAnyFolder) {
  const fs::path first = fs::path(tempDir("rerun-a")) / "run";
  std::string out;
  ASSERT_EQ(runRslam(concat({"run", kTbv, "--quiet", "--no-plot", "--out", first.string(), "--set",
                             "nodes.data.params.seed=303"},
                            kSmall),
                     out),
            0)
      << out;
  const std::string resolved = readFile(first / "config.resolved.yaml");
  EXPECT_NE(resolved.find("model: \"" + fs::canonical(fs::path(RSLAM_SOURCE_DIR) / "models").string()),
            std::string::npos)
      << "model paths are not absolute:\n"
      << resolved;
  EXPECT_NE(resolved.find("# plugin loop.tbv "), std::string::npos) << resolved;
  const fs::path elsewhere = tempDir("rerun-cwd");
  const fs::path second = fs::path(tempDir("rerun-b")) / "run";
  ASSERT_EQ(
      runRslam({"run", (first / "config.resolved.yaml").string(), "--quiet", "--no-plot", "--out", second.string()},
               out, elsewhere.string()),
      0)
      << out;
  const YAML::Node a = metrics(first), b = metrics(second);
  for (const char* section : {"odometry", "slam", "loops"})
    EXPECT_EQ(YAML::Dump(a[section]), YAML::Dump(b[section])) << section;
  EXPECT_GT(a["loops"]["accepted"].as<int>(), 0);
  EXPECT_EQ(readFile(first / "loops.csv"), readFile(second / "loops.csv"));
  EXPECT_EQ(readFile(first / "trajectory_slam.tum"), readFile(second / "trajectory_slam.tum"));
}
