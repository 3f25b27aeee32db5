#include "rslam/sim/radar_profile.hpp"

#include <stdexcept>

namespace rslam::sim {

namespace {

// Texas Instruments IWR6843AOP (the real TI bag's sensor): few, coarse, short-range points. Its
// yield is set the way its processing sets it — a CFAR threshold on the SNR, at most three angle
// peaks per range x Doppler cell, at most 100 points per frame — not by the rays, which only need
// to be dense enough to sample the scene (docs/simulator.md "Radar profiles" gives every value's
// source; "Fitted to the real recording indoors" the fit: scripts/fit_ti_profile.py, indoor
// world, hand-carried, seeds 101-105, statistics of the data only).
RadarConfig tiIwr6843() {
  RadarConfig c;
  c.rate_hz = 10.24;  // the real bag's trigger stamps
  c.azimuth_fov_rad = 120.0 * kDegToRad;
  c.elevation_fov_rad = 120.0 * kDegToRad;
  c.min_range_m = 0.1;
  c.max_range_m = 20.0;
  c.azimuth_rays = 40;  // 3 degrees apart: finer than the cells, so the cells bound the yield
  c.elevation_rays = 40;
  c.range_noise_m = 0.0226;     // the bag's 0.0782 m range step quantised (0.0782 / sqrt(12))
  c.doppler_noise_mps = 0.038;  // the 0.13 m/s velocity resolution quantised (0.13 / sqrt(12))
  // Fitted: the Doppler fit's residual spread.
  c.azimuth_noise_rad = 3.5 * kDegToRad;
  c.elevation_noise_rad = 3.5 * kDegToRad;
  c.max_detections = 100;
  // The detector, from the bag: its range step (0.0782 m), its Doppler step (0.125 m/s), at most
  // three points in one cell, and an intensity (SNR) that never falls below 6.0 dB.
  c.range_cell_m = 0.0782;
  c.doppler_cell_mps = 0.125;
  c.cell_max_detections = 3;
  c.cfar_threshold_db = 6.0;
  c.report_snr = 1;
  // Fitted: the sensitivity sets the yield (points per scan), the beam pattern how the points thin
  // out towards the field of view's edges. The bag's SNR does not fall with range (a CFAR that
  // compares each cell with its neighbours), so the power the detector sees does not either.
  c.sensitivity_loss_db = 42.0;
  c.beam_edge_loss_db = 8.0;
  c.range_loss_db_per_decade = 0.0;
  // Fitted to the Doppler fit's inlier share: the ghosts at the grid's top (the Hugin-like rate); the
  // clutter is not identifiable (its flat 18 dB never passes the threshold): the fit's pick.
  c.ghost_probability = 0.15;
  c.clutter_fraction = 0.03;
  return c;
}

// Oculii Eagle: a long-range automotive 4D imaging radar, wider than the Hugin in both axes.
RadarConfig oculiiEagle() {
  RadarConfig c;
  c.rate_hz = 15.0;
  c.azimuth_fov_rad = 120.0 * kDegToRad;
  c.elevation_fov_rad = 40.0 * kDegToRad;
  c.min_range_m = 0.5;
  c.max_range_m = 400.0;
  // The Hugin profile's rays per degree (2.2 in azimuth, 1.87 in elevation) over the larger field.
  c.azimuth_rays = 264;
  c.elevation_rays = 75;
  c.max_detections = 10000;
  return c;  // noise: the Hugin profile's
}

// Radar-like detections: each value's reasoning is in docs/simulator.md ("Radar-like detections").
RadarConfig radarLike() {
  RadarConfig c;
  c.patch_size_m = 0.5;
  c.patch_persistence = 0.8;  // a patch's state lives 1 / (1 - 0.8) = 5 scans on average
  c.glint_fraction = 0.2;
  c.glint_persistence = 0.0;
  c.power_fluctuation = PowerFluctuation::Swerling1;
  c.beam_edge_loss_db = 3.0;                  // the field of view as the -3 dB beam
  c.clutter_range_loss_db_per_decade = 20.0;  // as the targets' range_loss_db_per_decade
  c.clutter_reference_range_m = 5.0;
  c.clutter_power_spread_db = 6.0;
  c.cfar_threshold_db = 12.0;  // above radar_noise_floor_db (a plain parameter, -12 dB): at 0 dB
  return c;
}

}  // namespace

const std::vector<std::string>& radarDetectionModelNames() {
  static const std::vector<std::string> names{kDefaultDetectionModel, "radar_like"};
  return names;
}

RadarConfig radarDetectionModelConfig(const std::string& name) {
  if (name == kDefaultDetectionModel) return RadarConfig{};
  if (name == "radar_like") return radarLike();
  std::string known;
  for (const auto& n : radarDetectionModelNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("sim: radar_detection_model '" + name + "' is not a detection model; the models are " +
                              known);
}

const std::vector<std::string>& radarProfileNames() {
  static const std::vector<std::string> names{kDefaultRadarProfile, "ti_iwr6843", "oculii_eagle"};
  return names;
}

RadarConfig radarProfileConfig(const std::string& name) {
  if (name == kDefaultRadarProfile) return RadarConfig{};
  if (name == "ti_iwr6843") return tiIwr6843();
  if (name == "oculii_eagle") return oculiiEagle();
  std::string known;
  for (const auto& n : radarProfileNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("sim: radar_profile '" + name + "' is not a radar profile; the profiles are " + known);
}

}  // namespace rslam::sim
