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

#include "rslam/framework/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rslam — plugin-based radar SLAM with introspective loop closure"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("rslam ") + rslam::kSdkVersion + " (plugin API " +
                                        std::to_string(rslam::kApiVersion) + ")");

  rslam::RunArgs run_args;
  auto* run = app.add_subcommand("run", "Run a pipeline and write a run folder");
  run->add_option("config", run_args.config, "Pipeline YAML file")->required();
  run->add_option("--out", run_args.out_dir, "Run folder (default: runs/<pipeline>-<date>-<time>)");
  run->add_option("--set", run_args.overrides, "Override a config value: path=value (repeatable)");
  run->add_flag("--overwrite", run_args.overwrite,
                "Delete the contents of an existing run folder first (only one holding metrics.json or "
                "config.resolved.yaml); without it a non-empty --out is refused");
  run->add_flag("--quiet", run_args.quiet, "No progress bar or info lines");
  bool no_plot = false;
  run->add_flag("--no-plot", no_plot, "Do not draw the trajectory figure");

  rslam::RunArgs validate_args;
  auto* validate = app.add_subcommand("validate", "Check a pipeline without running it");
  validate->add_option("config", validate_args.config, "Pipeline YAML file")->required();
  validate->add_option("--set", validate_args.overrides, "Override a config value: path=value (repeatable)");
  bool print_resolved = false;
  validate->add_flag("--print", print_resolved, "Print the resolved configuration");

  auto* plugins = app.add_subcommand("plugins", "List and describe plugins");
  plugins->require_subcommand(1);
  std::vector<std::string> plugin_paths;
  plugins->add_option("--plugin-path", plugin_paths, "Extra folder to search (repeatable)");
  auto* list = plugins->add_subcommand("list", "Name, role, version and library of every plugin found");
  std::string describe_name;
  auto* describe = plugins->add_subcommand("describe", "A plugin's ports and full parameter schema");
  describe->add_option("name", describe_name, "Plugin name")->required();
  std::string reference_out;
  auto* reference = plugins->add_subcommand("reference", "Write the Markdown config reference of all plugins");
  reference->add_option("--out", reference_out, "Output file (default: standard output)");

  rslam::EvalArgs eval_args;
  auto* eval = app.add_subcommand("eval", "Compare an estimated trajectory with ground truth (ATE, KITTI drift)");
  eval->add_option("--gt", eval_args.gt_path, "Ground truth (TUM, KITTI or dataset CSV)")->required();
  eval->add_option("--est", eval_args.est_path, "Estimate (TUM, KITTI or dataset CSV)")->required();
  eval->add_option("--gt-format", eval_args.gt_format, "auto|tum|kitti|csv");
  eval->add_option("--est-format", eval_args.est_format, "auto|tum|kitti|csv");
  eval->add_option("--align", eval_args.alignment, "ATE alignment: se3|se2|sim3|none (default se3)");
  eval->add_option("--max-dt", eval_args.max_dt_s, "Association tolerance in seconds (default 0.01)");
  eval->add_flag("--se2-drift", eval_args.se2_drift, "KITTI drift in SE(2) (spinning radar benchmarks)");
  eval->add_flag("--json", eval_args.json, "Print JSON");

  rslam::BenchArgs bench_args;
  auto* bench = app.add_subcommand("bench", "Run a suite of pipelines × sequences and tabulate the results");
  bench->add_option("suite", bench_args.suite, "Suite YAML file")->required();
  bench->add_option("--out", bench_args.out_dir, "Output folder (default: runs/bench-<suite name>)");
  bench->add_option("-j,--jobs", bench_args.jobs, "Jobs run at once (independent processes)");
  bench->add_flag("--quiet", bench_args.quiet, "Only errors");
  bool bench_no_plot = false;
  bench->add_flag("--no-plot", bench_no_plot, "Do not draw the suite figures (out/figures)");

  rslam::SimArgs sim_args;
  auto* sim =
      app.add_subcommand("sim", "Write a simulated sequence as a ROS1 bag (Mine-and-Forest layout) + ground truth");
  sim->add_option("world", sim_args.world, "forest | mine | small")
      ->required()
      ->check(CLI::IsMember({"forest", "mine", "small"}));
  sim->add_option("--out", sim_args.out_dir, "Output folder")->required();
  // Checked here, not by the generated sim.yaml, so that the error names what the user typed.
  sim->add_option("--seed", sim_args.seed, "Simulator seed (default 1; -1: derived from the run seed)")
      ->check(CLI::Range(std::int64_t{-1}, std::numeric_limits<std::int64_t>::max()));
  sim->add_option("--set", sim_args.overrides,
                  "Simulator parameter: key=value (see rslam plugins describe source.sim)");
  sim->add_flag(
      "--spinning", sim_args.spinning,
      "Also simulate the spinning radar and write OUT/oxford (Oxford Radar RobotCar polar PNGs + ground truth)");
  sim->add_flag("--overwrite", sim_args.overwrite,
                "Delete the contents of an existing sim folder first (only one holding sim.yaml); without it a "
                "non-empty --out is refused");
  sim->add_flag("--quiet", sim_args.quiet, "No progress bar");

  rslam::TrainArgs train_args;
  auto* train = app.add_subcommand("train", "Train the alignment classifier or the loop verifier from a run");
  train->add_option("kind", train_args.kind, "alignment | loops")
      ->required()
      ->check(CLI::IsMember({"alignment", "loops"}));
  train->add_option("config", train_args.config, "Pipeline YAML (alignment: with odometry; loops: with a loop node)")
      ->required();
  train->add_option("--out", train_args.out, "Model file to write (with --evaluate: the JSON report)")->required();
  train->add_option("--set", train_args.overrides, "Override a config value: path=value (repeatable)");
  train
      ->add_option("--features", train_args.features,
                   "Feature names (alignment default: C_f C_o C_a; loops default: d_odom d_sc d_align)")
      ->delimiter(',');
  std::vector<std::string> feature_sets;
  train->add_option("--feature-set", feature_sets,
                    "alignment: NAME=f1,f2,... (repeatable): one classifier per set; --out/--evaluate are folders");
  train->add_option("--quality", train_args.quality, "alignment: quality plugins to compute")->delimiter(',');
  train->add_option("--classifier", train_args.classifier, "Classifier plugin");
  train->add_option("--evaluate", train_args.evaluate_model, "alignment: score this trained model instead of training");
  train->add_option("--samples", train_args.samples_csv, "alignment: also write the samples as CSV");
  train->add_option("--run-dir", train_args.run_dir, "Run folder of the data run (default beside --out)");
  train->add_option("--node", train_args.node, "loops: the loop node whose verifier is trained (default: the first)");
  train
      ->add_option("--seeds", train_args.seeds,
                   "loops: collect on each of these seeds (the source node's seed) and train on all candidates, "
                   "e.g. --seeds 101,102,103; run folders <run-dir>/seed-<S>")
      ->delimiter(',');
  train->add_flag("--quiet", train_args.quiet, "No progress bar");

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
  auto command = [&]() -> int {
    if (*run) {
      run_args.plot = !no_plot;
      return rslam::commandRun(run_args, std::cout, std::cerr);
    }
    if (*validate) return rslam::commandValidate(validate_args, print_resolved, std::cout, std::cerr);
    if (*list) return rslam::commandPluginsList(plugin_paths, std::cout, std::cerr);
    if (*describe) return rslam::commandPluginsDescribe(describe_name, plugin_paths, std::cout, std::cerr);
    if (*reference) return rslam::commandPluginsReference(reference_out, plugin_paths, std::cout, std::cerr);
    if (*sim) return rslam::commandSim(sim_args, std::cout, std::cerr);
    if (*train) {
      if (train_args.features.empty())
        train_args.features = train_args.kind == "loops" ? std::vector<std::string>{"d_odom", "d_sc", "d_align"}
                                                         : std::vector<std::string>{"C_f", "C_o", "C_a"};
      for (const auto& fsdef : feature_sets) {
        const auto eq = fsdef.find('=');
        if (eq == std::string::npos || eq == 0) {
          std::cerr << "rslam: --feature-set expects NAME=f1,f2,..., got '" << fsdef << "'\n";
          return 2;
        }
        std::vector<std::string> names;
        std::stringstream ss(fsdef.substr(eq + 1));
        for (std::string f; std::getline(ss, f, ',');)
          if (!f.empty()) names.push_back(f);
        train_args.feature_sets.emplace_back(fsdef.substr(0, eq), names);
      }
      return rslam::commandTrain(train_args, std::cout, std::cerr);
    }
    if (*bench) {
      bench_args.plot = !bench_no_plot;
      return rslam::commandBench(bench_args, std::cout, std::cerr);
    }
    if (*eval) return rslam::commandEval(eval_args, std::cout, std::cerr);
    return 2;
  };
  const int code = command();
  std::cout.flush();
  if (!std::cout && code == 0) {
    std::cerr << "rslam: writing the standard output failed (" << std::strerror(errno) << ")\n";
    return 1;
  }
  return code;
}
