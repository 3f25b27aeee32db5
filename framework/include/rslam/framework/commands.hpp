// The subcommands of the rslam CLI as functions, so tests can call them in-process and check
// their output and exit codes (0 ok, 1 run failed, 2 bad input or unusable output folder,
// 128 + signal when SIGINT/SIGTERM/SIGHUP stopped a run).
#pragma once
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "rslam/version.hpp"

namespace rslam {

struct RunArgs {
  std::string config;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  // Draw trajectory.png/.pdf (share/rslam/plot_run.py, matplotlib) and write report.html (report_run.py).
  bool plot = true;
  bool overwrite = false;  // empty an existing run folder first (refused unless it looks like one)
  // Reuse what plugins derived in earlier runs (simulated sequences) from this folder and store
  // theirs there; empty = no cache (rslam/framework/cache.hpp).
  std::string cache_dir;
  // "mcap": write RUN/run.mcap (Foxglove channels, rslam/framework/export.hpp) when the run ends,
  // also after a failure or a signal; "" = none.
  std::string record;
  // >= 0: stream the run to viewers over the Foxglove WebSocket protocol on this port (0: a free
  // one, printed), on serve_host; with serve_wait_s > 0 wait that long for a viewer first.
  int serve_port = -1;
  std::string serve_host = "127.0.0.1";
  double serve_wait_s = 0.0;
};

struct EvalArgs {
  std::string gt_path, est_path;
  std::string gt_format = "auto", est_format = "auto";
  std::string alignment = "se3";
  double max_dt_s = 0.01;
  bool se2_drift = false;
  bool json = false;
};

struct BenchArgs {
  std::string suite;
  std::string out_dir;
  // Local executor: jobs run at once (0 = 1). Slurm: the job array's throttle (%N; 0 = none).
  int jobs = 0;
  bool quiet = false;
  bool plot = true;                // draw the suite's figures (share/rslam/plot_suite.py) into out_dir/figures
  std::string executor = "local";  // local | slurm
  bool no_wait = false;            // slurm: submit and return; `rslam bench collect OUT` later
  bool retry_failed = false;       // run jobs again whose earlier attempt failed (default: skipped)
  std::string emit_jobs;           // write one command line per pending job to this file and stop
  // Slurm resources per task; empty / 0 = the suite file's `slurm:` block, else Slurm's defaults.
  std::string slurm_partition, slurm_time_limit;
  int slurm_cpus_per_task = 0, slurm_mem_per_task_mb = 0;
  double poll_s = 5.0;    // slurm: seconds between squeue polls
  std::string cache_dir;  // passed to every job's `rslam run --cache-dir` (empty: no cache)
  // The pipeline the others are paired with on seeds (empty: the suite's `baseline:`, else its
  // first pipeline); also for `bench collect`.
  std::string baseline;
};

// Runs share/rslam/<script_name> (beside the binary's ../share/rslam) with /usr/bin/python3 on
// dir, appending its output to log_path; false when the script, python or matplotlib is missing.
bool runPlotScript(const std::string& script_name, const std::string& dir, const std::string& log_path);

struct SimArgs {
  std::string world;
  std::string out_dir;
  std::int64_t seed = 1;
  std::vector<std::string> overrides;  // simulator parameters: key=value
  // Also simulate the spinning radar and write it as an Oxford Radar RobotCar folder
  // (out_dir/oxford: radar/*.png, radar.timestamps, gt/radar_odometry.csv).
  bool spinning = false;
  bool quiet = false;
  bool overwrite = false;  // empty an existing sim folder (one holding sim.yaml) first
  // The bag's container: "bag" (ROS1, sink.rosbag_writer), "mcap" (one MCAP file) or "db3" (a
  // rosbag2 SQLite3 folder), both through sink.ros2bag_writer.
  std::string format = "bag";
};
int commandSim(const SimArgs& args, std::ostream& out, std::ostream& err);

struct TrainArgs {
  std::string kind;  // alignment | loops
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  std::vector<std::string> features;
  // alignment: several classifiers at once, (name, features); --out and --evaluate are folders.
  std::vector<std::pair<std::string, std::vector<std::string>>> feature_sets;
  std::vector<std::string> quality = {"quality.cfear", "quality.coral"};
  std::string classifier = "classifier.logistic_regression";
  std::string evaluate_model;  // alignment: score this model instead of training
  std::string samples_csv;
  std::string run_dir;
  std::string node;  // loops: the loop node to train (default: the first loop node)
  // loops: one collection run per seed (the source node's `seed` set to each), candidates pooled;
  // empty = one run with the config's seed.
  std::vector<std::uint64_t> seeds;
  // loops: how a candidate is labelled true. "distance": the TBV rule (ground-truth distance
  // < 6 m). "across_axis": where the registration reported a translation axis unobservable (a
  // tunnel's), the distance across that axis only — along it the loop takes a prior and the
  // verifier is not asked where the two keyframes are (the TBV rule otherwise).
  std::string label = "distance";
  bool quiet = false;
  std::string cache_dir;  // as RunArgs::cache_dir, for every data run
};

int commandTrain(const TrainArgs& args, std::ostream& out, std::ostream& err);
int commandBench(const BenchArgs& args, std::ostream& out, std::ostream& err);
// `rslam bench collect OUT`: the tables of a suite run by Slurm (--no-wait) or by --emit-jobs
// (3 while Slurm tasks are still queued or running).
int commandBenchCollect(const std::string& out_dir, bool quiet, bool plot, std::ostream& out, std::ostream& err,
                        const std::string& baseline = "");
// `rslam bench task OUT INDEX`: runs job INDEX of OUT/plan.json into its folder (job.log, and
// task.json recording how it ended); what every executor runs for a job.
int commandBenchTask(const std::string& out_dir, std::size_t index, std::ostream& err);
int commandRun(const RunArgs& args, std::ostream& out, std::ostream& err);
int commandValidate(const RunArgs& args, bool print_resolved, std::ostream& out, std::ostream& err);
int commandPluginsList(const std::vector<std::string>& extra_paths, std::ostream& out, std::ostream& err);
int commandPluginsDescribe(const std::string& name, const std::vector<std::string>& extra_paths, std::ostream& out,
                           std::ostream& err);
int commandPluginsReference(const std::string& out_path, const std::vector<std::string>& extra_paths, std::ostream& out,
                            std::ostream& err);
int commandEval(const EvalArgs& args, std::ostream& out, std::ostream& err);

}  // namespace rslam
