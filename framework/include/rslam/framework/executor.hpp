// The executor streams measurements through a validated pipeline: sources are merged by stamp,
// each message is delivered depth-first to its consumers in topological order (deterministic for
// a given config and seed), per-node time is measured exclusively of downstream work, and a run
// folder is written as the run goes (see docs/architecture.md, "A run").
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rslam/framework/pipeline.hpp"
#include "rslam/types.hpp"

namespace rslam {

struct RunOptions {
  std::string out_dir;  // run folder; empty = do not record
  // A run folder that holds anything is refused unless this is set, which empties it first
  // (only a folder that looks like a run folder; see prepareOutputFolder in run_folder.hpp).
  bool overwrite = false;
  bool quiet = false;        // no progress bar and no info lines on the terminal
  bool progress_bar = true;  // shown only when stderr is a terminal and not quiet
  // Folder of data the plugins derive and reuse across runs (Context::cacheDirectory(): source.sim's
  // simulated sequences, rslam/framework/cache.hpp); empty = no cache.
  std::string cache_dir;
  // Sees every message a node emits (node name, role) and every log line, in the run's thread,
  // after the run folder has them: `rslam run --serve` streams them to viewers. Must not throw.
  std::function<void(const std::string& node, Role role, const Message& msg)> on_message;
  std::function<void(const std::string& line)> on_log_line;
};

struct NodeTiming {
  double total_ms = 0.0;
  std::uint64_t calls = 0;
};

// Accuracy of one trajectory against the run's ground truth (empty optionals: not computable,
// `note` says why).
struct TrajectoryMetrics {
  std::size_t poses = 0;
  std::size_t matched = 0;  // poses associated with ground truth
  std::string alignment = "se3";
  std::optional<double> ate_m;
  std::optional<double> t_rel_pct;
  std::optional<double> r_rel_deg_per_100m;
  std::string note;
};

struct RunMetrics {
  TrajectoryMetrics odometry, slam;
  std::size_t loop_candidates = 0;
  std::size_t loops_accepted = 0;
  std::optional<std::size_t> loops_true_positive, loops_false_positive;
  std::optional<double> loop_precision, loop_recall;
  std::optional<std::size_t> loop_opportunities;  // query keyframes with a true loop available
  // Outcome classes of all candidates (needs ground truth): dangerous = false & accepted, ...
  std::optional<std::size_t> dangerous_failures, safe_failures_false_rejected, safe_failures_true_rejected, successes;
  // The same candidates judged by the overlap rule (Gupta et al. 2024) instead of distance.
  std::optional<std::size_t> overlap_true_positive, overlap_false_positive, overlap_dangerous_failures;
  std::optional<double> overlap_precision;
  // Moved edges: accepted records replaced, loops that moved, and the dangerous failures (distance /
  // overlap rule) had every loop stayed where it was first accepted.
  std::size_t moved_records = 0, moved_loops = 0;
  std::optional<std::size_t> dangerous_as_first_accepted, overlap_dangerous_as_first_accepted;
  std::optional<double> distance_m;
  std::optional<double> realtime_factor;
};

// What a run leaves in memory; the same numbers are written to the run folder.
struct RunResult {
  bool ok = false;
  std::string error;  // the failure, naming node and plugin, when !ok
  std::string failed_node;
  std::string run_dir;               // empty when the folder was refused or could not be created
  bool output_folder_error = false;  // the run did not start: `error` says why the folder cannot be used
  // SIGINT/SIGTERM/SIGHUP stopped the run early (status "interrupted"); 0 otherwise.
  int signal = 0;
  std::string signal_name;
  std::vector<std::string> write_errors;  // files that could not be written, each named with the reason
  bool metrics_written = false;           // metrics.json is on disk and complete
  double total_s = 0.0;
  double data_duration_s = 0.0;
  std::uint64_t scans = 0;
  std::uint64_t messages = 0;
  std::map<std::string, NodeTiming> timing;                       // by node name
  std::map<std::string, std::map<std::string, double>> counters;  // by node name
  std::vector<StampedPose> odometry;                              // poses from the (first) odometry node
  std::vector<StampedPose> slam;          // poses from the optimizer node (last emission per stamp)
  std::vector<StampedPose> ground_truth;  // from sources
  std::vector<Keyframe> keyframes;        // metadata only (no clouds), from the odometry node
  // A subsample (every n-th point, at most ~400) of each odometry keyframe's cloud (base frame):
  // the overlap loop-truth rule's query points, keyframe_clouds.bin and drawings.
  std::map<std::int64_t, std::vector<Eigen::Vector3d>> keyframe_points;
  // Each odometry keyframe's whole cloud (base frame; shared with the nodes that hold it): what the
  // overlap rule's query points must lie near. A thinned match cloud is not the same test — at
  // a 13th of a mine keyframe's 5 000 points a facing pair placed right to 0.2 m shared 26 % of its
  // view instead of 72 %. A keyframe without an entry here falls back on keyframe_points.
  std::map<std::int64_t, std::shared_ptr<const RadarCloud>> keyframe_clouds;
  std::vector<LoopConstraint> loops;                                   // accepted constraints
  std::vector<std::pair<std::string, LoopCandidate>> loop_candidates;  // (node, candidate), all judged
  // Accepted records a moved edge replaced (LoopCandidate::replaces_candidate_id), in the order
  // they were replaced; loop_candidates holds where each loop ended (loop_revisions.csv).
  std::vector<std::pair<std::string, LoopCandidate>> moved_loop_candidates;
  RunMetrics metrics;
  std::string metrics_json;  // the text of metrics.json
};

RunResult runPipeline(PipelineSpec& spec, PluginRegistry& registry, const RunOptions& options);

}  // namespace rslam
