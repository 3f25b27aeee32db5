// Internals of `rslam bench` shared by its executors (bench.cpp: planning, the local executor,
// tables; bench_slurm.cpp: the Slurm executor). A suite is pipelines × sequences × seeds; every
// job is one `rslam run` in its own folder, executed by `rslam bench task OUT INDEX` — the same
// command whether the local executor forks it, a Slurm array task runs it, or GNU parallel runs
// the lines of `--emit-jobs` — which records how the run ended in the job folder (task.json).
#pragma once
#include <cstdint>
#include <iosfwd>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rslam::bench {

struct SlurmSettings {
  std::string partition;   // empty: the cluster's default partition
  std::string time_limit;  // sbatch --time (e.g. "02:00:00"); empty: the partition's limit
  int cpus_per_task = 1;
  int mem_per_task_mb = 0;  // 0: sbatch's default
};

struct Job {
  std::size_t index = 0;
  std::string pipeline, sequence;
  std::optional<std::int64_t> seed;
  std::string dir;
  std::vector<std::string> argv;  // the `rslam run` command line
  // pending (never run or interrupted), cached (finished ok earlier), failed_earlier (a finished
  // attempt failed and --retry-failed was not given), ok, failed.
  std::string status = "pending";
  std::string failure;  // what is known of a failure (exit code, signal, Slurm state, logs)
  double wall_s = 0.0;
};

// The plan of a suite in its output folder (plan.json): enough for `bench task` and `bench collect`
// to work without the suite file.
struct Plan {
  std::string suite_path, suite_name, out_dir;
  bool has_seeds = false;
  std::vector<Job> jobs;
  SlurmSettings slurm;
  // The pipeline every other one is paired with on seeds in summary.md / pipelines.csv (the suite's
  // `baseline:`, or --baseline); empty = the suite's first pipeline.
  std::string baseline;
};

void writePlan(const Plan& plan);
Plan readPlan(const std::string& out_dir);  // throws std::runtime_error naming the file

// A job folder's state from its files: "ok" (metrics.json status ok), "failed" (a task record with
// a failure, or a run that recorded status failed or crashed), "pending" (nothing finished, or a
// run stopped by a signal: status interrupted).
std::string jobState(const std::string& dir, std::string* failure = nullptr);

// Writes dir/task.json: how the attempt ended.
void writeTaskRecord(const std::string& dir, int exit_code, int signal, double wall_s, const std::string& executor);

// Command line of `rslam bench task` for job `index` (quoted for a POSIX shell).
std::string taskCommand(const std::string& self, const std::string& out_dir, std::size_t index);
std::string shellQuote(const std::string& s);

// The Slurm executor: submits the pending jobs as one job array; waits (a progress line on `out`)
// unless no_wait. Returns false when submission failed (message on err). Finished states are read
// by collectSlurm.
// More than 1000 pending jobs go out as several arrays (Slurm's default MaxArraySize);
// `first_submission` is the index of this call's first entry in OUT/slurm/submissions.json.
bool submitSlurm(Plan& plan, const std::string& self, int throttle, std::size_t& first_submission, std::ostream& out,
                 std::ostream& err);
// Waits until no task of the submissions from `first_submission` on is queued or running; false
// when squeue kept failing (the jobs may still run: `rslam bench collect OUT` later).
bool waitSlurm(const Plan& plan, std::size_t first_submission, double poll_s, bool quiet, std::ostream& out,
               std::ostream& err);
// Adds what Slurm knows of each failed job (its state, its log) to Job::failure.
void describeSlurmFailures(Plan& plan);
// True when a submission of this plan still has queued or running tasks (submitting again would
// run the same job twice).
bool slurmStillRunning(const Plan& plan, std::string* array_ids);

}  // namespace rslam::bench
