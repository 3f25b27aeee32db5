// source.sim: the embedded default data of rslam. A thin adapter from the rslam_sim library to
// the Source interface; all models and their parameters live in the library.
#include <cmath>
#include <memory>

#include "rslam/plugin.hpp"
#include "rslam/sim/params.hpp"
#include "rslam/sim/simulator.hpp"

namespace {

class SimSource : public rslam::Source {
 public:
  static rslam::ParamSchema schema() { return rslam::sim::simParamSchema(); }

  void configure(const rslam::Params& params, rslam::Context& context) override {
    const rslam::sim::SimConfig cfg = rslam::sim::simConfigFromParams(params, context.seed());
    sim_ = std::make_unique<rslam::sim::Simulator>(cfg);
    context.log(rslam::LogLevel::Info, "sim: world '" + sim_->world().name + "', seed " + std::to_string(cfg.seed) +
                                           ", " + std::to_string(sim_->world().mesh.triangleCount()) +
                                           " triangles, route " +
                                           std::to_string(static_cast<long long>(sim_->trajectory().length_m())) +
                                           " m, " + std::to_string(static_cast<long long>(sim_->duration_s())) + " s");
    // The calibration errors the simulated radar has (what an odometry that calibrates itself
    // should find; metrics.json counters of this node, scripts/plot_calibration.py draws them).
    const rslam::sim::RadarConfig& radar = sim_->config().radar;  // after radar_calibration_errors: drawn
    context.count("truth_radar_doppler_scale", 1.0 + radar.doppler_scale_error);
    context.count("truth_radar_mount_yaw_error_deg", radar.yaw_misalignment_rad * 180.0 / M_PI);
  }

  std::vector<rslam::PortSpec> outputs() const override {
    using rslam::DataKind;
    // Fixed order = rslam::sim::SimPort. `polar` stays silent unless `spinning` is on.
    return {{"radar", DataKind::RadarCloud,
             "4D radar scans (sensor frame, Doppler positive = moving away, extra[\"range\"])"},
            {"imu", DataKind::Imu, "IMU samples with the AHRS orientation (yaw drifts)"},
            {"ground_truth", DataKind::GroundTruth, "true base poses (T_world_base) at radar and/or IMU stamps"},
            {"polar", DataKind::PolarScan, "spinning radar polar images (parameter spinning)"}};
  }

  bool next(rslam::Emitter& out) override {
    rslam::Message msg;
    std::size_t port = 0;
    if (!sim_ || !sim_->next(msg, port)) return false;
    out.emit(port, std::move(msg));
    return true;
  }

  double progress() const override { return sim_ ? sim_->progress() : 0.0; }

 private:
  std::unique_ptr<rslam::sim::Simulator> sim_;
};

}  // namespace

RSLAM_PLUGIN(SimSource, "source.sim", "1.0.0",
             "Radar + IMU simulator: forest, mine and small worlds with 4D radar, IMU/AHRS, ground truth, optional "
             "spinning radar")
