// rslam sim: writes a simulated sequence as a user would receive a real one — a ROS1 bag in the
// Mine-and-Forest layout (Hugin axes: y forward; IMU mounted rotated 90° clockwise; radar
// messages received 0.1 s late) plus ground_truth.tum and the dataset's ground_truth.csv. With
// --spinning the simulator's spinning radar is on too and oxford/ holds it as an Oxford Radar
// RobotCar folder (radar/<stamp_us>.png, radar.timestamps, gt/radar_odometry.csv). It is an
// ordinary pipeline (source.sim → sink.rosbag_writer [+ sink.oxford_polar_writer]), saved as
// sim.yaml beside the output.
#include <boost/filesystem.hpp>
#include <fstream>
#include <iostream>

#include "rslam/framework/commands.hpp"
#include "rslam/framework/config.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"

namespace fs = boost::filesystem;

namespace rslam {

int commandSim(const SimArgs& args, std::ostream& out, std::ostream& err) {
  try {
    fs::create_directories(args.out_dir);
    const fs::path dir = fs::absolute(args.out_dir);
    const std::string bag = (dir / (args.world + ".bag")).string();
    const std::string config = (dir / "sim.yaml").string();
    const std::string oxford = (dir / "oxford").string();
    {
      std::ofstream f(config);
      f << "# written by rslam sim; rerun with: rslam run " << config << "\n"
        << "rslam: 1\npipeline: sim_" << args.world << "\nnodes:\n"
        << "  - name: data\n    plugin: source.sim\n    params: { world: " << args.world << ", seed: " << args.seed
        << ", hugin_frame: true, imu_mount_rpy_deg: [0, 0, -90]" << (args.spinning ? ", spinning: true" : "") << " }\n"
        << "  - name: bag\n    plugin: sink.rosbag_writer\n    inputs: [data.radar, data.imu, data.ground_truth]\n"
        << "    params: { path: \"" << bag << "\", ground_truth_csv: \"" << (dir / "ground_truth.csv").string() << "\" }\n";
      if (args.spinning)
        f << "  - name: oxford\n    plugin: sink.oxford_polar_writer\n    inputs: [data.polar, data.ground_truth]\n"
          << "    params: { folder: \"" << oxford << "\" }\n";
    }
    ConfigNode root = loadConfigFile(config);
    for (const auto& o : args.overrides) applyOverride(root, "nodes.data.params." + o);
    PluginRegistry registry(PluginRegistry::defaultSearchPath());
    PipelineSpec spec = buildPipeline(root, config, registry);
    RunOptions options;
    options.out_dir = (dir / "run").string();
    options.quiet = args.quiet;
    const RunResult r = runPipeline(spec, registry, options);
    if (!r.ok) {
      err << "rslam: sim failed: " << r.error << "\n";
      return 1;
    }
    fs::copy_file(dir / "run" / "ground_truth.tum", dir / "ground_truth.tum", fs::copy_options::overwrite_existing);
    auto counter = [&](const char* node, const char* name) {
      const auto n = r.counters.find(node);
      if (n == r.counters.end()) return 0.0;
      const auto c = n->second.find(name);
      return c == n->second.end() ? 0.0 : c->second;
    };
    out << "simulated " << args.world << " (seed " << args.seed << "): " << counter("bag", "radar_messages")
        << " radar scans, " << (args.spinning ? std::to_string(static_cast<long long>(counter("oxford", "scans"))) +
                                                    " spinning-radar scans, "
                                              : std::string())
        << r.data_duration_s << " s\nbag          " << bag << "\nground truth " << (dir / "ground_truth.tum").string()
        << ", " << (dir / "ground_truth.csv").string() << "\nread it with source.rosbag; at the simulator's default mounts (radar_mount_xyz_m, "
        << "imu_mount_xyz_m) with Hugin axes and the IMU turned -90 deg:\n"
        << "  T_base_radar: [0.35, 0, 0.75, 0, 0, -0.7071067811865476, 0.7071067811865476]\n"
        << "  T_base_imu:   [0.25, 0, 0.6, 0, 0, -0.7071067811865476, 0.7071067811865476]\n"
        << "(ground truth is the base frame: with a rotation-only T_base_radar the estimate is the radar's path)\n";
    if (args.spinning)
      out << "oxford       " << oxford << " (radar/*.png, radar.timestamps, gt/radar_odometry.csv; read it with "
          << "source.oxford_polar, e.g. rslam run configs/spinning/oxford.yaml --set nodes.data.params.folder=" << oxford
          << ")\n";
    return 0;
  } catch (const ConfigError& e) {
    err << "rslam: sim:\n";
    for (const auto& p : e.problems()) err << "  - " << p << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "rslam: sim: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rslam
