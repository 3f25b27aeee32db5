#include "rslam/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "rslam/sim/noise.hpp"
#include "rslam/sim/spinning.hpp"

namespace rslam::sim {

namespace {
std::size_t countFor(double duration_s, double rate_hz) {
  return static_cast<std::size_t>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
}
StampNs periodStamp(StampNs start, std::size_t k, double rate_hz) {
  return start + static_cast<StampNs>(std::llround(static_cast<double>(k) * 1e9 / rate_hz));
}
constexpr StampNs kNever = std::numeric_limits<StampNs>::max();
}  // namespace

Simulator::Simulator(const SimConfig& config) : cfg_(config) {
  if (cfg_.ground_truth_at != "radar" && cfg_.ground_truth_at != "imu" && cfg_.ground_truth_at != "both")
    throw std::invalid_argument("sim: ground_truth_at must be radar, imu or both");
  world_ = buildWorld(cfg_.world, streamSeed(cfg_.seed, "world"));
  traj_ = std::make_unique<Trajectory>(world_, cfg_.vehicle, streamSeed(cfg_.seed, "vehicle"));
  caster_ = std::make_unique<RayCaster>(world_);
  if (cfg_.radar.draw_calibration_errors) {
    // Drawn before the radar model is built, from their own stream: the same seed draws the same
    // errors whatever else is configured.
    std::mt19937_64 rng = makeRng(cfg_.seed, "calibration");
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    cfg_.radar.doppler_scale_error = cfg_.radar.doppler_scale_error_range * u(rng);
    cfg_.radar.yaw_misalignment_rad = cfg_.radar.yaw_misalignment_range_rad * u(rng);
  }
  radar_ = std::make_unique<RadarModel>(cfg_.radar, *traj_, *caster_, streamSeed(cfg_.seed, "radar"));
  imu_ = std::make_unique<ImuModel>(cfg_.imu, *traj_, streamSeed(cfg_.seed, "imu"));
  if (cfg_.spinning.enabled)
    spinning_ =
        std::make_unique<SpinningRadarModel>(cfg_.spinning, *traj_, *caster_, streamSeed(cfg_.seed, "spinning"));
  duration_s_ = traj_->duration_s();
  if (cfg_.duration_s > 0) duration_s_ = std::min(duration_s_, cfg_.duration_s);
  radar_count_ = countFor(duration_s_, cfg_.radar.rate_hz);
  imu_count_ = countFor(duration_s_, cfg_.imu.rate_hz);
  polar_count_ = spinning_ ? static_cast<std::size_t>(std::floor(duration_s_ * cfg_.spinning.rate_hz)) : 0;
}

Simulator::~Simulator() = default;

StampNs Simulator::radarStamp(std::size_t k) const { return periodStamp(cfg_.start_time_ns, k, cfg_.radar.rate_hz); }
StampNs Simulator::imuStamp(std::size_t j) const { return periodStamp(cfg_.start_time_ns, j, cfg_.imu.rate_hz); }
StampNs Simulator::polarStamp(std::size_t k) const { return periodStamp(cfg_.start_time_ns, k, cfg_.spinning.rate_hz); }

RadarCloud Simulator::radarScan(std::size_t k, ScanTruth* truth) const {
  if (k >= radar_count_) throw std::out_of_range("sim: radar scan index past the end");
  const StampNs stamp = radarStamp(k);
  return radar_->simulate(k, toTime_s(stamp), stamp, truth);
}

PolarScan Simulator::polarScan(std::size_t k) const {
  if (!spinning_ || k >= polar_count_) throw std::out_of_range("sim: polar scan index past the end (spinning off?)");
  const StampNs stamp = polarStamp(k);
  return spinning_->simulate(k, toTime_s(stamp), stamp, cfg_.start_time_ns);
}

GroundTruthPose Simulator::groundTruth(StampNs stamp) const {
  GroundTruthPose gt;
  gt.stamp_ns = stamp;
  gt.T_world_base = traj_->pose(toTime_s(stamp));
  return gt;
}

bool Simulator::next(Message& msg, std::size_t& port, ImuTruth* imu_truth) {
  const bool gt_radar = cfg_.ground_truth_at != "imu", gt_imu = cfg_.ground_truth_at != "radar";
  const StampNs t_imu = next_imu_ < imu_count_ ? imuStamp(next_imu_) : kNever;
  const StampNs t_radar = next_radar_ < radar_count_ ? radarStamp(next_radar_) : kNever;
  const StampNs t_polar = next_polar_ < polar_count_ ? polarStamp(next_polar_) : kNever;
  const StampNs t_gtr = gt_radar && next_gt_radar_ < radar_count_ ? radarStamp(next_gt_radar_) : kNever;
  const StampNs t_gti = gt_imu && next_gt_imu_ < imu_count_ ? imuStamp(next_gt_imu_) : kNever;
  const StampNs t_gt = std::min(t_gtr, t_gti);
  const StampNs t = std::min({t_imu, t_radar, t_polar, t_gt});
  if (t == kNever) return false;
  last_stamp_ = t;
  if (t_imu == t) {
    msg = makeMessage(t, imu_->next(t, toTime_s(t), imu_truth));
    port = kPortImu;
    ++next_imu_;
  } else if (t_gt == t) {
    msg = makeMessage(t, groundTruth(t));
    port = kPortGroundTruth;
    // One pose per distinct stamp even when a scan and an IMU sample coincide.
    if (t_gtr == t) ++next_gt_radar_;
    if (t_gti == t) ++next_gt_imu_;
  } else if (t_radar == t) {
    msg = makeMessage(t, radarScan(next_radar_));
    port = kPortRadar;
    ++next_radar_;
  } else {
    msg = makeMessage(t, polarScan(next_polar_));
    port = kPortPolar;
    ++next_polar_;
  }
  return true;
}

double Simulator::progress() const {
  if (duration_s_ <= 0) return 1.0;
  if (next_imu_ >= imu_count_ && next_radar_ >= radar_count_ && next_polar_ >= polar_count_) return 1.0;
  return std::clamp(toTime_s(last_stamp_) / duration_s_, 0.0, 1.0);
}

}  // namespace rslam::sim
