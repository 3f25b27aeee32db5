// rslam bench: a suite = pipelines × sequences × seeds, each job an independent `rslam run`
// process in its own folder, executed by `rslam bench task OUT INDEX` (bench_internal.hpp) — forked
// N at a time by the local executor, or one Slurm job array (bench_slurm.cpp); resumable (a job
// whose folder holds a finished run is not run again, a failed one only with --retry-failed); a
// failed job recorded without stopping the others; then one table row per job (results.md/.csv)
// and, with seeds, statistics over them (summary.md/.csv, paired.csv).
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "bench_internal.hpp"
#include "rslam/eval/statistics.hpp"
#include "rslam/framework/commands.hpp"
#include "rslam/framework/config.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/text.hpp"

namespace fs = boost::filesystem;

namespace rslam {
namespace bench {

std::string shellQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string taskCommand(const std::string& self, const std::string& out_dir, std::size_t index) {
  return shellQuote(self) + " bench task " + shellQuote(fs::absolute(out_dir).lexically_normal().string()) + " " +
         std::to_string(index);
}

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);  // no exception on a parse error
  return j.is_discarded() ? nullptr : j;
}

// Writes a file under a temporary name and renames it: a reader (another task, `bench collect`)
// never sees half a file.
void writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream f(tmp);
    f << text;
    if (!f.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

}  // namespace

void writeTaskRecord(const std::string& dir, int exit_code, int signal, double wall_s, const std::string& executor) {
  nlohmann::json r;
  r["exit_code"] = exit_code;
  r["signal"] = signal;
  r["wall_s"] = wall_s;
  r["executor"] = executor;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  r["host"] = host;
  for (const char* v : {"SLURM_JOB_ID", "SLURM_ARRAY_JOB_ID", "SLURM_ARRAY_TASK_ID"})
    if (const char* e = std::getenv(v)) r[v] = e;
  r["finished_unix_s"] = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  writeAtomically(dir + "/task.json", r.dump(2) + "\n");
}

std::string jobState(const std::string& dir, std::string* failure) {
  const nlohmann::json metrics = readJson(dir + "/metrics.json");
  const std::string status = metrics.is_object() ? metrics.value("status", std::string()) : std::string();
  if (status == "ok") return "ok";
  // Stopped by a signal (Ctrl-C, a scheduler's time limit or preemption): not a failure of the job,
  // it runs again.
  if (status == "interrupted") return "pending";
  const nlohmann::json task = readJson(dir + "/task.json");
  if (!task.is_object() && status.empty()) return "pending";
  if (failure) {
    std::ostringstream f;
    if (task.is_object()) {
      if (task.value("signal", 0) != 0)
        f << "killed by signal " << task.value("signal", 0);
      else
        f << "exit code " << task.value("exit_code", -1);
    } else {
      f << "run status '" << status << "'";
    }
    if (!status.empty() && task.is_object()) f << ", run status '" << status << "'";
    f << "; log " << dir << "/job.log";
    *failure = f.str();
  }
  return "failed";
}

void writePlan(const Plan& plan) {
  nlohmann::json p;
  p["rslam_bench_plan"] = 1;
  p["suite"] = plan.suite_path;
  p["name"] = plan.suite_name;
  p["has_seeds"] = plan.has_seeds;
  p["baseline"] = plan.baseline;
  p["slurm"] = {{"partition", plan.slurm.partition},
                {"time_limit", plan.slurm.time_limit},
                {"cpus_per_task", plan.slurm.cpus_per_task},
                {"mem_per_task_mb", plan.slurm.mem_per_task_mb}};
  for (const auto& j : plan.jobs) {
    nlohmann::json e = {{"pipeline", j.pipeline}, {"sequence", j.sequence}, {"dir", j.dir}, {"argv", j.argv}};
    e["seed"] = j.seed ? nlohmann::json(*j.seed) : nlohmann::json(nullptr);
    p["jobs"].push_back(e);
  }
  writeAtomically(plan.out_dir + "/plan.json", p.dump(2) + "\n");
}

Plan readPlan(const std::string& out_dir) {
  const std::string path = out_dir + "/plan.json";
  const nlohmann::json p = readJson(path);
  if (!p.is_object() || p.value("rslam_bench_plan", 0) != 1 || !p.contains("jobs") || !p["jobs"].is_array())
    throw std::runtime_error(path + ": not a bench plan (missing, unreadable or not written by `rslam bench`)");
  Plan plan;
  plan.out_dir = out_dir;
  plan.suite_path = p.value("suite", std::string());
  plan.suite_name = p.value("name", std::string());
  plan.has_seeds = p.value("has_seeds", false);
  plan.baseline = p.value("baseline", std::string());
  if (p.contains("slurm") && p["slurm"].is_object()) {
    plan.slurm.partition = p["slurm"].value("partition", std::string());
    plan.slurm.time_limit = p["slurm"].value("time_limit", std::string());
    plan.slurm.cpus_per_task = p["slurm"].value("cpus_per_task", 1);
    plan.slurm.mem_per_task_mb = p["slurm"].value("mem_per_task_mb", 0);
  }
  for (const auto& e : p["jobs"]) {
    Job j;
    j.index = plan.jobs.size();
    j.pipeline = e.value("pipeline", std::string());
    j.sequence = e.value("sequence", std::string());
    j.dir = e.value("dir", std::string());
    j.argv = e.value("argv", std::vector<std::string>());
    if (e.contains("seed") && e["seed"].is_number_integer()) j.seed = e["seed"].get<std::int64_t>();
    if (j.dir.empty() || j.argv.empty())
      throw std::runtime_error(path + ": job " + std::to_string(j.index) + " has no folder or command");
    plan.jobs.push_back(j);
  }
  return plan;
}

}  // namespace bench

namespace {

using bench::Job;
using bench::Plan;
using bench::readJson;

struct SuitePipeline {
  std::string name, config;
  std::vector<std::string> overrides;
};
struct SuiteSequence {
  std::string name;
  std::vector<std::string> overrides;
  std::vector<std::int64_t> seeds;  // empty: the suite's
};
struct Suite {
  std::string name;
  std::vector<SuitePipeline> pipelines;
  std::vector<SuiteSequence> sequences;
  std::vector<std::int64_t> seeds;  // empty: no seed axis
  std::string seed_key = "seed";
  bench::SlurmSettings slurm;
  std::string baseline;  // empty: the first pipeline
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

std::optional<std::int64_t> integer(const std::string& s) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used == s.size()) return v;
  } catch (...) {}
  return std::nullopt;
}

// `seeds:` as a list ([201, 202]), a range string ("201-210", both ends included) or a map
// ({from: 201, to: 210}).
std::vector<std::int64_t> seedList(const ConfigNode& n, std::vector<std::string>& problems) {
  std::vector<std::int64_t> out;
  const std::string expected =
      ": 'seeds' must be a list of integers ([201, 202]), a range \"201-210\" or {from: 201, to: 210}";
  auto range = [&](std::optional<std::int64_t> a, std::optional<std::int64_t> b) {
    if (!a || !b || *b < *a || *b - *a > 100000) {
      problems.push_back(n.loc.str() + expected + " (a range needs from ≤ to)");
      return;
    }
    for (std::int64_t s = *a; s <= *b; ++s) out.push_back(s);
  };
  if (n.isSequence()) {
    for (const auto& i : n.items) {
      const auto v = i.isScalar() ? integer(i.scalar) : std::nullopt;
      if (!v)
        problems.push_back(i.loc.str() + expected + "; got '" + (i.isScalar() ? i.scalar : i.typeName()) + "'");
      else
        out.push_back(*v);
    }
  } else if (n.isScalar()) {
    const auto dash = n.scalar.find('-', 1);
    if (dash == std::string::npos) {
      const auto v = integer(n.scalar);
      if (v)
        out.push_back(*v);
      else
        problems.push_back(n.loc.str() + expected + "; got '" + n.scalar + "'");
    } else {
      range(integer(n.scalar.substr(0, dash)), integer(n.scalar.substr(dash + 1)));
    }
  } else if (n.isMap() && n.find("from") && n.find("to") && n.entries.size() == 2) {
    range(integer(n.find("from")->scalar), integer(n.find("to")->scalar));
  } else {
    problems.push_back(n.loc.str() + expected);
  }
  std::vector<std::int64_t> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    problems.push_back(n.loc.str() + ": 'seeds' lists a seed twice");
  return out;
}

void readSlurm(const ConfigNode& n, bench::SlurmSettings& s, std::vector<std::string>& problems) {
  static const std::vector<std::string> keys = {"partition", "time_limit", "cpus_per_task", "mem_per_task_mb"};
  if (!n.isMap()) {
    problems.push_back(n.loc.str() + ": 'slurm' must be a map with keys " + joinQuoted(keys));
    return;
  }
  for (const auto& [k, v] : n.entries) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      problems.push_back(v.loc.str() + ": unknown key '" + k + "' in 'slurm';" + didYouMean(k, keys) +
                         " valid keys: " + joinQuoted(keys));
      continue;
    }
    if (!v.isScalar()) {
      problems.push_back(v.loc.str() + ": slurm." + k + " must be a scalar");
      continue;
    }
    if (k == "partition") s.partition = v.scalar;
    if (k == "time_limit") s.time_limit = v.scalar;
    if (k == "cpus_per_task" || k == "mem_per_task_mb") {
      const auto i = integer(v.scalar);
      if (!i || *i < (k == "cpus_per_task" ? 1 : 0))
        problems.push_back(v.loc.str() + ": slurm." + k + " must be a " +
                           (k == "cpus_per_task" ? "positive" : "non-negative") + " integer, got '" + v.scalar + "'");
      else
        (k == "cpus_per_task" ? s.cpus_per_task : s.mem_per_task_mb) = static_cast<int>(*i);
    }
  }
}

std::string safeName(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return o;
}

// Empty when `name` is one of `pipelines`; else what follows "names no pipeline of X: " in the
// message (the name, a suggestion, the pipelines there are).
std::string unknownPipeline(const std::string& name, const std::vector<std::string>& pipelines) {
  if (std::find(pipelines.begin(), pipelines.end(), name) != pipelines.end()) return "";
  return "'" + name + "';" + didYouMean(name, pipelines) + " pipelines: " + joinQuoted(pipelines);
}

std::vector<std::string> pipelineNames(const Suite& suite) {
  std::vector<std::string> names;
  for (const auto& p : suite.pipelines) names.push_back(p.name);
  return names;
}

// Reads the suite file's keys into `suite`; what is wrong goes to `problems`.
void readSuite(const ConfigNode& root, const std::string& suite_path, Suite& suite,
               std::vector<std::string>& problems) {
  static const std::vector<std::string> keys = {"rslam_suite", "name",     "description", "pipelines", "sequences",
                                                "seeds",       "seed_key", "slurm",       "baseline"};
  for (const auto& [k, v] : root.entries)
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      problems.push_back(v.loc.str() + ": unknown suite key '" + k + "';" + didYouMean(k, keys) +
                         " valid keys: " + joinQuoted(keys));
  const ConfigNode* version = root.find("rslam_suite");
  if (!version || !version->isScalar() || version->scalar != "1")
    problems.push_back(suite_path + ": a suite file starts with 'rslam_suite: 1'");
  suite.name = root.find("name") && root.find("name")->isScalar() ? root.find("name")->scalar
                                                                  : fs::path(suite_path).stem().string();
  if (const ConfigNode* s = root.find("seeds")) suite.seeds = seedList(*s, problems);
  if (const ConfigNode* k = root.find("seed_key")) {
    if (!k->isScalar() || k->scalar.empty())
      problems.push_back(k->loc.str() + ": 'seed_key' must be a config path such as nodes.data.params.seed");
    else
      suite.seed_key = k->scalar;
  }
  if (const ConfigNode* s = root.find("slurm")) readSlurm(*s, suite.slurm, problems);
  const ConfigNode* baseline = root.find("baseline");
  if (baseline && (!baseline->isScalar() || baseline->scalar.empty()))
    problems.push_back(baseline->loc.str() + ": 'baseline' must name one of the suite's pipelines");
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
    p.config = fs::absolute(c.is_relative() ? suite_dir / c : c).lexically_normal().string();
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
    if (const ConfigNode* seeds = item.find("seeds")) s.seeds = seedList(*seeds, problems);
    for (const auto& [k, v] : item.entries)
      if (k != "name" && k != "set" && k != "seeds")
        problems.push_back(v.loc.str() + ": unknown key '" + k + "' in a sequence (valid: name, set, seeds)");
    suite.sequences.push_back(s);
  });
  if (baseline && baseline->isScalar() && !baseline->scalar.empty()) {
    const std::string unknown = unknownPipeline(baseline->scalar, pipelineNames(suite));
    if (!unknown.empty())
      problems.push_back(baseline->loc.str() + ": 'baseline' names no pipeline of the suite: " + unknown);
    else
      suite.baseline = baseline->scalar;
  }
  std::map<std::string, int> names;
  for (const auto& p : suite.pipelines)
    if (++names["p:" + safeName(p.name)] == 2)
      problems.push_back(suite_path + ": two pipelines named '" + p.name + "' (job folders would collide)");
  for (const auto& s : suite.sequences)
    if (++names["s:" + safeName(s.name)] == 2)
      problems.push_back(suite_path + ": two sequences named '" + s.name + "' (job folders would collide)");
}

// One job per pipeline × sequence × seed, in suite order. The seed is set last (after the
// sequence's overrides), so a sequence cannot silently pin it.
Plan planJobs(const Suite& suite, const std::string& suite_path, const std::string& out_dir, const std::string& self,
              const std::vector<std::string>& extra_run_args) {
  Plan plan;
  plan.suite_path = fs::absolute(suite_path).lexically_normal().string();
  plan.suite_name = suite.name;
  plan.out_dir = out_dir;
  plan.slurm = suite.slurm;
  plan.baseline = suite.baseline;
  for (const auto& s : suite.sequences) plan.has_seeds = plan.has_seeds || !s.seeds.empty();
  plan.has_seeds = plan.has_seeds || !suite.seeds.empty();
  for (const auto& p : suite.pipelines)
    for (const auto& s : suite.sequences) {
      std::vector<std::optional<std::int64_t>> seeds;
      for (auto v : s.seeds.empty() ? suite.seeds : s.seeds) seeds.emplace_back(v);
      if (seeds.empty()) seeds.emplace_back(std::nullopt);
      for (const auto& seed : seeds) {
        Job j;
        j.index = plan.jobs.size();
        j.pipeline = p.name;
        j.sequence = s.name;
        j.seed = seed;
        std::string name = safeName(p.name) + "__" + safeName(s.name);
        if (seed) name += "__seed" + std::to_string(*seed);
        j.dir = fs::absolute(fs::path(out_dir) / "jobs" / name).lexically_normal().string();
        j.argv = {self, "run", p.config, "--out", j.dir, "--quiet"};
        j.argv.insert(j.argv.end(), extra_run_args.begin(), extra_run_args.end());
        for (const auto& o : p.overrides) j.argv.insert(j.argv.end(), {"--set", o});
        for (const auto& o : s.overrides) j.argv.insert(j.argv.end(), {"--set", o});
        if (seed) j.argv.insert(j.argv.end(), {"--set", suite.seed_key + "=" + std::to_string(*seed)});
        plan.jobs.push_back(j);
      }
    }
  return plan;
}

// Marks each job by what its folder holds: cached (finished ok), failed_earlier (unless retrying),
// pending.
void markFinished(Plan& plan, bool retry_failed) {
  for (auto& j : plan.jobs) {
    const std::string state = bench::jobState(j.dir, &j.failure);
    j.status = state == "ok" ? "cached" : state == "failed" && !retry_failed ? "failed_earlier" : "pending";
    if (j.status == "pending") j.failure.clear();
  }
}

std::string describe(const Job& j) {
  return j.pipeline + " × " + j.sequence + (j.seed ? " × seed " + std::to_string(*j.seed) : "");
}

// Runs the pending jobs `parallel` at a time, each as a child `rslam bench task OUT INDEX`.
void runLocal(Plan& plan, const std::string& self, int parallel, bool quiet, std::ostream& out) {
  std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, done = 0;
  const std::size_t total = plan.jobs.size();
  auto report = [&](const Job& j) {
    if (quiet) return;
    out << "[" << ++done << "/" << total << "] " << describe(j) << ": ";
    if (j.status == "cached")
      out << "cached (finished earlier, skipped)";
    else if (j.status == "failed_earlier")
      out << "failed earlier, skipped (--retry-failed runs it again; " << j.failure << ")";
    else
      out << j.status;
    out << (j.wall_s > 0 ? " in " + std::to_string(static_cast<int>(j.wall_s)) + " s" : "") << "\n" << std::flush;
  };
  while (next < plan.jobs.size() || !running.empty()) {
    while (next < plan.jobs.size() && static_cast<int>(running.size()) < parallel) {
      Job& j = plan.jobs[next];
      if (j.status != "pending") {
        report(j);
        ++next;
        continue;
      }
      const pid_t pid = fork();
      if (pid == 0) {
        const int null_fd = open("/dev/null", O_WRONLY);
        if (null_fd >= 0) {  // the task writes everything it has to say into the job's job.log
          dup2(null_fd, STDOUT_FILENO);
          dup2(null_fd, STDERR_FILENO);
        }
        const std::string index = std::to_string(j.index);
        execl(self.c_str(), self.c_str(), "bench", "task", plan.out_dir.c_str(), index.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
      }
      if (pid < 0) {
        j.status = "failed";
        j.failure = "fork failed";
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
    Job& j = plan.jobs[it->second.first];
    j.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    j.status = bench::jobState(j.dir, &j.failure) == "ok" ? "ok" : "failed";
    if (j.status == "failed" && j.failure.empty()) j.failure = "no record of the run; log " + j.dir + "/job.log";
    running.erase(it);
    report(j);
  }
}

// ---- tables ---------------------------------------------------------------------------------

// metrics.json at a path of keys, when it is a number.
std::optional<double> at(const nlohmann::json& m, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &m;
  for (const char* k : path) {
    if (!p->is_object()) return std::nullopt;
    const auto it = p->find(k);
    if (it == p->end()) return std::nullopt;
    p = &*it;
  }
  if (!p->is_number()) return std::nullopt;
  return p->get<double>();
}

struct Column {
  const char* header;
  std::function<std::optional<double>(const nlohmann::json&)> get;
  int precision;
  bool timing = false;  // differs between runs of the same job (machine load): not in the statistics
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"odom t_rel %",
       [](const nlohmann::json& m) {
         return at(m, {"odometry", "t_rel_pct"});
       },
       3},
      {"odom r_rel deg/100m",
       [](const nlohmann::json& m) {
         return at(m, {"odometry", "r_rel_deg_per_100m"});
       },
       3},
      {"odom ATE m",
       [](const nlohmann::json& m) {
         return at(m, {"odometry", "ate_m"});
       },
       3},
      {"SLAM t_rel %",
       [](const nlohmann::json& m) {
         return at(m, {"slam", "t_rel_pct"});
       },
       3},
      {"SLAM r_rel deg/100m",
       [](const nlohmann::json& m) {
         return at(m, {"slam", "r_rel_deg_per_100m"});
       },
       3},
      {"SLAM ATE m",
       [](const nlohmann::json& m) {
         return at(m, {"slam", "ate_m"});
       },
       3},
      {"loop precision",
       [](const nlohmann::json& m) {
         return at(m, {"loops", "precision"});
       },
       3},
      {"loop recall",
       [](const nlohmann::json& m) {
         return at(m, {"loops", "recall"});
       },
       3},
      {"loops accepted",
       [](const nlohmann::json& m) {
         return at(m, {"loops", "accepted"});
       },
       0},
      {"dangerous failures",
       [](const nlohmann::json& m) {
         return at(m, {"loops", "dangerous_failures"});
       },
       0},
      {"same-direction recall",
       [](const nlohmann::json& m) {
         return at(m, {"loops", "by_direction", "same", "recall"});
       },
       3},
      {"opposite-direction recall",
       [](const nlohmann::json& m) {
         return at(m, {"loops", "by_direction", "opposite", "recall"});
       },
       3},
      {"ms per scan",
       [](const nlohmann::json& m) -> std::optional<double> {
         auto t = at(m, {"timing", "total_s"});
         auto s = at(m, {"data", "scans"});
         if (!t || !s || *s <= 0) return std::nullopt;
         return *t * 1e3 / *s;
       },
       2, true},
      {"x real time",
       [](const nlohmann::json& m) {
         return at(m, {"timing", "realtime_factor"});
       },
       1, true},
  };
  return c;
}

std::string fixed(double v, int precision) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

// A paired comparison's cell: median difference, p (two digits, scientific below 1e-3), pairs.
std::string pairedCell(const eval::WilcoxonResult& w, std::size_t pairs) {
  std::ostringstream pv;
  pv << std::setprecision(2) << (w.p_two_sided < 1e-3 ? std::scientific : std::defaultfloat) << w.p_two_sided;
  return fixed(w.median_difference, 3) + " (p " + pv.str() + ", n " + std::to_string(pairs) + ")";
}

bool succeeded(const Job& j) { return j.status == "ok" || j.status == "cached"; }

// One row per job (results.md, results.csv); returns how many jobs failed.
int writeResults(const Plan& plan, std::ostream& out, bool quiet) {
  int failed = 0;
  std::ostringstream md, csv;
  md << "# " << plan.suite_name << "\n\nGenerated by `rslam bench " << plan.suite_path
     << "`. One row per pipeline × sequence" << (plan.has_seeds ? " × seed" : "")
     << "; ATE after SE(3) alignment; KITTI drift over 100–800 m segments (empty: path too short or no ground truth)"
     << (plan.has_seeds ? "; statistics over the seeds in summary.md" : "") << ".\n\n| pipeline | sequence | "
     << (plan.has_seeds ? "seed | " : "") << "status";
  csv << "pipeline,sequence," << (plan.has_seeds ? "seed," : "") << "status";
  for (const auto& c : columns()) {
    md << " | " << c.header;
    csv << "," << c.header;
  }
  md << " |\n| --- | --- | " << (plan.has_seeds ? "--- | " : "") << "---";
  for (std::size_t k = 0; k < columns().size(); ++k) md << " | ---";
  md << " |\n";
  csv << "\n";
  for (const auto& j : plan.jobs) {
    const bool ok = succeeded(j);
    failed += ok ? 0 : 1;
    const nlohmann::json m = ok ? readJson(j.dir + "/metrics.json") : nlohmann::json();
    const std::string seed = j.seed ? std::to_string(*j.seed) : "";
    md << "| " << j.pipeline << " | " << j.sequence << " | " << (plan.has_seeds ? seed + " | " : "")
       << (ok ? "ok" : "FAILED (" + (j.failure.empty() ? "see " + j.dir + "/job.log" : j.failure) + ")");
    csv << j.pipeline << "," << j.sequence << "," << (plan.has_seeds ? seed + "," : "") << (ok ? "ok" : "failed");
    for (const auto& c : columns()) {
      const std::optional<double> v = ok ? c.get(m) : std::nullopt;
      const std::string cell = v ? fixed(*v, c.precision) : "";
      md << " | " << cell;
      csv << "," << cell;
    }
    md << " |\n";
    csv << "\n";
  }
  std::ofstream(plan.out_dir + "/results.md") << md.str();
  std::ofstream(plan.out_dir + "/results.csv") << csv.str();
  if (!quiet)
    out << "\n" << md.str() << "\ntable: " << plan.out_dir << "/results.md, " << plan.out_dir << "/results.csv\n";
  return failed;
}

std::string cell(const eval::SampleSummary& s, int precision) {
  if (s.n == 0) return "";
  std::string c = fixed(s.mean, precision);
  if (s.has_interval)
    c += " ± " + fixed(s.stddev, precision) + " [" + fixed(s.ci95_low, precision) + ", " +
         fixed(s.ci95_high, precision) + "]";
  return c;
}

// Statistics over the seeds of each pipeline × sequence (summary.md, summary.csv) and the paired
// SLAM-against-odometry comparison (paired.csv and the summary's last columns).
void writeSummary(const Plan& plan, std::ostream& out, bool quiet) {
  struct Group {
    std::string pipeline, sequence;
    std::size_t jobs = 0;
    std::vector<nlohmann::json> metrics;  // of the successful jobs, in seed order
    std::vector<std::int64_t> seeds;      // the seed of each of them
  };
  std::vector<Group> groups;
  for (const auto& j : plan.jobs) {
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const Group& x) { return x.pipeline == j.pipeline && x.sequence == j.sequence; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{j.pipeline, j.sequence, 0, {}, {}});
    ++g->jobs;
    if (succeeded(j)) {
      g->metrics.push_back(readJson(j.dir + "/metrics.json"));
      g->seeds.push_back(j.seed.value_or(0));
    }
  }
  struct Stat {
    const char* header;
    std::function<std::optional<double>(const nlohmann::json&)> get;
    int precision;
  };
  std::vector<Stat> stats;
  for (const auto& c : columns())
    if (!c.timing) stats.push_back({c.header, c.get, c.precision});
  stats.insert(stats.begin() + 6, Stat{"SLAM / odom ATE",
                                       [](const nlohmann::json& m) -> std::optional<double> {
                                         auto s = at(m, {"slam", "ate_m"});
                                         auto o = at(m, {"odometry", "ate_m"});
                                         if (!s || !o || *o <= 0) return std::nullopt;
                                         return *s / *o;
                                       },
                                       3});
  struct Paired {
    const char* name;
    std::function<std::optional<double>(const nlohmann::json&)> slam, odom;
  };
  const std::vector<Paired> paired = {{"ATE m",
                                       [](const nlohmann::json& m) {
                                         return at(m, {"slam", "ate_m"});
                                       },
                                       [](const nlohmann::json& m) {
                                         return at(m, {"odometry", "ate_m"});
                                       }},
                                      {"t_rel %",
                                       [](const nlohmann::json& m) {
                                         return at(m, {"slam", "t_rel_pct"});
                                       },
                                       [](const nlohmann::json& m) {
                                         return at(m, {"odometry", "t_rel_pct"});
                                       }}};

  std::ostringstream md, csv, pcsv;
  md << "# " << plan.suite_name << ": statistics over seeds\n\nGenerated by `rslam bench " << plan.suite_path
     << "`. Each cell: mean ± sample standard deviation [95 % confidence interval of the mean, Student's t] over "
        "the seeds whose job succeeded (n); one value: no interval. SLAM − odometry: median paired difference over "
        "seeds and the two-sided p of a Wilcoxon signed-rank test (exact for ≤ 50 seeds; zero differences "
        "dropped). Columns without a value in any row are left out. Per-seed rows: results.md.\n\n";
  csv << "pipeline,sequence,metric,n,mean,stddev,ci95_low,ci95_high,median,min,max\n";
  pcsv << "pipeline,sequence,metric,n_pairs,n_nonzero,median_difference,w_plus,w_minus,p_two_sided,exact\n";
  std::vector<std::string> headers = {"pipeline", "sequence", "n"};
  for (const auto& s : stats) headers.push_back(s.header);
  for (const auto& p : paired) headers.push_back(std::string("SLAM − odom ") + p.name + " (p)");
  std::vector<std::vector<std::string>> grid;
  for (const auto& g : groups) {
    std::vector<std::string> row = {
        g.pipeline, g.sequence,
        std::to_string(g.metrics.size()) + (g.metrics.size() < g.jobs ? " of " + std::to_string(g.jobs) : "")};
    for (const auto& s : stats) {
      std::vector<double> v;
      for (const auto& m : g.metrics)
        if (auto x = s.get(m)) v.push_back(*x);
      const eval::SampleSummary sum = eval::summarize(v);
      // Counts get a decimal: their mean over seeds is rarely whole.
      row.push_back(cell(sum, std::max(1, s.precision)));
      if (sum.n > 0)
        csv << g.pipeline << "," << g.sequence << "," << s.header << "," << sum.n << "," << sum.mean << ","
            << sum.stddev << "," << sum.ci95_low << "," << sum.ci95_high << "," << sum.median << "," << sum.min << ","
            << sum.max << "\n";
    }
    for (const auto& p : paired) {
      std::vector<double> a, b;
      for (const auto& m : g.metrics) {
        const auto x = p.slam(m), y = p.odom(m);
        if (x && y) {
          a.push_back(*x);
          b.push_back(*y);
        }
      }
      if (a.empty()) {
        row.emplace_back();
        continue;
      }
      const eval::WilcoxonResult w = eval::wilcoxonSignedRank(a, b);
      row.push_back(pairedCell(w, a.size()));
      pcsv << g.pipeline << "," << g.sequence << "," << p.name << "," << a.size() << "," << w.n << ","
           << w.median_difference << "," << w.w_plus << "," << w.w_minus << "," << w.p_two_sided << ","
           << (w.exact ? "true" : "false") << "\n";
    }
    grid.push_back(row);
  }
  std::vector<bool> keep(headers.size(), false);
  for (std::size_t c = 0; c < headers.size(); ++c) {
    keep[c] = c < 3;
    for (const auto& row : grid) keep[c] = keep[c] || !row[c].empty();
  }
  auto line = [&](const std::vector<std::string>& cells) {
    md << "|";
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (keep[c]) md << " " << cells[c] << " |";
    md << "\n";
  };
  line(headers);
  line(std::vector<std::string>(headers.size(), "---"));
  for (const auto& row : grid) line(row);

  // Every other pipeline against the suite's baseline (`baseline:` / --baseline; by default its
  // first pipeline: an ablation's "full", a method's baseline), paired on the seeds both finished: whether a difference
  // is more than seed noise.
  std::ostringstream bcsv;
  bcsv << "sequence,pipeline,baseline,metric,n_pairs,n_nonzero,median_difference,w_plus,w_minus,p_two_sided,exact\n";
  const std::string baseline = !plan.baseline.empty() ? plan.baseline
                               : groups.empty()       ? std::string()
                                                      : groups.front().pipeline;
  // The SLAM metrics, then the odometry's (a suite of odometry methods has only those).
  struct BaselineMetric {
    std::string label;
    std::function<std::optional<double>(const nlohmann::json&)> get;
  };
  std::vector<BaselineMetric> compared;
  for (const auto& p : paired) compared.push_back({std::string("SLAM ") + p.name, p.slam});
  for (const auto& p : paired) compared.push_back({std::string("odom ") + p.name, p.odom});
  std::vector<bool> used(compared.size(), false);
  std::vector<std::vector<std::string>> brows;
  for (const auto& g : groups) {
    if (g.pipeline == baseline) continue;
    const auto b = std::find_if(groups.begin(), groups.end(),
                                [&](const Group& x) { return x.pipeline == baseline && x.sequence == g.sequence; });
    if (b == groups.end()) continue;
    std::vector<std::string> row = {g.pipeline, g.sequence};
    bool any = false;
    for (std::size_t m = 0; m < compared.size(); ++m) {
      std::vector<double> x, y;
      for (std::size_t i = 0; i < g.metrics.size(); ++i) {
        const auto k = std::find(b->seeds.begin(), b->seeds.end(), g.seeds[i]);
        if (k == b->seeds.end()) continue;
        const auto v = compared[m].get(g.metrics[i]);
        const auto w = compared[m].get(b->metrics[static_cast<std::size_t>(k - b->seeds.begin())]);
        if (v && w) {
          x.push_back(*v);
          y.push_back(*w);
        }
      }
      if (x.empty()) {
        row.emplace_back();
        continue;
      }
      any = used[m] = true;
      const eval::WilcoxonResult w = eval::wilcoxonSignedRank(x, y);
      row.push_back(pairedCell(w, x.size()));
      bcsv << g.sequence << "," << g.pipeline << "," << baseline << "," << compared[m].label << "," << x.size() << ","
           << w.n << "," << w.median_difference << "," << w.w_plus << "," << w.w_minus << "," << w.p_two_sided << ","
           << (w.exact ? "true" : "false") << "\n";
    }
    if (any) brows.push_back(row);
  }
  if (!brows.empty()) {
    md << "\nAgainst the " << (plan.baseline.empty() ? "first pipeline" : "baseline") << " (" << baseline
       << "), paired on seeds: median difference of each metric (pipeline − " << baseline
       << ") and the Wilcoxon signed-rank p.\n\n| pipeline | sequence";
    for (std::size_t m = 0; m < compared.size(); ++m)
      if (used[m]) md << " | " << compared[m].label << " − " << baseline << " (p)";
    md << " |\n| --- | ---";
    for (std::size_t m = 0; m < compared.size(); ++m)
      if (used[m]) md << " | ---";
    md << " |\n";
    for (const auto& row : brows) {
      md << "| " << row[0] << " | " << row[1];
      for (std::size_t m = 0; m < compared.size(); ++m)
        if (used[m]) md << " | " << row[2 + m];
      md << " |\n";
    }
  }
  std::ofstream(plan.out_dir + "/summary.md") << md.str();
  std::ofstream(plan.out_dir + "/summary.csv") << csv.str();
  std::ofstream(plan.out_dir + "/paired.csv") << pcsv.str();
  std::ofstream(plan.out_dir + "/pipelines.csv") << bcsv.str();
  if (!quiet)
    out << "\n"
        << md.str() << "\nstatistics: " << plan.out_dir << "/summary.md, summary.csv, paired.csv, pipelines.csv\n";
}

// Tables, figures, the exit code: what every way of finishing a suite ends with.
int finish(Plan& plan, bool quiet, bool plot, std::ostream& out, std::ostream& err) {
  const int failed = writeResults(plan, out, quiet);
  if (plan.has_seeds) writeSummary(plan, out, quiet);
  if (plot) {
    const bool drawn = runPlotScript("plot_suite.py", plan.out_dir, plan.out_dir + "/figures.log");
    if (!quiet)
      out << (drawn ? "figures: " + plan.out_dir + "/figures/\n"
                    : "figures not drawn (python3-matplotlib missing? see " + plan.out_dir + "/figures.log)\n");
  }
  if (failed) {
    err << "rslam: " << failed << " of " << plan.jobs.size() << " jobs failed; each job's log is in its folder\n";
    for (const auto& j : plan.jobs)
      if (!succeeded(j))
        err << "  - " << describe(j) << ": " << (j.failure.empty() ? j.dir + "/job.log" : j.failure) << "\n";
    return 1;
  }
  return 0;
}

std::string selfPath() {
  boost::system::error_code ec;
  return boost::dll::program_location(ec).string();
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
  if (!args.baseline.empty()) {
    const std::string unknown = unknownPipeline(args.baseline, pipelineNames(suite));
    if (!unknown.empty())
      problems.push_back("--baseline names no pipeline of the suite: " + unknown);
    else
      suite.baseline = args.baseline;
  }
  if (args.executor != "local" && args.executor != "slurm")
    problems.push_back("--executor must be 'local' or 'slurm', got '" + args.executor + "'");
  if (!problems.empty()) {
    err << "rslam: " << args.suite << ": " << problems.size() << " problem(s):\n";
    for (const auto& p : problems) err << "  - " << p << "\n";
    return 2;
  }
  if (!args.slurm_partition.empty()) suite.slurm.partition = args.slurm_partition;
  if (!args.slurm_time_limit.empty()) suite.slurm.time_limit = args.slurm_time_limit;
  if (args.slurm_cpus_per_task > 0) suite.slurm.cpus_per_task = args.slurm_cpus_per_task;
  if (args.slurm_mem_per_task_mb > 0) suite.slurm.mem_per_task_mb = args.slurm_mem_per_task_mb;

  const std::string out_dir = fs::absolute(args.out_dir.empty() ? "runs/bench-" + safeName(suite.name) : args.out_dir)
                                  .lexically_normal()
                                  .string();
  const std::string self = selfPath();
  std::vector<std::string> extra;
  if (!args.cache_dir.empty()) extra = {"--cache-dir", fs::absolute(args.cache_dir).lexically_normal().string()};
  Plan plan = planJobs(suite, args.suite, out_dir, self, extra);
  try {
    fs::create_directories(out_dir + "/jobs");
  } catch (const fs::filesystem_error& e) {
    err << "rslam: cannot use bench folder " << out_dir << ": " << e.what() << "\n";
    return 2;
  }
  try {
    std::string running;
    if (bench::slurmStillRunning(bench::readPlan(out_dir), &running)) {
      err << "rslam: " << out_dir << ": Slurm job array " << running
          << " of this suite is still queued or running; wait for it (`rslam bench collect " << out_dir
          << "`) or cancel it (scancel) before submitting again\n";
      return 2;
    }
  } catch (const std::runtime_error&) {
    // No earlier plan in this folder: nothing can still be running.
  }
  markFinished(plan, args.retry_failed);
  try {
    bench::writePlan(plan);
    std::ofstream cmds(out_dir + "/jobs.txt");  // every job's `rslam run`, for reading
    for (const auto& j : plan.jobs) {
      for (std::size_t k = 0; k < j.argv.size(); ++k) cmds << (k ? " " : "") << bench::shellQuote(j.argv[k]);
      cmds << "\n";
    }
  } catch (const std::exception& e) {
    err << "rslam: " << e.what() << "\n";
    return 2;
  }

  std::size_t pending = 0;
  for (const auto& j : plan.jobs) pending += j.status == "pending" ? 1 : 0;
  if (!args.emit_jobs.empty()) {
    std::ofstream f(args.emit_jobs);
    for (const auto& j : plan.jobs)
      if (j.status == "pending") f << bench::taskCommand(self, out_dir, j.index) << "\n";
    if (!f.flush()) {
      err << "rslam: cannot write " << args.emit_jobs << "\n";
      return 2;
    }
    if (!args.quiet)
      out << pending << " of " << plan.jobs.size() << " jobs to run written to " << args.emit_jobs
          << " (one command per line, e.g. `parallel -j 4 < " << args.emit_jobs << "`); then `rslam bench collect "
          << out_dir << "`\n";
    return 0;
  }

  if (args.executor == "slurm") {
    if (pending > 0) {
      std::size_t first_submission = 0;
      if (!bench::submitSlurm(plan, self, args.jobs, first_submission, out, err)) return 1;
      if (args.no_wait) {
        if (!args.quiet)
          out << "submitted; `rslam bench collect " << out_dir << "` writes the tables when the jobs have finished\n";
        return 0;
      }
      if (!bench::waitSlurm(plan, first_submission, args.poll_s, args.quiet, out, err)) return 1;
    }
    for (auto& j : plan.jobs)
      if (j.status == "pending") j.status = bench::jobState(j.dir, &j.failure) == "ok" ? "ok" : "failed";
    bench::describeSlurmFailures(plan);
  } else {
    runLocal(plan, self, std::max(1, args.jobs), args.quiet, out);
  }
  return finish(plan, args.quiet, args.plot, out, err);
}

int commandBenchCollect(const std::string& out_dir, bool quiet, bool plot, std::ostream& out, std::ostream& err,
                        const std::string& baseline) {
  Plan plan;
  try {
    plan = bench::readPlan(fs::absolute(out_dir).lexically_normal().string());
  } catch (const std::exception& e) {
    err << "rslam: " << e.what() << "\n";
    return 2;
  }
  if (!baseline.empty()) {
    std::vector<std::string> pipelines;
    for (const auto& j : plan.jobs)
      if (std::find(pipelines.begin(), pipelines.end(), j.pipeline) == pipelines.end()) pipelines.push_back(j.pipeline);
    if (const std::string unknown = unknownPipeline(baseline, pipelines); !unknown.empty()) {
      err << "rslam: --baseline names no pipeline of " << out_dir << ": " << unknown << "\n";
      return 2;
    }
    plan.baseline = baseline;  // these tables only; plan.json keeps the suite's
  }
  std::string running;
  if (bench::slurmStillRunning(plan, &running)) {
    std::size_t finished = 0;
    for (const auto& j : plan.jobs) finished += bench::jobState(j.dir) != "pending" ? 1 : 0;
    err << "rslam: Slurm job array " << running << " is still queued or running (" << finished << " of "
        << plan.jobs.size() << " jobs finished); collect again later\n";
    return 3;
  }
  for (auto& j : plan.jobs) {
    const std::string state = bench::jobState(j.dir, &j.failure);
    j.status = state == "ok" ? "ok" : "failed";
    if (state == "pending") j.failure = "never finished (not run, or stopped before it could record how it ended)";
  }
  bench::describeSlurmFailures(plan);
  return finish(plan, quiet, plot, out, err);
}

int commandBenchTask(const std::string& out_dir, std::size_t index, std::ostream& err) {
  Plan plan;
  try {
    plan = bench::readPlan(out_dir);
  } catch (const std::exception& e) {
    err << "rslam: " << e.what() << "\n";
    return 2;
  }
  if (index >= plan.jobs.size()) {
    err << "rslam: " << out_dir << "/plan.json has " << plan.jobs.size() << " jobs; no job " << index << "\n";
    return 2;
  }
  const Job& j = plan.jobs[index];
  // A previous attempt's files would make `rslam run` refuse the folder: start from an empty one.
  boost::system::error_code ec;
  fs::remove_all(j.dir, ec);
  fs::create_directories(j.dir, ec);
  if (ec) {
    err << "rslam: cannot create job folder " << j.dir << ": " << ec.message() << "\n";
    return 2;
  }
  const int fd = open((j.dir + "/job.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    err << "rslam: cannot write " << j.dir << "/job.log\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
    std::vector<char*> argv;
    for (const auto& a : j.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fd);
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) status = 127 << 8;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  try {
    bench::writeTaskRecord(j.dir, WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                           WIFSIGNALED(status) ? WTERMSIG(status) : 0, wall_s,
                           std::getenv("SLURM_JOB_ID") ? "slurm" : "task");
  } catch (const std::exception& e) {
    err << "rslam: " << e.what() << "\n";
    return code ? code : 1;
  }
  return code;
}

}  // namespace rslam
