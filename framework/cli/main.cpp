// The rslam command line. Exit codes: 0 success, 1 the run failed (a node, or a file that could not
// be written), 2 bad input (config, usage, an output folder that cannot be used), 130/143/129 a run
// stopped by SIGINT/SIGTERM/SIGHUP (its run folder is complete, metrics.json status "interrupted").
#include <CLI/CLI.hpp>

#include <boost/filesystem.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "rslam/framework/cache.hpp"
#include "rslam/framework/commands.hpp"
#include "rslam/framework/export.hpp"
#include "rslam/framework/inspect.hpp"

namespace {

// Every subcommand and the variables its options write into; they must stay put once bound.
struct Commands {
  CLI::App* run = nullptr;
  rslam::RunArgs run_args;
  bool no_plot = false;

  CLI::App* validate = nullptr;
  rslam::RunArgs validate_args;
  bool print_resolved = false;

  std::vector<std::string> plugin_paths;
  CLI::App* list = nullptr;
  CLI::App* describe = nullptr;
  std::string describe_name;
  CLI::App* reference = nullptr;
  std::string reference_out;

  CLI::App* eval = nullptr;
  rslam::EvalArgs eval_args;

  CLI::App* bench = nullptr;
  rslam::BenchArgs bench_args;
  bool bench_no_plot = false;
  bool bench_no_cache = false;
  CLI::App* bench_collect = nullptr;
  CLI::App* bench_task = nullptr;
  std::string bench_collect_out;
  std::size_t bench_task_index = 0;

  CLI::App* sim = nullptr;
  rslam::SimArgs sim_args;

  CLI::App* train = nullptr;
  rslam::TrainArgs train_args;
  std::vector<std::string> feature_sets;

  CLI::App* cache_list = nullptr;
  CLI::App* cache_clear = nullptr;
  CLI::App* cache_prune = nullptr;
  rslam::CacheArgs cache_args;

  CLI::App* inspect = nullptr;
  rslam::InspectArgs inspect_args;

  CLI::App* export_run = nullptr;
  rslam::ExportArgs export_args;
};

// The sequence cache is off for `rslam run` unless asked for (a single run gains nothing and
// should not fill the home folder by surprise): --cache-dir DIR, or RSLAM_CACHE_DIR when set.
void addCacheDirOption(CLI::App* command, std::string& dir) {
  command
      ->add_option("--cache-dir", dir,
                   "Replay simulated sequences from DIR and store new ones there (default: $RSLAM_CACHE_DIR; "
                   "unset: no cache)")
      ->envname("RSLAM_CACHE_DIR");
}

void addRunCommands(CLI::App& app, Commands& c) {
  c.run = app.add_subcommand("run", "Run a pipeline and write a run folder");
  c.run->add_option("config", c.run_args.config, "Pipeline YAML file")->required();
  c.run->add_option("--out", c.run_args.out_dir, "Run folder (default: runs/<pipeline>-<date>-<time>)");
  c.run->add_option("--set", c.run_args.overrides, "Override a config value: path=value (repeatable)");
  c.run->add_flag("--overwrite", c.run_args.overwrite,
                  "Delete the contents of an existing run folder first (only one holding metrics.json or "
                  "config.resolved.yaml); without it a non-empty --out is refused");
  c.run->add_flag("--quiet", c.run_args.quiet, "No progress bar or info lines");
  c.run->add_flag("--no-plot", c.no_plot, "Do not draw the trajectory figure nor write report.html");
  c.run
      ->add_option("--record", c.run_args.record,
                   "mcap: also write RUN/run.mcap (Foxglove channels: clouds, paths, loops, log; docs/viewing.md) "
                   "when the run ends, however it ends")
      ->check(CLI::IsMember({"mcap"}));
  c.run
      ->add_option("--serve", c.run_args.serve_port,
                   "Stream the run live to Foxglove / Lichtblick over the Foxglove WebSocket protocol on PORT "
                   "(0: a free port, printed); the channels of docs/viewing.md")
      ->check(CLI::Range(0, 65535));
  c.run->add_option("--serve-host", c.run_args.serve_host,
                    "Address --serve listens on (default 127.0.0.1: this machine only; 0.0.0.0: every interface)");
  c.run->add_option("--serve-wait", c.run_args.serve_wait_s,
                    "With --serve: wait up to SECONDS for a viewer to subscribe before the run starts");
  addCacheDirOption(c.run, c.run_args.cache_dir);

  c.validate = app.add_subcommand("validate", "Check a pipeline without running it");
  c.validate->add_option("config", c.validate_args.config, "Pipeline YAML file")->required();
  c.validate->add_option("--set", c.validate_args.overrides, "Override a config value: path=value (repeatable)");
  c.validate->add_flag("--print", c.print_resolved, "Print the resolved configuration");
}

void addPluginsCommand(CLI::App& app, Commands& c) {
  auto* plugins = app.add_subcommand("plugins", "List and describe plugins");
  plugins->require_subcommand(1);
  plugins->add_option("--plugin-path", c.plugin_paths, "Extra folder to search (repeatable)");
  c.list = plugins->add_subcommand("list", "Name, role, version and library of every plugin found");
  c.describe = plugins->add_subcommand("describe", "A plugin's ports and full parameter schema");
  c.describe->add_option("name", c.describe_name, "Plugin name")->required();
  c.reference = plugins->add_subcommand("reference", "Write the Markdown config reference of all plugins");
  c.reference->add_option("--out", c.reference_out, "Output file (default: standard output)");
}

void addEvalAndBenchCommands(CLI::App& app, Commands& c) {
  rslam::EvalArgs& e = c.eval_args;
  c.eval = app.add_subcommand("eval", "Compare an estimated trajectory with ground truth (ATE, KITTI drift)");
  c.eval->add_option("--gt", e.gt_path, "Ground truth (TUM, KITTI or dataset CSV)")->required();
  c.eval->add_option("--est", e.est_path, "Estimate (TUM, KITTI or dataset CSV)")->required();
  c.eval->add_option("--gt-format", e.gt_format, "auto|tum|kitti|csv");
  c.eval->add_option("--est-format", e.est_format, "auto|tum|kitti|csv");
  c.eval->add_option("--align", e.alignment, "ATE alignment: se3|se2|sim3|none (default se3)");
  c.eval->add_option("--max-dt", e.max_dt_s, "Association tolerance in seconds (default 0.01)");
  c.eval->add_flag("--se2-drift", e.se2_drift, "KITTI drift in SE(2) (spinning radar benchmarks)");
  c.eval->add_flag("--json", e.json, "Print JSON");

  c.bench = app.add_subcommand("bench", "Run a suite of pipelines × sequences × seeds and tabulate the results");
  // Not required() here: `bench collect` / `bench task` take no suite (checked in runCommand).
  c.bench->add_option("suite", c.bench_args.suite, "Suite YAML file");
  c.bench->add_option("--out", c.bench_args.out_dir, "Output folder (default: runs/bench-<suite name>)");
  c.bench->add_option(
      "-j,--jobs", c.bench_args.jobs,
      "Local: jobs run at once (default 1). Slurm: at most this many tasks at once (default: no limit)");
  c.bench->add_flag("--quiet", c.bench_args.quiet, "Only errors");
  c.bench->add_flag("--no-plot", c.bench_no_plot, "Do not draw the suite figures (out/figures)");
  c.bench->add_option("--executor", c.bench_args.executor, "local (default) | slurm: one sbatch job array per suite");
  c.bench->add_flag("--no-wait", c.bench_args.no_wait,
                    "Slurm: submit and return; `rslam bench collect OUT` writes the tables later");
  c.bench->add_flag("--retry-failed", c.bench_args.retry_failed,
                    "Run jobs again whose earlier attempt failed (default: finished and failed jobs are skipped)");
  c.bench->add_option("--emit-jobs", c.bench_args.emit_jobs,
                      "Write one shell command per pending job to FILE (GNU parallel, Snakemake) and stop");
  c.bench->add_option("--partition", c.bench_args.slurm_partition,
                      "Slurm partition (default: the suite's slurm.partition)");
  c.bench->add_option("--time-limit", c.bench_args.slurm_time_limit, "Slurm time limit per task, e.g. 02:00:00");
  c.bench->add_option("--cpus-per-task", c.bench_args.slurm_cpus_per_task, "Slurm CPUs per task (default 1)");
  c.bench->add_option("--mem-per-task-mb", c.bench_args.slurm_mem_per_task_mb, "Slurm memory per task in MB");
  c.bench->add_option("--poll-s", c.bench_args.poll_s, "Slurm: seconds between squeue polls (default 5)");
  c.bench
      ->add_option("--cache-dir", c.bench_args.cache_dir,
                   "Simulated sequences are generated once per (world, seed, parameters, simulator build) and "
                   "replayed from here by every job (default: $RSLAM_CACHE_DIR, else $XDG_CACHE_HOME/rslam, else "
                   "~/.cache/rslam)")
      ->envname("RSLAM_CACHE_DIR");
  c.bench->add_flag("--no-cache", c.bench_no_cache, "Every job simulates its own sequence (no cache)");
  c.bench->add_option("--baseline", c.bench_args.baseline,
                      "The pipeline every other one is paired with on seeds in summary.md and pipelines.csv "
                      "(default: the suite's `baseline:`, else its first pipeline)");
  c.bench_collect =
      c.bench->add_subcommand("collect", "Tables of a suite whose jobs ran elsewhere (Slurm --no-wait, --emit-jobs)");
  c.bench_collect->add_option("out", c.bench_collect_out, "The suite's output folder")->required();
  c.bench_collect->add_flag("--quiet", c.bench_args.quiet, "Only errors");
  c.bench_collect->add_flag("--no-plot", c.bench_no_plot, "Do not draw the suite figures");
  c.bench_collect->add_option("--baseline", c.bench_args.baseline,
                              "Pair every other pipeline with this one in these tables (default: the plan's)");
  c.bench_task = c.bench->add_subcommand("task", "Run one job of a planned suite (what every executor runs)");
  c.bench_task->add_option("out", c.bench_collect_out, "The suite's output folder (holding plan.json)")->required();
  c.bench_task->add_option("index", c.bench_task_index, "Job index in plan.json")->required();
}

void addSimCommand(CLI::App& app, Commands& c) {
  rslam::SimArgs& a = c.sim_args;
  c.sim = app.add_subcommand(
      "sim", "Write a simulated sequence as a ROS1 or ROS 2 bag (Mine-and-Forest layout) + ground truth");
  c.sim->add_option("world", a.world, "forest | mine | small | indoor")
      ->required()
      ->check(CLI::IsMember({"forest", "mine", "small", "indoor"}));
  c.sim->add_option("--out", a.out_dir, "Output folder")->required();
  // Checked here, not by the generated sim.yaml, so that the error names what the user typed.
  c.sim->add_option("--seed", a.seed, "Simulator seed (default 1; -1: derived from the run seed)")
      ->check(CLI::Range(std::int64_t{-1}, std::numeric_limits<std::int64_t>::max()));
  c.sim->add_option("--set", a.overrides, "Simulator parameter: key=value (see rslam plugins describe source.sim)");
  c.sim->add_flag(
      "--spinning", a.spinning,
      "Also simulate the spinning radar and write OUT/oxford (Oxford Radar RobotCar polar PNGs + ground truth)");
  c.sim
      ->add_option("--format", a.format,
                   "Container of the bag: bag (ROS1, default), mcap (ROS 2 MCAP file, zstd chunks) or db3 "
                   "(rosbag2 SQLite3 folder); the same sequence in each gives the same odometry")
      ->check(CLI::IsMember({"bag", "mcap", "db3"}));
  c.sim->add_flag("--overwrite", a.overwrite,
                  "Delete the contents of an existing sim folder first (only one holding sim.yaml); without it a "
                  "non-empty --out is refused");
  c.sim->add_flag("--quiet", a.quiet, "No progress bar");
}

void addTrainCommand(CLI::App& app, Commands& c) {
  rslam::TrainArgs& a = c.train_args;
  c.train = app.add_subcommand("train", "Train the alignment classifier or the loop verifier from a run");
  c.train->add_option("kind", a.kind, "alignment | loops")->required()->check(CLI::IsMember({"alignment", "loops"}));
  c.train->add_option("config", a.config, "Pipeline YAML (alignment: with odometry; loops: with a loop node)")
      ->required();
  c.train->add_option("--out", a.out, "Model file to write (with --evaluate: the JSON report)")->required();
  c.train->add_option("--set", a.overrides,
                      "Override a config value: path=value (repeatable); alignment: nodes.train_alignment.params.* "
                      "set the train.alignment sink the command appends (e.g. min_pair_distance_m)");
  c.train
      ->add_option("--features", a.features,
                   "Feature names (alignment default: C_f C_o C_a; loops default: d_odom d_sc d_align)")
      ->delimiter(',');
  c.train->add_option("--feature-set", c.feature_sets,
                      "alignment: NAME=f1,f2,... (repeatable): one classifier per set; --out/--evaluate are folders");
  c.train->add_option("--quality", a.quality, "alignment: quality plugins to compute")->delimiter(',');
  c.train->add_option("--classifier", a.classifier, "Classifier plugin");
  c.train->add_option("--evaluate", a.evaluate_model, "alignment: score this trained model instead of training");
  c.train->add_option("--samples", a.samples_csv, "alignment: also write the samples as CSV");
  c.train->add_option("--run-dir", a.run_dir, "Run folder of the data run (default beside --out)");
  c.train->add_option("--node", a.node, "loops: the loop node whose verifier is trained (default: the first)");
  c.train
      ->add_option("--seeds", a.seeds,
                   "loops: collect on each of these seeds (the source node's seed) and train on all candidates, "
                   "e.g. --seeds 101,102,103; run folders <run-dir>/seed-<S>")
      ->delimiter(',');
  c.train
      ->add_option("--label", a.label,
                   "loops: distance (default; true within 6 m of ground truth, the TBV rule) or across_axis (where "
                   "the registration reported a translation axis unobservable, the distance across it only)")
      ->check(CLI::IsMember({"distance", "across_axis"}));
  c.train->add_flag("--quiet", a.quiet, "No progress bar");
  addCacheDirOption(c.train, a.cache_dir);
}

void addCacheCommand(CLI::App& app, Commands& c) {
  auto* cache = app.add_subcommand("cache", "List or clear the cache of simulated sequences");
  cache->require_subcommand(1);
  c.cache_list = cache->add_subcommand("list", "Every cached sequence (key, world, seed, size, created) and the total");
  c.cache_clear = cache->add_subcommand("clear", "Remove every cached sequence and stale temporary folders");
  c.cache_prune = cache->add_subcommand(
      "prune", "Remove stale temporary folders, then the least recently used sequences until the cache fits a size");
  c.cache_prune->add_option("--max-size-gb", c.cache_args.max_size_gb,
                            "Size to prune to (default: $RSLAM_CACHE_MAX_GB, else 50; every bench and every run with "
                            "a cache prunes to it afterwards)");
  for (auto* sub : {c.cache_list, c.cache_clear, c.cache_prune})
    sub->add_option("--cache-dir", c.cache_args.cache_dir,
                    "Cache folder (default: $RSLAM_CACHE_DIR, else $XDG_CACHE_HOME/rslam, else ~/.cache/rslam)");
}

void addInspectCommand(CLI::App& app, Commands& c) {
  rslam::InspectArgs& a = c.inspect_args;
  c.inspect = app.add_subcommand(
      "inspect",
      "What a recording holds (ROS1 bag; ROS 2 bag: MCAP, rosbag2 folder, .db3; polar PNG folder: Oxford, "
      "Boreas, MulRan): topics, rates, stamps, fields, a "
      "Doppler sanity fit, and a suggested source node");
  c.inspect->add_option("path", a.path, "Bag file or dataset folder")->required();
  c.inspect->add_flag("--json", a.json, "Print the report as JSON");
  c.inspect->add_option("--max-scans", a.max_scans,
                        "Decode at most this many scans per radar topic for fields, points and the Doppler fit "
                        "(counts, rates and stamps cover everything; default 0: all)");
  c.inspect->add_option("--plugin-path", a.plugin_paths, "Extra plugin folder to search for inspectors (repeatable)");
}

void addExportCommand(CLI::App& app, Commands& c) {
  rslam::ExportArgs& a = c.export_args;
  c.export_run = app.add_subcommand(
      "export", "Write a run folder for a viewer: --mcap (Foxglove, Lichtblick, Rerun; docs/viewing.md)");
  c.export_run->add_option("run", a.run_dir, "Run folder")->required();
  c.export_run->add_flag("--mcap", a.mcap, "As one MCAP file of Foxglove channels (JSON encoding)")->required();
  c.export_run->add_option("--out", a.out, "Output file (default: RUN/run.mcap)");
  c.export_run->add_flag("--quiet", a.quiet, "Only errors");
}

int runTrain(Commands& c) {
  rslam::TrainArgs& a = c.train_args;
  if (a.features.empty())
    a.features = a.kind == "loops" ? std::vector<std::string>{"d_odom", "d_sc", "d_align"}
                                   : std::vector<std::string>{"C_f", "C_o", "C_a"};
  for (const auto& fsdef : c.feature_sets) {
    const auto eq = fsdef.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "rslam: --feature-set expects NAME=f1,f2,..., got '" << fsdef << "'\n";
      return 2;
    }
    std::vector<std::string> names;
    std::stringstream ss(fsdef.substr(eq + 1));
    for (std::string f; std::getline(ss, f, ',');)
      if (!f.empty()) names.push_back(f);
    a.feature_sets.emplace_back(fsdef.substr(0, eq), names);
  }
  return rslam::commandTrain(a, std::cout, std::cerr);
}

int runCommand(Commands& c) {
  if (*c.run) {
    c.run_args.plot = !c.no_plot;
    const int rc = rslam::commandRun(c.run_args, std::cout, std::cerr);
    // The cache is bounded (rslam/framework/cache.hpp): every run that used one prunes it after.
    std::ostringstream quiet_out;
    rslam::pruneCacheAfterRun(c.run_args.cache_dir, c.run_args.quiet ? quiet_out : std::cout, std::cerr);
    return rc;
  }
  if (*c.validate) return rslam::commandValidate(c.validate_args, c.print_resolved, std::cout, std::cerr);
  if (*c.list) return rslam::commandPluginsList(c.plugin_paths, std::cout, std::cerr);
  if (*c.describe) return rslam::commandPluginsDescribe(c.describe_name, c.plugin_paths, std::cout, std::cerr);
  if (*c.reference) return rslam::commandPluginsReference(c.reference_out, c.plugin_paths, std::cout, std::cerr);
  if (*c.sim) return rslam::commandSim(c.sim_args, std::cout, std::cerr);
  if (*c.train) return runTrain(c);
  if (*c.bench) {
    c.bench_args.plot = !c.bench_no_plot;
    if (*c.bench_task) return rslam::commandBenchTask(c.bench_collect_out, c.bench_task_index, std::cerr);
    if (*c.bench_collect)
      return rslam::commandBenchCollect(c.bench_collect_out, c.bench_args.quiet, c.bench_args.plot, std::cout,
                                        std::cerr, c.bench_args.baseline);
    // Suites cache by default: k pipelines on one sequence simulate it once instead of k times.
    if (c.bench_no_cache)
      c.bench_args.cache_dir.clear();
    else if (c.bench_args.cache_dir.empty())
      c.bench_args.cache_dir = rslam::defaultCacheDirectory();
    if (c.bench_args.suite.empty()) {
      std::cerr << "rslam: bench needs a suite file (rslam bench SUITE), or `bench collect OUT` (rslam bench --help)\n";
      return 2;
    }
    const int rc = rslam::commandBench(c.bench_args, std::cout, std::cerr);
    std::ostringstream quiet_out;
    rslam::pruneCacheAfterRun(c.bench_args.cache_dir, c.bench_args.quiet ? quiet_out : std::cout, std::cerr);
    return rc;
  }
  if (*c.eval) return rslam::commandEval(c.eval_args, std::cout, std::cerr);
  if (*c.cache_list) return rslam::commandCacheList(c.cache_args, std::cout, std::cerr);
  if (*c.cache_clear) return rslam::commandCacheClear(c.cache_args, std::cout, std::cerr);
  if (*c.cache_prune) return rslam::commandCachePrune(c.cache_args, std::cout, std::cerr);
  if (*c.inspect) return rslam::commandInspect(c.inspect_args, std::cout, std::cerr);
  if (*c.export_run) return rslam::commandExport(c.export_args, std::cout, std::cerr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rslam — plugin-based radar SLAM with introspective loop closure"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("rslam ") + rslam::kSdkVersion + " (plugin API " +
                                        std::to_string(rslam::kApiVersion) + ")");
  // Registration order is the order of `rslam --help` and of the subcommand list below.
  Commands commands;
  addRunCommands(app, commands);
  addPluginsCommand(app, commands);
  addEvalAndBenchCommands(app, commands);
  addSimCommand(app, commands);
  addTrainCommand(app, commands);
  addCacheCommand(app, commands);
  addInspectCommand(app, commands);
  addExportCommand(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports an unknown first word as "A subcommand is required": name the word and the
    // subcommands instead.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string names;
      for (const auto* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
      std::cerr << "rslam: unknown subcommand '" << argv[1] << "'; subcommands: " << names
                << " (rslam --help for more)\n";
      return 2;
    }
    return app.exit(e) == 0 ? 0 : 2;
  }

  // The command's summary on standard output is part of its result: a full disk there is a failure too.
  const int code = runCommand(commands);
  std::cout.flush();
  if (!std::cout && code == 0) {
    std::cerr << "rslam: writing the standard output failed (" << std::strerror(errno) << ")\n";
    return 1;
  }
  return code;
}
