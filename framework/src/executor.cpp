#include "rslam/framework/executor.hpp"

#include <unistd.h>

#include <boost/filesystem.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "rslam/eval/trajectory_io.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/text.hpp"
#include "run_metrics.hpp"

namespace fs = boost::filesystem;

namespace rslam {
namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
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
  RunContext(Runner& runner, std::string node_name, std::uint64_t seed) : runner_(runner), name_(std::move(node_name)), seed_(seed) {}
  std::uint64_t seed() const override { return seed_; }
  const std::string& nodeName() const override { return name_; }
  void log(LogLevel level, const std::string& message) override;
  std::string resolvePath(const std::string& path) const override;
  std::string runDirectory() const override;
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
    if (log_file_.is_open()) log_file_ << line << "\n" << std::flush;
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
  void count(const std::string& node, const std::string& counter, double inc) { result_.counters[node][counter] += inc; }
  std::shared_ptr<Plugin> createComponent(const std::string& owner, const std::string& plugin_name, Role role,
                                          const std::string& params_yaml);
  std::uint64_t seedFor(const std::string& name) const { return splitmix64(spec_.seed ^ fnv1a(name)); }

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
  void record(std::size_t node, std::size_t port, const Message& msg);
  void openOutputs();
  void closeOutputs(const std::string& status);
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
  std::size_t odometry_node_ = SIZE_MAX;
  std::map<StampNs, StampedPose> slam_by_stamp_;
  StampNs first_stamp_ = 0, last_stamp_ = 0;
  bool have_stamp_ = false;
  std::ofstream log_file_, odom_file_, gt_file_;
  bool show_progress_ = false, progress_shown_ = false;
  Clock::time_point start_, last_progress_;
};

void RunContext::log(LogLevel level, const std::string& message) { runner_.log(name_, level, message); }
std::string RunContext::resolvePath(const std::string& path) const { return runner_.resolvePath(path); }
std::string RunContext::runDirectory() const { return runner_.runDir(); }
std::shared_ptr<Plugin> RunContext::createPlugin(const std::string& plugin_name, Role expected_role,
                                                 const std::string& params_yaml) {
  return runner_.createComponent(name_, plugin_name, expected_role, params_yaml);
}
void RunContext::count(const std::string& counter, double increment) { runner_.count(name_, counter, increment); }

std::shared_ptr<Plugin> Runner::createComponent(const std::string& owner, const std::string& plugin_name, Role role,
                                                const std::string& params_yaml) {
  const std::string ctx = "node '" + owner + "': component '" + plugin_name + "'";
  const PluginDescriptor& d = registry_.find(plugin_name);
  if (d.role != role)
    throw ConfigError(ctx + ": expected a plugin of role '" + toString(role) + "', but it is a '" + toString(d.role) + "'");
  ConfigNode params;
  if (!params_yaml.empty()) params = parseYaml(params_yaml, ctx + " parameters");
  std::vector<std::string> problems;
  Params validated = validateParams(&params, d.schema, ctx, problems, registry_);
  if (!problems.empty()) throw ConfigError(problems);
  auto instance = registry_.create(plugin_name);
  const std::string name = owner + "/" + plugin_name + "#" + std::to_string(component_contexts_.size());
  component_contexts_.push_back(std::make_unique<RunContext>(*this, name, seedFor(name)));
  instance->configure(validated, *component_contexts_.back());
  return instance;
}

template <typename F>
void Runner::timed(std::size_t node, const char* phase, const Message* msg, F&& fn) {
  const auto t0 = Clock::now();
  stack_.push_back({node, 0.0});
  try {
    fn();
  } catch (const RunError&) {
    stack_.pop_back();
    throw;
  } catch (const std::exception& e) {
    stack_.pop_back();
    const PipelineNode& pn = spec_.nodes[node];
    std::string what = "node '" + pn.name + "' (plugin " + pn.plugin + " " + pn.descriptor->version + ") failed " + phase;
    if (msg) what += std::string(" a ") + toString(msg->kind()) + " message at t=" + formatStamp(msg->stamp_ns);
    throw RunError(what + ": " + e.what(), pn.name);
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  const double self = elapsed - stack_.back().nested_s;
  stack_.pop_back();
  auto& t = result_.timing[spec_.nodes[node].name];
  t.total_ms += self * 1e3;
  ++t.calls;
  if (!stack_.empty()) stack_.back().nested_s += elapsed;
}

void Runner::dispatch(std::size_t node, std::size_t port, Message msg) {
  const PipelineNode& pn = spec_.nodes[node];
  if (port >= pn.outputs.size())
    throw RunError("node '" + pn.name + "' (plugin " + pn.plugin + ") emitted on output " + std::to_string(port) +
                       " but declares only " + std::to_string(pn.outputs.size()) + " outputs",
                   pn.name);
  if (msg.kind() != pn.outputs[port].kind)
    throw RunError("node '" + pn.name + "' (plugin " + pn.plugin + ") emitted a " + toString(msg.kind()) +
                       " message on output '" + pn.outputs[port].name + "', which is declared as " +
                       toString(pn.outputs[port].kind),
                   pn.name);
  ++result_.messages;
  record(node, port, msg);
  for (const auto& [consumer, input] : subscribers_[node][port])
    timed(consumer, "while processing", &msg, [&] { spec_.nodes[consumer].node->process(input, msg, emitters_[consumer]); });
}

void Runner::record(std::size_t node, std::size_t port, const Message& msg) {
  const PipelineNode& pn = spec_.nodes[node];
  const Role role = pn.descriptor->role;
  switch (msg.kind()) {
    case DataKind::RadarCloud:
    case DataKind::PolarScan:
      if (role == Role::Source) ++result_.scans;
      break;
    case DataKind::GroundTruth:
      if (role == Role::Source) {
        const auto* gt = msg.get<GroundTruthPose>();
        result_.ground_truth.push_back(*gt);
        if (gt_file_.is_open()) gt_file_ << eval::formatTumLine(*gt) << "\n" << std::flush;
      }
      break;
    case DataKind::Pose: {
      const auto* p = msg.get<PoseEstimate>();
      StampedPose sp{p->stamp_ns, p->T_world_base};
      if (role == Role::Odometry && node == odometry_node_) {
        result_.odometry.push_back(sp);
        if (odom_file_.is_open()) odom_file_ << eval::formatTumLine(sp) << "\n" << std::flush;
      } else if (role == Role::Optimizer) {
        slam_by_stamp_[sp.stamp_ns] = sp;
      }
      break;
    }
    case DataKind::Keyframe:
      if (node == odometry_node_) {
        Keyframe kf = *msg.get<Keyframe>();
        if (kf.cloud && !kf.cloud->empty()) {
          // Every n-th point, at most ~400: enough to measure scan overlap, small to keep.
          auto& pts = result_.keyframe_points[kf.id];
          const std::size_t step = std::max<std::size_t>(1, kf.cloud->size() / 400);
          for (std::size_t i = 0; i < kf.cloud->size(); i += step) pts.push_back(kf.cloud->xyz_m[i].cast<double>());
        }
        kf.cloud.reset();  // metadata only: the run keeps no clouds alive
        kf.surface_points.clear();
        result_.keyframes.push_back(std::move(kf));
      }
      break;
    case DataKind::Loop:
      result_.loops.push_back(*msg.get<LoopConstraint>());
      break;
    case DataKind::LoopCandidate:
      result_.loop_candidates.emplace_back(pn.name, *msg.get<LoopCandidate>());
      break;
    default:
      break;
  }
  (void)port;
}

void Runner::openOutputs() {
  if (options_.out_dir.empty()) return;
  fs::create_directories(options_.out_dir);
  result_.run_dir = fs::weakly_canonical(options_.out_dir).string();
  const fs::path dir(result_.run_dir);
  {
    std::ofstream cfg((dir / "config.resolved.yaml").string());
    cfg << "# resolved configuration of this run (includes and --set overrides applied)\n"
        << "# source: " << spec_.config_path << "\n"
        << toYaml(spec_.resolved);
  }
  log_file_.open((dir / "log.txt").string());
  odom_file_.open((dir / "trajectory_odom.tum").string());
  odom_file_ << "# timestamp tx ty tz qx qy qz qw  (odometry, world <- base)\n";
  gt_file_.open((dir / "ground_truth.tum").string());
  gt_file_ << "# timestamp tx ty tz qx qy qz qw  (ground truth, world <- base)\n";
  for (auto* f : {&log_file_, &odom_file_, &gt_file_})
    if (!f->is_open()) throw std::runtime_error("cannot write into the run folder '" + result_.run_dir + "'");
}

void Runner::closeOutputs(const std::string& status) {
  result_.total_s = std::chrono::duration<double>(Clock::now() - start_).count();
  result_.data_duration_s = have_stamp_ ? nsToSeconds(last_stamp_ - first_stamp_) : 0.0;
  result_.slam.clear();
  for (const auto& [stamp, pose] : slam_by_stamp_) result_.slam.push_back(pose);
  try {
    result_.metrics = computeRunMetrics(result_);
    result_.metrics_json = metricsToJson(result_, spec_, status);
  } catch (const std::exception& e) {
    result_.metrics_json = "{\"status\": \"" + status + "\", \"metrics_error\": \"see log\"}\n";
    log("runtime", LogLevel::Error, std::string("computing metrics failed: ") + e.what());
  }
  if (result_.run_dir.empty()) return;
  const fs::path dir(result_.run_dir);
  if (!result_.slam.empty()) {
    std::ofstream slam((dir / "trajectory_slam.tum").string());
    slam << "# timestamp tx ty tz qx qy qz qw  (SLAM, optimised keyframes, world <- base)\n";
    for (const auto& p : result_.slam) slam << eval::formatTumLine(p) << "\n";
  }
  std::ofstream((dir / "metrics.json").string()) << result_.metrics_json;
  try {
    std::ofstream((dir / "loops.csv").string()) << loopsCsv(result_);
  } catch (const std::exception& e) {
    log("runtime", LogLevel::Error, std::string("writing loops.csv failed: ") + e.what());
  }
  for (auto* f : {&odom_file_, &gt_file_}) f->close();
  if (log_file_.is_open()) log_file_ << "[info] runtime: run " << status << "\n";
  log_file_.close();
}

bool Runner::refill(std::size_t s) {
  auto& cap = captures_[s];
  const std::size_t node = sources_[s];
  auto* src = static_cast<Source*>(spec_.nodes[node].node);
  bool more = true;
  // A well-behaved source emits one message per call; tolerate zero (skip) by asking again.
  while (cap.queue.empty() && more) timed(node, "while producing", nullptr, [&] { more = src->next(cap); });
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
    os << "[" << std::string(static_cast<std::size_t>(filled), '=') << std::string(static_cast<std::size_t>(width - filled), ' ')
       << "] " << std::fixed << std::setprecision(1) << frac * 100.0 << "% ";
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
    if (spec_.nodes[i].descriptor->role == Role::Odometry && odometry_node_ == SIZE_MAX) odometry_node_ = i;
  }
  for (const auto& e : spec_.edges) subscribers_[e.producer][e.output].emplace_back(e.consumer, e.input);

  std::string status = "failed";
  try {
    openOutputs();
    log("runtime", LogLevel::Debug, "pipeline '" + spec_.name + "' with " + std::to_string(n) + " nodes");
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
        throw RunError("source '" + src.name + "' (plugin " + src.plugin + ") emitted a message at t=" +
                           formatStamp(msg.stamp_ns) + " after one at t=" + formatStamp(last_source_stamp_[best]) +
                           "; sources must emit in non-decreasing stamp order",
                       src.name);
      last_source_stamp_[best] = msg.stamp_ns;
      if (!have_stamp_) first_stamp_ = msg.stamp_ns, have_stamp_ = true;
      last_stamp_ = std::max(last_stamp_, msg.stamp_ns);
      dispatch(sources_[best], port, std::move(msg));
      if (captures_[best].queue.empty()) live[best] = refill(best);
      updateProgress(false);
    }
    for (std::size_t i = 0; i < n; ++i) timed(i, "while finishing", nullptr, [&] { spec_.nodes[i].node->finish(emitters_[i]); });
    updateProgress(true);
    clearProgress();
    status = "ok";
    result_.ok = true;
  } catch (const RunError& e) {
    clearProgress();
    result_.error = e.what();
    result_.failed_node = e.node();
  } catch (const std::exception& e) {
    clearProgress();
    result_.error = e.what();
  }
  if (!result_.ok) log("runtime", LogLevel::Debug, "run failed: " + result_.error);
  closeOutputs(status);
  return std::move(result_);
}

}  // namespace

RunResult runPipeline(PipelineSpec& spec, PluginRegistry& registry, const RunOptions& options) {
  Runner runner(spec, registry, options);
  return runner.run();
}

}  // namespace rslam
