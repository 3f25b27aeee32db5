// rslam bench: a suite = pipelines × sequences, each job an independent `rslam run` process (so a
// cluster scheduler could run the same jobs), N at a time, resumable (a job whose run folder has
// metrics.json with status "ok" is not run again), a failed job recorded without stopping the
// others; then one comparison table in Markdown and CSV.
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <functional>
#include <iostream>
#include <optional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rslam/framework/commands.hpp"
#include "rslam/framework/config.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/text.hpp"

namespace fs = boost::filesystem;

namespace rslam {
namespace {

struct SuitePipeline {
  std::string name, config;
  std::vector<std::string> overrides;
};
struct SuiteSequence {
  std::string name;
  std::vector<std::string> overrides;
};
struct Job {
  std::string pipeline, sequence, dir;
  std::vector<std::string> argv;
  std::string status = "pending";  // pending, cached, ok, failed
  double wall_s = 0.0;
};

std::vector<std::string> stringList(const ConfigNode* n, const std::string& what, std::vector<std::string>& problems) {
  std::vector<std::string> out;
  if (!n) return out;
  if (!n->isSequence()) {
    problems.push_back(n->loc.str() + ": " + what + " must be a list of 'path=value' strings");
    return out;
  }
  for (const auto& i : n->items) {
    if (!i.isScalar() || i.scalar.find('=') == std::string::npos)
      problems.push_back(i.loc.str() + ": " + what + " entries must be 'path=value'");
    else
      out.push_back(i.scalar);
  }
  return out;
}

std::string safeName(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return o;
}

bool finishedOk(const std::string& dir) {
  const fs::path m = fs::path(dir) / "metrics.json";
  if (!fs::exists(m)) return false;
  try {
    const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(m.string()));
    return metrics.value("status", std::string()) == "ok";
  } catch (...) {
    return false;
  }
}

pid_t spawn(const Job& job) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: output into the job folder, so a job is readable on its own.
  fs::create_directories(job.dir);
  const int fd = open((job.dir + "/job.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  std::vector<char*> argv;
  for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  _exit(127);
}

// A job's metrics.json, parsed; null when it is missing or not JSON.
nlohmann::json readMetrics(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  nlohmann::json metrics = nlohmann::json::parse(in, nullptr, false);  // no exception on a parse error
  return metrics.is_discarded() ? nullptr : metrics;
}

// metrics[section][key] when it is a number (null, absent or another type: no value).
std::optional<double> number(const nlohmann::json& metrics, const char* section, const char* key) {
  const auto s = metrics.find(section);
  if (s == metrics.end() || !s->is_object()) return std::nullopt;
  const auto v = s->find(key);
  if (v == s->end() || !v->is_number()) return std::nullopt;
  return v->get<double>();
}

// A suite file: its pipelines and sequences (every job is one of each).
struct Suite {
  std::string name;
  std::vector<SuitePipeline> pipelines;
  std::vector<SuiteSequence> sequences;
};

// Reads the suite file's keys into `suite`; what is wrong goes to `problems`.
void readSuite(const ConfigNode& root, const std::string& suite_path, Suite& suite,
               std::vector<std::string>& problems) {
  static const std::vector<std::string> keys = {"rslam_suite", "name", "description", "pipelines", "sequences"};
  for (const auto& [k, v] : root.entries)
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      problems.push_back(v.loc.str() + ": unknown suite key '" + k + "';" + didYouMean(k, keys) +
                         " valid keys: " + joinQuoted(keys));
  const ConfigNode* version = root.find("rslam_suite");
  if (!version || !version->isScalar() || version->scalar != "1")
    problems.push_back(suite_path + ": a suite file starts with 'rslam_suite: 1'");
  suite.name = root.find("name") && root.find("name")->isScalar() ? root.find("name")->scalar
                                                                  : fs::path(suite_path).stem().string();
  const fs::path suite_dir = fs::path(suite_path).parent_path();
  auto entries = [&](const char* key, auto&& add) {
    const ConfigNode* list = root.find(key);
    if (!list || !list->isSequence() || list->items.empty()) {
      problems.push_back(suite_path + ": '" + key + "' must be a non-empty list");
      return;
    }
    for (const auto& item : list->items) {
      if (!item.isMap() || !item.find("name") || !item.find("name")->isScalar()) {
        problems.push_back(item.loc.str() + ": each entry of '" + key + "' needs a 'name'");
        continue;
      }
      add(item);
    }
  };
  entries("pipelines", [&](const ConfigNode& item) {
    SuitePipeline p;
    p.name = item.find("name")->scalar;
    const ConfigNode* cfg = item.find("config");
    if (!cfg || !cfg->isScalar()) {
      problems.push_back(item.loc.str() + ": pipeline '" + p.name + "' needs 'config: <file>'");
      return;
    }
    fs::path c(cfg->scalar);
    p.config = (c.is_relative() ? suite_dir / c : c).lexically_normal().string();
    if (!fs::exists(p.config)) problems.push_back(cfg->loc.str() + ": config '" + p.config + "' not found");
    p.overrides = stringList(item.find("set"), "set", problems);
    for (const auto& [k, v] : item.entries)
      if (k != "name" && k != "config" && k != "set")
        problems.push_back(v.loc.str() + ": unknown key '" + k + "' in a pipeline (valid: name, config, set)");
    suite.pipelines.push_back(p);
  });
  entries("sequences", [&](const ConfigNode& item) {
    SuiteSequence s;
    s.name = item.find("name")->scalar;
    s.overrides = stringList(item.find("set"), "set", problems);
    for (const auto& [k, v] : item.entries)
      if (k != "name" && k != "set")
        problems.push_back(v.loc.str() + ": unknown key '" + k + "' in a sequence (valid: name, set)");
    suite.sequences.push_back(s);
  });
}

// One job per pipeline × sequence, in suite order; a job whose folder holds a finished run is
// cached. The job list is also written as shell commands: what a cluster scheduler would run.
std::vector<Job> planJobs(const Suite& suite, const std::string& out_dir) {
  boost::system::error_code ec;
  const std::string self = boost::dll::program_location(ec).string();
  std::vector<Job> jobs;
  for (const auto& p : suite.pipelines)
    for (const auto& s : suite.sequences) {
      Job j;
      j.pipeline = p.name;
      j.sequence = s.name;
      j.dir = (fs::path(out_dir) / "jobs" / (safeName(p.name) + "__" + safeName(s.name))).string();
      j.argv = {self, "run", p.config, "--out", j.dir, "--quiet"};
      for (const auto& o : p.overrides) j.argv.insert(j.argv.end(), {"--set", o});
      for (const auto& o : s.overrides) j.argv.insert(j.argv.end(), {"--set", o});
      if (finishedOk(j.dir)) j.status = "cached";
      jobs.push_back(j);
    }

  {
    std::ofstream cmds(out_dir + "/jobs.txt");
    for (const auto& j : jobs) {
      for (std::size_t k = 0; k < j.argv.size(); ++k) cmds << (k ? " " : "") << "'" << j.argv[k] << "'";
      cmds << "\n";
    }
  }

  return jobs;
}

// Runs the jobs that are not cached, `parallel` at a time, each as a child `rslam run`.
void runJobs(std::vector<Job>& jobs, int parallel, bool quiet, std::ostream& out) {
  std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, done = 0;
  const std::size_t total = jobs.size();
  auto report = [&](const Job& j) {
    if (!quiet)
      out << "[" << ++done << "/" << total << "] " << j.pipeline << " × " << j.sequence << ": " << j.status
          << (j.status == "cached" ? " (finished earlier, skipped)" : "")
          << (j.wall_s > 0 ? " in " + std::to_string(static_cast<int>(j.wall_s)) + " s" : "") << "\n"
          << std::flush;
  };
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      Job& j = jobs[next];
      if (j.status == "cached") {
        report(j);
        ++next;
        continue;
      }
      // Not finished ok (never run, failed, interrupted): it re-runs into an empty folder, since
      // `rslam run` refuses a folder holding another run's files (job.log, its own output, is fine).
      fs::remove_all(j.dir);
      const pid_t pid = spawn(j);
      if (pid < 0) {
        j.status = "failed";
        report(j);
      } else {
        running[pid] = {next, std::chrono::steady_clock::now()};
      }
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Job& j = jobs[it->second.first];
    j.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    j.status = WIFEXITED(status) && WEXITSTATUS(status) == 0 && finishedOk(j.dir) ? "ok" : "failed";
    running.erase(it);
    report(j);
  }
}

// The comparison table (results.md, results.csv) from every job's metrics.json; returns how many
// jobs failed.
int writeTable(const std::vector<Job>& jobs, const Suite& suite, const BenchArgs& args, const std::string& out_dir,
               std::ostream& out) {
  int failed = 0;
  struct Column {
    const char* header;
    std::function<std::optional<double>(const nlohmann::json&)> get;
    int precision;
  };
  const std::vector<Column> columns = {
      {"odom t_rel %", [](const nlohmann::json& m) { return number(m, "odometry", "t_rel_pct"); }, 3},
      {"odom r_rel deg/100m", [](const nlohmann::json& m) { return number(m, "odometry", "r_rel_deg_per_100m"); }, 3},
      {"odom ATE m", [](const nlohmann::json& m) { return number(m, "odometry", "ate_m"); }, 3},
      {"SLAM t_rel %", [](const nlohmann::json& m) { return number(m, "slam", "t_rel_pct"); }, 3},
      {"SLAM r_rel deg/100m", [](const nlohmann::json& m) { return number(m, "slam", "r_rel_deg_per_100m"); }, 3},
      {"SLAM ATE m", [](const nlohmann::json& m) { return number(m, "slam", "ate_m"); }, 3},
      {"loop precision", [](const nlohmann::json& m) { return number(m, "loops", "precision"); }, 3},
      {"loop recall", [](const nlohmann::json& m) { return number(m, "loops", "recall"); }, 3},
      {"loops accepted", [](const nlohmann::json& m) { return number(m, "loops", "accepted"); }, 0},
      {"dangerous failures", [](const nlohmann::json& m) { return number(m, "loops", "dangerous_failures"); }, 0},
      {"ms per scan",
       [](const nlohmann::json& m) -> std::optional<double> {
         auto t = number(m, "timing", "total_s");
         auto s = number(m, "data", "scans");
         if (!t || !s || *s <= 0) return std::nullopt;
         return *t * 1e3 / *s;
       },
       2},
      {"x real time", [](const nlohmann::json& m) { return number(m, "timing", "realtime_factor"); }, 1},
  };
  std::ostringstream md, csv;
  md << "# " << suite.name << "\n\nGenerated by `rslam bench " << args.suite << "`. One row per pipeline × sequence; "
     << "ATE after SE(3) alignment; KITTI drift over 100–800 m segments (empty: path too short or no ground truth).\n\n"
     << "| pipeline | sequence | status";
  csv << "pipeline,sequence,status";
  for (const auto& c : columns) {
    md << " | " << c.header;
    csv << "," << c.header;
  }
  md << " |\n| --- | --- | ---";
  for (std::size_t k = 0; k < columns.size(); ++k) md << " | ---";
  md << " |\n";
  csv << "\n";
  for (const auto& j : jobs) {
    const bool ok = j.status == "ok" || j.status == "cached";
    failed += ok ? 0 : 1;
    const nlohmann::json m = ok ? readMetrics(j.dir + "/metrics.json") : nlohmann::json();
    md << "| " << j.pipeline << " | " << j.sequence << " | " << (ok ? "ok" : "FAILED (see " + j.dir + "/job.log)");
    csv << j.pipeline << "," << j.sequence << "," << (ok ? "ok" : "failed");
    for (const auto& c : columns) {
      std::optional<double> v = ok ? c.get(m) : std::nullopt;
      std::ostringstream cell;
      if (v) cell << std::fixed << std::setprecision(c.precision) << *v;
      md << " | " << cell.str();
      csv << "," << (v ? cell.str() : "");
    }
    md << " |\n";
    csv << "\n";
  }
  std::ofstream(out_dir + "/results.md") << md.str();
  std::ofstream(out_dir + "/results.csv") << csv.str();
  if (!args.quiet) out << "\n" << md.str() << "\ntable: " << out_dir << "/results.md, " << out_dir << "/results.csv\n";
  return failed;
}

}  // namespace

int commandBench(const BenchArgs& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> problems;
  ConfigNode root;
  try {
    root = loadConfigFile(args.suite);
  } catch (const ConfigError& e) {
    err << "rslam: " << e.what() << "\n";
    return 2;
  }
  Suite suite;
  readSuite(root, args.suite, suite, problems);
  if (!problems.empty()) {
    err << "rslam: " << args.suite << ": " << problems.size() << " problem(s):\n";
    for (const auto& p : problems) err << "  - " << p << "\n";
    return 2;
  }
  const std::string out_dir = args.out_dir.empty() ? "runs/bench-" + safeName(suite.name) : args.out_dir;
  fs::create_directories(out_dir + "/jobs");
  std::vector<Job> jobs = planJobs(suite, out_dir);
  runJobs(jobs, std::max(1, args.jobs), args.quiet, out);
  const int failed = writeTable(jobs, suite, args, out_dir, out);
  if (args.plot) {
    const bool drawn = runPlotScript("plot_suite.py", out_dir, out_dir + "/figures.log");
    if (!args.quiet)
      out << (drawn ? "figures: " + out_dir + "/figures/\n"
                    : "figures not drawn (python3-matplotlib missing? see " + out_dir + "/figures.log)\n");
  }
  if (failed) {
    err << "rslam: " << failed << " of " << jobs.size() << " jobs failed; each job's log is in its folder\n";
    return 1;
  }
  return 0;
}

}  // namespace rslam
