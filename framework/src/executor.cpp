#include "rslam/framework/executor.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <boost/filesystem.hpp>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "crash_record.hpp"
#include "line_file.hpp"
#include "model_provenance.hpp"
#include "run_recorder.hpp"
#include "rslam/geometry.hpp"
#include "rslam/io/trajectory_io.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/run_folder.hpp"
#include "rslam/framework/text.hpp"
#include "run_metrics.hpp"

namespace fs = boost::filesystem;

namespace rslam {
namespace {

using detail::LineFile;
using detail::RunRecorder;
using detail::writeWholeFile;

using Clock = std::chrono::steady_clock;

// "a radar_cloud message", "an imu message".
const char* article(const char* word) { return word && word[0] && std::strchr("aeiou", word[0]) ? "an" : "a"; }

// Set by the handler of SIGINT/SIGTERM/SIGHUP (only this and _exit: async-signal-safe); the source
// loop polls it between messages, so the message in flight is finished and the run closed properly.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void onStopSignal(int sig) {
  if (g_stop_signal != 0) _exit(128 + sig);  // the second signal: leave now (streamed files hold whole lines)
  g_stop_signal = sig;
}

// Installs the handlers for the length of one run and restores the previous ones (a test or a
// command running several pipelines gets its own handling back).
class StopSignalGuard {
 public:
  StopSignalGuard() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // reads and writes in flight continue; the flag is polled
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &sa, &old_[i]);
  }
  ~StopSignalGuard() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &old_[i], nullptr);
  }
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
  static constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> old_{};
};

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string formatStamp(StampNs t) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << nsToSeconds(t) << " s";
  return os.str();
}

class Runner;

class RunContext : public Context {
 public:
  RunContext(Runner& runner, std::string node_name, std::uint64_t seed)
      : runner_(runner), name_(std::move(node_name)), seed_(seed) {}
  std::uint64_t seed() const override { return seed_; }
  const std::string& nodeName() const override { return name_; }
  void log(LogLevel level, const std::string& message) override;
  std::string resolvePath(const std::string& path) const override;
  std::string runDirectory() const override;
  std::string cacheDirectory() const override;
  std::shared_ptr<Plugin> createPlugin(const std::string& plugin_name, Role expected_role,
                                       const std::string& params_yaml) override;
  void count(const std::string& counter, double increment) override;

 private:
  Runner& runner_;
  std::string name_;
  std::uint64_t seed_;
};

class Runner {
 public:
  Runner(PipelineSpec& spec, PluginRegistry& registry, const RunOptions& options)
      : spec_(spec), registry_(registry), options_(options) {
    show_progress_ = options.progress_bar && !options.quiet && isatty(STDERR_FILENO);
  }

  RunResult run();

  // --- services for contexts ---
  void log(const std::string& node, LogLevel level, const std::string& message) {
    static const char* names[] = {"debug", "info", "warn", "error"};
    const std::string line = "[" + std::string(names[static_cast<int>(level)]) + "] " + node + ": " + message;
    if (log_file_.isOpen() && !log_file_.write(line + "\n") && !log_failed_) {
      log_failed_ = true;  // reported once, at the end; the terminal still gets the lines below
      result_.write_errors.push_back(log_file_.describe());
    }
    if (options_.on_log_line) options_.on_log_line(line);
    if (level >= LogLevel::Warn || (!options_.quiet && level == LogLevel::Info)) {
      clearProgress();
      std::cerr << line << "\n";
    }
  }
  std::string resolvePath(const std::string& p) const {
    fs::path path(p);
    if (path.empty() || path.is_absolute()) return p;
    return (fs::path(spec_.config_dir) / path).lexically_normal().string();
  }
  const std::string& runDir() const { return result_.run_dir; }
  const std::string& cacheDir() const { return options_.cache_dir; }
  void count(const std::string& node, const std::string& counter, double inc) {
    result_.counters[node][counter] += inc;
  }
  std::shared_ptr<Plugin> createComponent(const std::string& owner, const std::string& plugin_name, Role role,
                                          const std::string& params_yaml);
  std::uint64_t seedFor(const std::string& name) const { return splitmix64(spec_.seed ^ fnv1a(name)); }
  // Warns (once per node and file, counter model_profile_mismatches) when a classifier's model was
  // trained on other data than this run reads: world, sensor profile, detection model, source.
  void checkModelData(const std::string& owner, const PluginDescriptor& d, const Params& params);

  // --- dispatch ---
  void dispatch(std::size_t node, std::size_t port, Message msg);

 private:
  struct NodeEmitter : Emitter {
    Runner* runner = nullptr;
    std::size_t node = 0;
    void emit(std::size_t port, Message msg) override { runner->dispatch(node, port, std::move(msg)); }
  };
  struct CaptureEmitter : Emitter {
    std::size_t node = 0;
    std::deque<std::pair<std::size_t, Message>> queue;
    void emit(std::size_t port, Message msg) override { queue.emplace_back(port, std::move(msg)); }
  };
  struct Frame {
    std::size_t node;
    double nested_s;
  };

  template <typename F>
  void timed(std::size_t node, const char* phase, const Message* msg, F&& fn);
  // "node 'x' (plugin y 1.0.0) failed <phase> [an imu message at t=…]".
  std::string failure(std::size_t node, const char* phase, const Message* msg) const;
  void openOutputs();
  void closeOutputs(std::string status);
  void writeFailed(const std::string& what);
  bool refill(std::size_t source_index);
  void updateProgress(bool force);
  void clearProgress() {
    if (progress_shown_) {
      std::cerr << "\r\033[K" << std::flush;
      progress_shown_ = false;
    }
  }

  PipelineSpec& spec_;
  PluginRegistry& registry_;
  RunOptions options_;
  RunResult result_;
  std::vector<std::unique_ptr<RunContext>> contexts_;
  std::deque<std::unique_ptr<RunContext>> component_contexts_;
  std::vector<NodeEmitter> emitters_;
  std::vector<std::vector<std::vector<std::pair<std::size_t, std::size_t>>>> subscribers_;  // [node][port]
  std::vector<std::size_t> sources_;
  std::vector<CaptureEmitter> captures_;  // per source
  std::vector<StampNs> last_source_stamp_;
  std::vector<Frame> stack_;
  RunRecorder recorder_{result_};
  StampNs first_stamp_ = 0, last_stamp_ = 0;
  bool have_stamp_ = false;
  LineFile log_file_;
  bool log_failed_ = false;
  bool show_progress_ = false, progress_shown_ = false;
  Clock::time_point start_, last_progress_;
  std::optional<detail::DataDescription> run_data_;  // the run's data node, described on first use
  std::set<std::string> checked_models_;             // "owner\nfile"
};

void RunContext::log(LogLevel level, const std::string& message) { runner_.log(name_, level, message); }
std::string RunContext::resolvePath(const std::string& path) const { return runner_.resolvePath(path); }
std::string RunContext::runDirectory() const { return runner_.runDir(); }
std::string RunContext::cacheDirectory() const { return runner_.cacheDir(); }
std::shared_ptr<Plugin> RunContext::createPlugin(const std::string& plugin_name, Role expected_role,
                                                 const std::string& params_yaml) {
  return runner_.createComponent(name_, plugin_name, expected_role, params_yaml);
}
void RunContext::count(const std::string& counter, double increment) { runner_.count(name_, counter, increment); }

std::shared_ptr<Plugin> Runner::createComponent(const std::string& owner, const std::string& plugin_name, Role role,
                                                const std::string& params_yaml) {
  const PluginDescriptor& d = registry_.find(plugin_name);
  const std::string ctx = "node '" + owner + "': component '" + plugin_name + "' " + d.version;
  if (d.role != role)
    throw ConfigError(ctx + ": expected a plugin of role '" + toString(role) + "', but it is a '" + toString(d.role) +
                      "'");
  ConfigNode params;
  if (!params_yaml.empty()) params = parseYaml(params_yaml, ctx + " parameters");
  std::vector<std::string> problems;
  Params validated = validateParams(&params, d.schema, ctx, problems, registry_);
  if (!problems.empty()) throw ConfigError(problems);
  auto instance = registry_.create(plugin_name);
  const std::string name = owner + "/" + plugin_name + "#" + std::to_string(component_contexts_.size());
  component_contexts_.push_back(std::make_unique<RunContext>(*this, name, seedFor(name)));
  instance->configure(validated, *component_contexts_.back());
  if (d.role == Role::Classifier) checkModelData(owner, d, validated);
  return instance;
}

void Runner::checkModelData(const std::string& owner, const PluginDescriptor& d, const Params& params) {
  for (const auto& s : d.schema.specs()) {
    if (s.unit != "path" || !params.has(s.key)) continue;
    const auto* file = std::get_if<std::string>(&params.values().at(s.key));
    if (!file || file->empty()) continue;
    const std::string path = resolvePath(*file);
    if (!checked_models_.insert(owner + "\n" + path).second) continue;
    if (!run_data_) run_data_ = detail::describeData(spec_);
    const auto m = detail::compareModelData(path, *run_data_);
    if (!m) continue;
    std::string differ;
    for (const auto& k : m->differ) differ += (differ.empty() ? "" : ", ") + k;
    count(owner, "model_profile_mismatches", 1.0);
    log(owner, LogLevel::Warn,
        "model " + path + " (" + d.name + " parameter '" + s.key + "') was trained on " + m->trained_on +
            ", but this run's data node '" + run_data_->node + "' gives " + m->run_uses + " (differs in " + differ +
            (m->other_source ? "; a recording's sensor profile cannot be read from the config" : "") +
            "): its scores may not mean here what they meant in training; retrain on this data or "
            "see models/README.md");
  }
}

template <typename F>
void Runner::timed(std::size_t node, const char* phase, const Message* msg, F&& fn) {
  const auto t0 = Clock::now();
  stack_.push_back({node, 0.0});
  // Where a crash handler would say the run died (restored when a nested call returns).
  CrashSite& site = crashSite();
  const CrashSite outer = site;
  const PipelineNode& here = spec_.nodes[node];
  site.node = here.name.c_str();
  site.plugin = here.plugin.c_str();
  site.version = here.descriptor->version.c_str();
  site.phase = phase;
  site.has_stamp = msg != nullptr;
  site.stamp_ns = msg ? msg->stamp_ns : 0;
  site.message_kind = msg ? toString(msg->kind()) : nullptr;
  try {
    fn();
  } catch (const RunError&) {
    stack_.pop_back();
    site = outer;
    throw;
  } catch (const std::exception& e) {
    stack_.pop_back();
    site = outer;
    throw RunError(failure(node, phase, msg) + ": " + e.what(), spec_.nodes[node].name);
  } catch (...) {
    // Not a std::exception (a plugin threw an int, a string literal, ...): still this node's failure.
    stack_.pop_back();
    site = outer;
    throw RunError(failure(node, phase, msg) + ": it threw something that is not a std::exception",
                   spec_.nodes[node].name);
  }
  site = outer;
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  const double self = elapsed - stack_.back().nested_s;
  stack_.pop_back();
  auto& t = result_.timing[spec_.nodes[node].name];
  t.total_ms += self * 1e3;
  ++t.calls;
  if (!stack_.empty()) stack_.back().nested_s += elapsed;
}

std::string Runner::failure(std::size_t node, const char* phase, const Message* msg) const {
  const PipelineNode& pn = spec_.nodes[node];
  std::string what = "node '" + pn.name + "' (plugin " + pn.plugin + " " + pn.descriptor->version + ") failed " + phase;
  if (msg)
    what += std::string(" ") + article(toString(msg->kind())) + " " + toString(msg->kind()) +
            " message at t=" + formatStamp(msg->stamp_ns);
  return what;
}

void Runner::dispatch(std::size_t node, std::size_t port, Message msg) {
  const PipelineNode& pn = spec_.nodes[node];
  if (port >= pn.outputs.size())
    throw RunError("node '" + pn.name + "' (plugin " + pn.plugin + " " + pn.descriptor->version +
                       ") emitted on output " + std::to_string(port) + " but declares only " +
                       std::to_string(pn.outputs.size()) + " outputs",
                   pn.name);
  if (msg.kind() != pn.outputs[port].kind)
    throw RunError("node '" + pn.name + "' (plugin " + pn.plugin + " " + pn.descriptor->version + ") emitted " +
                       article(toString(msg.kind())) + " " + toString(msg.kind()) + " message on output '" +
                       pn.outputs[port].name + "', which is declared as " + toString(pn.outputs[port].kind),
                   pn.name);
  ++result_.messages;
  recorder_.observe(node, spec_.nodes[node].descriptor->role, spec_.nodes[node].name, msg);
  if (options_.on_message) options_.on_message(spec_.nodes[node].name, spec_.nodes[node].descriptor->role, msg);
  for (const auto& [consumer, input] : subscribers_[node][port])
    timed(consumer, "while processing", &msg,
          [&] { spec_.nodes[consumer].node->process(input, msg, emitters_[consumer]); });
}

void Runner::openOutputs() {
  if (options_.out_dir.empty()) return;
  // Throws OutputFolderError before anything is written: a refused folder is left as it was.
  const std::string dir_text = prepareOutputFolder(options_.out_dir, options_.overwrite);
  const fs::path dir(dir_text);
  std::string cfg =
      "# resolved configuration of this run (includes and --set overrides applied)\n# source: " + spec_.config_path +
      "\n";
  // Which library ran each plugin (also in metrics.json "plugins").
  for (const auto& p : spec_.plugins)
    cfg += "# plugin " + p.name + " " + p.version + " (SDK " + p.sdk_version + ") from " + p.library_path +
           (p.library_fnv1a64.empty() ? "" : " fnv1a64 " + p.library_fnv1a64) + "\n";
  cfg += toYaml(spec_.resolved);
  if (const std::string e = writeWholeFile(dir / "config.resolved.yaml", cfg); !e.empty()) throw RunError(e, "");
  result_.run_dir = dir_text;  // from here on the folder gets metrics.json whatever happens
  if (!log_file_.open(dir / "log.txt")) throw RunError(log_file_.describe(), "");
  recorder_.openFiles(dir);
}

void Runner::writeFailed(const std::string& what) {
  result_.write_errors.push_back(what);
  log("runtime", LogLevel::Error, what);
}

void Runner::closeOutputs(std::string status) {
  result_.total_s = std::chrono::duration<double>(Clock::now() - start_).count();
  result_.data_duration_s = have_stamp_ ? nsToSeconds(last_stamp_ - first_stamp_) : 0.0;
  recorder_.collectSlam();
  if (const std::size_t bad = recorder_.nonfiniteOdometryPoses()) {
    result_.counters["runtime"]["nonfinite_odometry_poses"] = static_cast<double>(bad);
    log("runtime", LogLevel::Warn,
        "the odometry emitted " + std::to_string(bad) + " non-finite poses, the first at " +
            formatStamp(recorder_.firstNonfiniteStamp()) +
            ": its trajectory metrics are not meaningful (trajectory_odom.tum shows them as nan)");
  }
  try {
    result_.metrics = computeRunMetrics(result_);
  } catch (const std::exception& e) {
    log("runtime", LogLevel::Error, std::string("computing metrics failed: ") + e.what());
  }
  auto metricsText = [&] {
    try {
      return metricsToJson(result_, spec_, status);
    } catch (const std::exception& e) {
      log("runtime", LogLevel::Error, std::string("writing the metrics failed: ") + e.what());
      return "{\"status\": \"" + status + "\", \"metrics_error\": \"see log\"}\n";
    }
  };
  if (result_.run_dir.empty()) {
    result_.metrics_json = metricsText();
    return;
  }
  const fs::path dir(result_.run_dir);
  // Every write is checked: a run whose files are not all on disk is not reported as a success.
  if (!result_.slam.empty()) {
    std::string text = "# timestamp tx ty tz qx qy qz qw  (SLAM, optimised keyframes, world <- base)\n";
    for (const auto& p : result_.slam) text += io::formatTumLine(p) + "\n";
    if (const std::string e = writeWholeFile(dir / "trajectory_slam.tum", text); !e.empty()) writeFailed(e);
  }
  try {
    if (const std::string e = writeWholeFile(dir / "loops.csv", loopsCsv(result_)); !e.empty()) writeFailed(e);
    if (!result_.moved_loop_candidates.empty())
      if (const std::string e =
              writeWholeFile(dir / "loop_revisions.csv", loopsCsv(result_, result_.moved_loop_candidates));
          !e.empty())
        writeFailed(e);
  } catch (const std::exception& e) {
    log("runtime", LogLevel::Error, std::string("writing loops.csv failed: ") + e.what());
  }
  for (const auto& e : recorder_.closeFiles()) writeFailed(e);
  auto downgrade = [&] {
    if (status == "interrupted" || status == "failed") return;
    status = "failed";
    result_.ok = false;
    result_.error = result_.write_errors.front();
  };
  if (!result_.write_errors.empty()) downgrade();
  // The log's last line before metrics.json, so metrics.json can still say the log is incomplete.
  if (log_file_.isOpen() && !log_file_.write("[info] runtime: run " + status + "\n") && !log_failed_) {
    log_failed_ = true;
    result_.write_errors.push_back(log_file_.describe());
    downgrade();
  }
  result_.metrics_json = metricsText();
  if (const std::string e = writeWholeFile(dir / "metrics.json", result_.metrics_json, true); !e.empty()) {
    result_.ok = false;
    if (result_.error.empty()) result_.error = e;
    writeFailed(e);
  } else {
    result_.metrics_written = true;
  }
  if (!log_file_.close() && !log_failed_) {
    result_.write_errors.push_back(log_file_.describe());
    result_.ok = false;
    if (result_.error.empty()) result_.error = result_.write_errors.back();
  }
}

bool Runner::refill(std::size_t s) {
  auto& cap = captures_[s];
  const std::size_t node = sources_[s];
  auto* src = static_cast<Source*>(spec_.nodes[node].node);
  bool more = true;
  // A well-behaved source emits one message per call; tolerate zero (skip) by asking again.
  while (cap.queue.empty() && more && g_stop_signal == 0)
    timed(node, "while producing", nullptr, [&] { more = src->next(cap); });
  return !cap.queue.empty();
}

void Runner::updateProgress(bool force) {
  if (!show_progress_) return;
  const auto now = Clock::now();
  if (!force && now - last_progress_ < std::chrono::milliseconds(200)) return;
  last_progress_ = now;
  double frac = -1.0;
  for (std::size_t node : sources_) {
    const double p = static_cast<Source*>(spec_.nodes[node].node)->progress();
    if (p >= 0.0) frac = frac < 0.0 ? p : std::min(frac, p);
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::ostringstream os;
  os << "\r\033[K";
  if (frac >= 0.0) {
    const int width = 30;
    const int filled = static_cast<int>(std::round(std::min(1.0, frac) * width));
    os << "[" << std::string(static_cast<std::size_t>(filled), '=')
       << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << std::fixed << std::setprecision(1)
       << frac * 100.0 << "% ";
  }
  os << std::fixed << std::setprecision(1) << result_.scans << " scans, "
     << (elapsed > 0 ? static_cast<double>(result_.scans) / elapsed : 0.0) << " scans/s";
  if (have_stamp_ && elapsed > 0) os << ", " << nsToSeconds(last_stamp_ - first_stamp_) / elapsed << "x real time";
  if (frac > 0.01) os << ", ETA " << static_cast<int>(elapsed * (1.0 - frac) / frac) << " s";
  std::cerr << os.str() << std::flush;
  progress_shown_ = true;
}

RunResult Runner::run() {
  start_ = last_progress_ = Clock::now();
  const std::size_t n = spec_.nodes.size();
  subscribers_.resize(n);
  emitters_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    subscribers_[i].resize(spec_.nodes[i].outputs.size());
    emitters_[i].runner = this;
    emitters_[i].node = i;
    if (spec_.nodes[i].descriptor->role == Role::Source) sources_.push_back(i);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (spec_.nodes[i].descriptor->role == Role::Odometry) {
      recorder_.setOdometryNode(i);  // the first odometry node
      break;
    }
  for (const auto& e : spec_.edges) subscribers_[e.producer][e.output].emplace_back(e.consumer, e.input);

  std::string status = "failed";
  StopSignalGuard signal_guard;
  std::optional<CrashGuard> crash_guard;
  try {
    openOutputs();
    crash_guard.emplace(result_.run_dir.empty() ? "" : (fs::path(result_.run_dir) / "metrics.json").string(),
                        log_file_.fd(), spec_.name);
    log("runtime", LogLevel::Debug, "pipeline '" + spec_.name + "' with " + std::to_string(n) + " nodes");
    for (const auto& w : spec_.warnings) log("runtime", LogLevel::Warn, w);
    for (std::size_t i = 0; i < n; ++i) {
      auto& pn = spec_.nodes[i];
      contexts_.push_back(std::make_unique<RunContext>(*this, pn.name, seedFor(pn.name)));
      timed(i, "while configuring", nullptr, [&] { pn.instance->configure(pn.params, *contexts_.back()); });
    }
    captures_.resize(sources_.size());
    last_source_stamp_.assign(sources_.size(), std::numeric_limits<StampNs>::min());
    std::vector<bool> live(sources_.size());
    for (std::size_t s = 0; s < sources_.size(); ++s) live[s] = refill(s);
    while (true) {
      if (g_stop_signal != 0) break;
      std::size_t best = sources_.size();
      for (std::size_t s = 0; s < sources_.size(); ++s)
        if (live[s] && (best == sources_.size() ||
                        captures_[s].queue.front().second.stamp_ns < captures_[best].queue.front().second.stamp_ns))
          best = s;
      if (best == sources_.size()) break;
      auto [port, msg] = std::move(captures_[best].queue.front());
      captures_[best].queue.pop_front();
      const PipelineNode& src = spec_.nodes[sources_[best]];
      if (msg.stamp_ns < last_source_stamp_[best])
        throw RunError("source '" + src.name + "' (plugin " + src.plugin + " " + src.descriptor->version +
                           ") emitted a message at t=" + formatStamp(msg.stamp_ns) + " after one at t=" +
                           formatStamp(last_source_stamp_[best]) + "; sources must emit in non-decreasing stamp order",
                       src.name);
      last_source_stamp_[best] = msg.stamp_ns;
      if (!have_stamp_) first_stamp_ = msg.stamp_ns, have_stamp_ = true;
      last_stamp_ = std::max(last_stamp_, msg.stamp_ns);
      dispatch(sources_[best], port, std::move(msg));
      if (captures_[best].queue.empty()) live[best] = refill(best);
      updateProgress(false);
    }
    // Interrupted or not, the nodes finish: an optimizer emits its graph of what it has.
    if (g_stop_signal != 0) {
      result_.signal = g_stop_signal;
      result_.signal_name = signalName(result_.signal);
      clearProgress();
      log("runtime", LogLevel::Warn,
          "interrupted by " + result_.signal_name + " after " + std::to_string(result_.scans) +
              " scans; finishing the nodes and writing the run folder (a second signal quits at once)");
    }
    for (std::size_t i = 0; i < n; ++i)
      timed(i, "while finishing", nullptr, [&] { spec_.nodes[i].node->finish(emitters_[i]); });
    updateProgress(true);
    clearProgress();
    if (result_.signal != 0) {
      status = "interrupted";
      result_.error = "interrupted by " + result_.signal_name;
    } else {
      status = "ok";
      result_.ok = true;
    }
  } catch (const OutputFolderError& e) {
    result_.error = e.what();
    result_.output_folder_error = true;
  } catch (const RunError& e) {
    clearProgress();
    result_.error = e.what();
    result_.failed_node = e.node();
  } catch (const std::exception& e) {
    clearProgress();
    result_.error = e.what();
  }
  crash_guard.reset();  // closing the outputs is the runtime's own work again
  if (!result_.ok && result_.signal == 0) log("runtime", LogLevel::Error, "run failed: " + result_.error);
  closeOutputs(status);
  return std::move(result_);
}

}  // namespace

RunResult runPipeline(PipelineSpec& spec, PluginRegistry& registry, const RunOptions& options) {
  Runner runner(spec, registry, options);
  return runner.run();
}

}  // namespace rslam
