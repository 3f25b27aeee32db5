// Spinning radar (Navtech CIR-like): a 2D polar power image per revolution. Each azimuth is
// captured at its own time from the pose at that time (motion distortion), a few rays across the
// beam and a small vertical fan are accumulated per range bin with speckle, multipath echoes and
// a receiver noise floor. Power is in sensor units, 2.5 per dB, clamped to [0, 255] like an
// 8-bit Navtech image.
#pragma once
#include <cstdint>

#include "rslam/sim/config.hpp"
#include "rslam/sim/raycaster.hpp"
#include "rslam/sim/trajectory.hpp"
#include "rslam/types.hpp"

namespace rslam::sim {

class SpinningRadarModel {
 public:
  SpinningRadarModel(const SpinningConfig& config, const Trajectory& trajectory, RayCaster& caster, std::uint64_t seed);
  Eigen::Isometry3d T_base_sensor() const;
  PolarScan simulate(std::uint64_t scan_index, double t_s, StampNs stamp_ns, StampNs start_ns) const;

 private:
  SpinningConfig cfg_;
  const Trajectory* traj_;
  RayCaster* caster_;
  std::uint64_t seed_;
};

}  // namespace rslam::sim
