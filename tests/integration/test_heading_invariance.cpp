// Nothing may depend on which way the simulated world is turned (issue #20 item 0): the whole
// 4D pipeline (configs/radar4d/tbv.yaml: Doppler+IMU odometry, loop closure, pose graph) on the
// small world turned by world_yaw_deg 0 / 37 / 90 / 180 must give the same odometry and SLAM
// metrics, with the radar's noise and clutter off and on. Until the simulator's AHRS tilt error
// was defined about the vehicle's heading-aligned axes (it was about the world's x and y), seed 8
// noise-free gave odometry ATE 0.20 m at 0° and 0.36 m at 90°.
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "rslam/testing/run_config.hpp"

using namespace rslam;

namespace {
const std::string kConfig = "configs/radar4d/tbv.yaml";

RunMetrics runTurned(double world_yaw_deg, bool noise_free) {
  std::vector<std::string> overrides = {"nodes.data.params.world=small", "nodes.data.params.seed=8",
                                        "nodes.data.params.world_yaw_deg=" + std::to_string(world_yaw_deg)};
  if (noise_free)
    for (const char* key : {"radar_range_noise_m", "radar_azimuth_noise_deg", "radar_elevation_noise_deg",
                            "radar_doppler_noise_mps", "radar_power_noise_db", "radar_clutter_fraction"})
      overrides.push_back(std::string("nodes.data.params.") + key + "=0");
  const RunResult r = rslam::testing::runConfig(kConfig, overrides, "rslam-yaw");
  EXPECT_TRUE(r.ok) << r.error;
  boost::filesystem::remove_all(r.run_dir);
  return r.metrics;
}

// Each figure of the turned runs within `tolerance` (relative) of the unturned run's. Measured
// after the fix (seed 8): noise free within 0.25 %, noisy within 1.2 % (at 37°, where rays fall
// on the world's facets at other angles); the tolerances are 1 % and 3 %.
void expectSameMetrics(bool noise_free, double tolerance) {
  const RunMetrics base = runTurned(0.0, noise_free);
  ASSERT_TRUE(base.odometry.ate_m && base.odometry.t_rel_pct && base.slam.ate_m && base.slam.t_rel_pct);
  for (const double yaw : {37.0, 90.0, 180.0}) {
    SCOPED_TRACE("world_yaw_deg " + std::to_string(yaw) + (noise_free ? ", noise free" : ", noisy"));
    const RunMetrics m = runTurned(yaw, noise_free);
    ASSERT_TRUE(m.odometry.ate_m && m.odometry.t_rel_pct && m.slam.ate_m && m.slam.t_rel_pct);
    EXPECT_NEAR(*m.odometry.ate_m, *base.odometry.ate_m, tolerance * *base.odometry.ate_m);
    EXPECT_NEAR(*m.odometry.t_rel_pct, *base.odometry.t_rel_pct, tolerance * *base.odometry.t_rel_pct);
    EXPECT_NEAR(*m.slam.ate_m, *base.slam.ate_m, tolerance * *base.slam.ate_m);
    EXPECT_NEAR(*m.slam.t_rel_pct, *base.slam.t_rel_pct, tolerance * *base.slam.t_rel_pct);
    EXPECT_EQ(m.loops_accepted, base.loops_accepted);
  }
}
}  // namespace

TEST(HeadingInvariance, TurnedNoiseFreeWorldGivesTheSameOdometryAndSlam) { expectSameMetrics(true, 0.01); }

TEST(HeadingInvariance, TurnedNoisyWorldGivesTheSameOdometryAndSlam) { expectSameMetrics(false, 0.03); }
