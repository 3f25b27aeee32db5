#include "rslam/sim/radar_profile.hpp"

#include <stdexcept>

namespace rslam::sim {

namespace {

// Texas Instruments IWR6843AOP (the real TI bag's sensor): few, coarse, short-range points. Rays
// are few because its 30° angular resolution gives few resolution cells; their number is chosen
// so that a scan holds about as many points as the real bag's (19-87, median 41).
RadarConfig tiIwr6843() {
  RadarConfig c;
  c.rate_hz = 10.24;  // the real bag's trigger stamps
  c.azimuth_fov_rad = 120.0 * kDegToRad;
  c.elevation_fov_rad = 120.0 * kDegToRad;
  c.min_range_m = 0.1;
  c.max_range_m = 20.0;
  c.azimuth_rays = 40;
  c.elevation_rays = 40;
  c.range_noise_m = 0.0226;  // the bag's 0.0782 m range bins quantised (0.0782 / sqrt(12))
  // Doppler: the 0.13 m/s velocity resolution quantised (0.13 / sqrt(12)); angles: what then gives
  // the real bag's Doppler-fit residual over its moving scans (0.044 m/s median; simulated 0.045,
  // scripts/compare_ti_profile.py, docs/simulator.md "Against the real recording").
  c.azimuth_noise_rad = 1.5 * kDegToRad;
  c.elevation_noise_rad = 1.5 * kDegToRad;
  c.doppler_noise_mps = 0.038;
  c.max_detections = 100;
  c.range_cell_m = 0.0782;
  c.doppler_cell_mps = 0.125;
  c.cell_max_detections = 3;
  c.cfar_threshold_db = 6.0;
  c.beam_edge_loss_db = 12.0;
  c.sensitivity_loss_db = 31.0;
  c.report_snr = 1;
  c.ghost_probability = 0.03;
  c.clutter_fraction = 0.01;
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
