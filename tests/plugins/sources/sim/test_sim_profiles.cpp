// Radar sensor profiles (`radar_profile`, rslam/sim/radar_profile.hpp): each profile's scans lie
// in its field of view and range, respect its detection budget and come at its frame rate; a
// value set explicitly overrides the profile; the default profile is the simulator as it was
// before profiles; an unknown profile is an error naming the profiles; the sequence cache's key
// tells profiles apart; the TI profile has the values fitted to the real bag (docs/simulator.md
// "Fitted to the real recording indoors"), and its resolution-cell detector and SNR output do what
// they say. Real simulator, small world, no mocks.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "rslam/sim/params.hpp"
#include "rslam/sim/radar_profile.hpp"
#include "rslam/sim/sequence_cache.hpp"
#include "rslam/sim/simulator.hpp"

using namespace rslam::sim;

namespace {

rslam::Params paramsFor(const std::map<std::string, rslam::ParamValue>& overrides) {
  rslam::Params p = simDefaultParams();
  p.set("world", std::string("small"));
  p.set("seed", std::int64_t{5});
  for (const auto& [k, v] : overrides) {
    if (!p.has(k)) throw std::logic_error("unknown parameter " + k);
    p.set(k, v);
  }
  return p;
}

SimConfig configFor(const std::map<std::string, rslam::ParamValue>& overrides) {
  return simConfigFromParams(paramsFor(overrides), 0);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The Hugin A3-like radar values the simulator had before profiles existed, set explicitly.
const std::map<std::string, rslam::ParamValue> kOldHuginValues{{"radar_rate_hz", 10.0},
                                                               {"radar_azimuth_fov_deg", 100.0},
                                                               {"radar_elevation_fov_deg", 30.0},
                                                               {"radar_min_range_m", 0.5},
                                                               {"radar_max_range_m", 50.0},
                                                               {"radar_azimuth_rays", std::int64_t{220}},
                                                               {"radar_elevation_rays", std::int64_t{56}},
                                                               {"radar_range_noise_m", 0.1},
                                                               {"radar_azimuth_noise_deg", 1.0},
                                                               {"radar_elevation_noise_deg", 2.0},
                                                               {"radar_doppler_noise_mps", 0.1},
                                                               {"radar_max_detections", std::int64_t{0}},
                                                               {"radar_range_cell_m", 0.0},
                                                               {"radar_doppler_cell_mps", 0.0},
                                                               {"radar_cell_max_detections", std::int64_t{0}},
                                                               {"radar_sensitivity_loss_db", 0.0},
                                                               {"radar_report_snr", std::int64_t{0}},
                                                               {"radar_ghost_probability", 0.15},
                                                               {"radar_clutter_fraction", 0.06},
                                                               {"radar_range_loss_db_per_decade", 20.0}};

// Scan 40 of the small world, seed 5, default configuration: its size and the sum of its x,
// measured when profiles were added. That build gave configs/demo.yaml's trajectories, loops.csv
// and metrics (ATE 0.167 m, 287 loops) identical to the build before it, so these are the
// simulator's numbers from before profiles too.
constexpr std::size_t kPinnedScan40Points = 7348;
constexpr double kPinnedScan40SumX_m = 88555.254103541374;

// ti_iwr6843's values fitted to the real TI bag (scripts/fit_ti_profile.py, seeds 101-105).
constexpr double kTiSensitivityLossDb = 42.0;
constexpr double kTiBeamEdgeLossDb = 8.0;
constexpr double kTiAngleNoiseDeg = 3.5;

}  // namespace

TEST(RadarProfiles, EachProfileStaysInItsFieldOfViewRangeAndBudget) {
  for (const std::string& name : radarProfileNames()) {
    SCOPED_TRACE(name);
    Simulator sim(configFor({{"radar_profile", name}}));
    const RadarConfig& c = sim.config().radar;
    EXPECT_EQ(c.rate_hz, radarProfileConfig(name).rate_hz);  // the profile reached the simulator
    // Noise may push a point past the edge: a margin of 5 sigma.
    const double az_max = 0.5 * c.azimuth_fov_rad + 5.0 * c.azimuth_noise_rad;
    const double el_max = 0.5 * c.elevation_fov_rad + 5.0 * c.elevation_noise_rad;
    const double r_min = std::max(0.0, c.min_range_m - 5.0 * c.range_noise_m);
    const double r_max = c.max_range_m + 5.0 * c.range_noise_m;
    double widest_az = 0.0;
    std::vector<double> counts;
    const std::size_t n = sim.radarScanCount();
    for (std::size_t k = 20; k < n; k += n / 12) {
      const rslam::RadarCloud cloud = sim.radarScan(k);
      ASSERT_GT(cloud.size(), 0u);
      if (c.max_detections > 0) {
        EXPECT_LE(cloud.size(), static_cast<std::size_t>(c.max_detections));
      }
      counts.push_back(static_cast<double>(cloud.size()));
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3d p = cloud.xyz_m[i].cast<double>();
        const double r = p.norm(), az = std::atan2(p.y(), p.x()), el = std::asin(p.z() / r);
        ASSERT_LE(std::abs(az), az_max) << "point " << i << " of scan " << k;
        ASSERT_LE(std::abs(el), el_max) << "point " << i << " of scan " << k;
        ASSERT_GE(r, r_min);
        ASSERT_LE(r, r_max);
        widest_az = std::max(widest_az, std::abs(az));
      }
    }
    // The field of view is filled, not just respected: some point lies in its outer tenth (outer
    // fifth under an antenna pattern, which thins the edges out: the TI's 8 dB there).
    EXPECT_GT(widest_az, (c.beam_edge_loss_db > 0.0 ? 0.4 : 0.45) * c.azimuth_fov_rad);
    if (name == "ti_iwr6843") {  // about the real bag's 19-87 points per scan (median 41)
      EXPECT_GE(median(counts), 19.0);
      EXPECT_LE(median(counts), 87.0);
    }
  }
}

TEST(RadarProfiles, DetectionBudgetKeepsTheStrongestPoints) {
  // The Hugin profile has no budget; a budget of 500 cuts its ~6 500 points to exactly 500, and
  // those are the stronger ones.
  Simulator all(configFor({})), capped(configFor({{"radar_max_detections", std::int64_t{500}}}));
  for (std::size_t k : {30u, 200u}) {
    const rslam::RadarCloud a = all.radarScan(k), b = capped.radarScan(k);
    ASSERT_GT(a.size(), 2000u);
    EXPECT_EQ(b.size(), 500u);
    std::vector<double> pa(a.power_db.begin(), a.power_db.end()), pb(b.power_db.begin(), b.power_db.end());
    EXPECT_GT(median(pb), median(pa) + 3.0);
  }
  // A budget above what the scan holds changes nothing, bit for bit.
  Simulator roomy(configFor({{"radar_max_detections", std::int64_t{100000}}}));
  const rslam::RadarCloud a = all.radarScan(30), c = roomy.radarScan(30);
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.xyz_m[i], c.xyz_m[i]);
}

TEST(RadarProfiles, FrameRateShowsInTheScanStamps) {
  for (const std::string& name : radarProfileNames()) {
    SCOPED_TRACE(name);
    Simulator sim(configFor({{"radar_profile", name}, {"duration_s", 3.0}}));
    const double rate_hz = radarProfileConfig(name).rate_hz;
    // Through the stream, as a pipeline sees it.
    std::vector<rslam::StampNs> stamps;
    rslam::Message msg;
    std::size_t port = 0;
    while (sim.next(msg, port))
      if (port == kPortRadar) stamps.push_back(msg.stamp_ns);
    ASSERT_EQ(stamps.size(), static_cast<std::size_t>(std::floor(3.0 * rate_hz + 1e-9)) + 1);
    for (std::size_t k = 1; k < stamps.size(); ++k)
      EXPECT_NEAR(static_cast<double>(stamps[k] - stamps[k - 1]), 1e9 / rate_hz, 1.0) << "scan " << k;
  }
  EXPECT_EQ(radarProfileConfig("ti_iwr6843").rate_hz, 10.24);
  EXPECT_EQ(radarProfileConfig("oculii_eagle").rate_hz, 15.0);
}

TEST(RadarProfiles, ExplicitParametersOverrideTheProfile) {
  // Under ti_iwr6843, an explicit value wins, even one equal to the Hugin default (10 Hz, 0.1 m).
  const SimConfig ti = configFor({{"radar_profile", std::string("ti_iwr6843")}});
  const SimConfig set = configFor({{"radar_profile", std::string("ti_iwr6843")},
                                   {"radar_rate_hz", 10.0},
                                   {"radar_range_noise_m", 0.1},
                                   {"radar_azimuth_fov_deg", 60.0},
                                   {"radar_azimuth_rays", std::int64_t{30}},
                                   {"radar_max_detections", std::int64_t{0}}});
  EXPECT_EQ(ti.radar.rate_hz, 10.24);
  EXPECT_EQ(set.radar.rate_hz, 10.0);
  EXPECT_EQ(ti.radar.range_noise_m, 0.0226);
  EXPECT_EQ(set.radar.range_noise_m, 0.1);
  EXPECT_NEAR(set.radar.azimuth_fov_rad, 60.0 * kDegToRad, 1e-15);
  EXPECT_EQ(set.radar.azimuth_rays, 30);
  EXPECT_EQ(set.radar.max_detections, 0);
  // What was not set still comes from the profile.
  EXPECT_EQ(set.radar.max_range_m, 20.0);
  EXPECT_EQ(set.radar.elevation_rays, 40);
  // And the scans follow: the explicit rate in the stamps.
  Simulator sim(set);
  EXPECT_EQ(sim.radarStamp(10) - sim.radarStamp(0), 1000000000);
  // Out-of-range explicit values are refused, naming the key (the schema's lower bound is -1).
  EXPECT_THROW(configFor({{"radar_rate_hz", 0.2}}), std::invalid_argument);
  try {
    configFor({{"radar_azimuth_rays", std::int64_t{0}}});
    ADD_FAILURE() << "radar_azimuth_rays = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radar_azimuth_rays"), std::string::npos) << e.what();
  }
}

TEST(RadarProfiles, DefaultProfileIsTheSimulatorBeforeProfiles) {
  // The default is hugin_a3 and resolves to the values the simulator always had.
  EXPECT_EQ(simDefaultParams().getString("radar_profile"), "hugin_a3");
  const RadarConfig d = configFor({}).radar;
  EXPECT_EQ(d.rate_hz, 10.0);
  EXPECT_EQ(d.azimuth_fov_rad, 100.0 * kDegToRad);
  EXPECT_EQ(d.elevation_fov_rad, 30.0 * kDegToRad);
  EXPECT_EQ(d.min_range_m, 0.5);
  EXPECT_EQ(d.max_range_m, 50.0);
  EXPECT_EQ(d.azimuth_rays, 220);
  EXPECT_EQ(d.elevation_rays, 56);
  EXPECT_EQ(d.range_noise_m, 0.1);
  EXPECT_EQ(d.azimuth_noise_rad, 1.0 * kDegToRad);
  EXPECT_EQ(d.elevation_noise_rad, 2.0 * kDegToRad);
  EXPECT_EQ(d.doppler_noise_mps, 0.1);
  EXPECT_EQ(d.max_detections, 0);
  // Another profile with every one of those values set explicitly gives the same scans, bit for
  // bit: the profile acts only through these values, and the default draws what it always drew.
  std::map<std::string, rslam::ParamValue> explicit_old = kOldHuginValues;
  explicit_old["radar_profile"] = std::string("oculii_eagle");
  Simulator def(configFor({})), old(configFor(explicit_old));
  for (std::size_t k : {0u, 40u, 333u}) {
    const rslam::RadarCloud a = def.radarScan(k), b = old.radarScan(k);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.xyz_m[i], b.xyz_m[i]);
      ASSERT_EQ(a.doppler_mps[i], b.doppler_mps[i]);
      ASSERT_EQ(a.power_db[i], b.power_db[i]);
    }
  }
  // Pinned (kPinnedScan40*): the default's output must not move.
  const rslam::RadarCloud pin = def.radarScan(40);
  double sum_x = 0.0;
  for (const auto& p : pin.xyz_m) sum_x += p.x();
  EXPECT_EQ(pin.size(), kPinnedScan40Points);
  EXPECT_NEAR(sum_x, kPinnedScan40SumX_m, 1e-6);
}

TEST(RadarProfiles, UnknownProfileNamesTheKeyTheValueAndTheProfiles) {
  try {
    configFor({{"radar_profile", std::string("ars548")}});
    ADD_FAILURE() << "an unknown profile was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("radar_profile"), std::string::npos) << what;
    EXPECT_NE(what.find("'ars548'"), std::string::npos) << what;
    EXPECT_NE(what.find("hugin_a3, ti_iwr6843, oculii_eagle"), std::string::npos) << what;
  }
  // The schema lists the same profiles, so the runtime's validation names them too.
  const rslam::ParamSchema schema = simParamSchema();
  ASSERT_NE(schema.find("radar_profile"), nullptr);
  EXPECT_EQ(schema.find("radar_profile")->choices, radarProfileNames());
}

TEST(RadarProfiles, CacheKeyTellsProfilesApartAndResolvesExplicitValues) {
  const std::string identity = "library 0123\n";
  const rslam::Params def = paramsFor({});
  const std::string hugin = sequenceKeyText(def, 5, identity);
  const std::string ti = sequenceKeyText(paramsFor({{"radar_profile", std::string("ti_iwr6843")}}), 5, identity);
  const std::string eagle = sequenceKeyText(paramsFor({{"radar_profile", std::string("oculii_eagle")}}), 5, identity);
  EXPECT_NE(hugin, ti);
  EXPECT_NE(hugin, eagle);
  EXPECT_NE(ti, eagle);
  // The key holds the values in force, not the profile's name or the -1 placeholders: the default
  // reads as before (radar_rate_hz=10 ...), and the Hugin values set explicitly under another
  // profile are the same sequence, hence the same key.
  EXPECT_EQ(hugin.find("radar_profile"), std::string::npos) << hugin;
  EXPECT_NE(hugin.find("\nradar_rate_hz=10\n"), std::string::npos) << hugin;
  EXPECT_NE(hugin.find("\nradar_azimuth_fov_deg=100\n"), std::string::npos) << hugin;
  EXPECT_NE(ti.find("\nradar_rate_hz=10.24\n"), std::string::npos) << ti;
  std::map<std::string, rslam::ParamValue> explicit_old = kOldHuginValues;
  explicit_old["radar_profile"] = std::string("ti_iwr6843");
  // The TI profile also replaces the detection model's beam pattern and threshold.
  explicit_old["radar_beam_edge_loss_db"] = 0.0;
  explicit_old["radar_cfar_threshold_db"] = 0.0;
  EXPECT_EQ(sequenceKeyText(paramsFor(explicit_old), 5, identity), hugin);
}

TEST(RadarProfiles, TiProfileHasTheDocumentedFittedValues) {
  // docs/simulator.md, the profile table and "Fitted to the real recording indoors": a change to
  // any of these is a change to the documented profile.
  const RadarConfig ti = radarProfileConfig("ti_iwr6843");
  EXPECT_EQ(ti.azimuth_rays, 40);
  EXPECT_EQ(ti.elevation_rays, 40);
  EXPECT_EQ(ti.max_detections, 100);
  EXPECT_EQ(ti.range_cell_m, 0.0782);     // the bag's range step [B]
  EXPECT_EQ(ti.doppler_cell_mps, 0.125);  // the bag's Doppler step [B]
  EXPECT_EQ(ti.cell_max_detections, 3);   // the most points the bag has in one cell [B]
  EXPECT_EQ(ti.range_noise_m, 0.0226);    // the range step quantised
  EXPECT_EQ(ti.cfar_threshold_db, 6.0);   // the bag's lowest intensity [B]
  EXPECT_EQ(ti.report_snr, 1);
  EXPECT_EQ(ti.sensitivity_loss_db, kTiSensitivityLossDb);                   // fitted
  EXPECT_EQ(ti.beam_edge_loss_db, kTiBeamEdgeLossDb);                        // fitted
  EXPECT_NEAR(ti.azimuth_noise_rad, kTiAngleNoiseDeg * kDegToRad, 1e-15);    // fitted
  EXPECT_NEAR(ti.elevation_noise_rad, kTiAngleNoiseDeg * kDegToRad, 1e-15);  // fitted
  EXPECT_EQ(ti.range_loss_db_per_decade, 0.0);                               // fitted
  EXPECT_EQ(ti.ghost_probability, 0.15);                                     // fitted
  EXPECT_EQ(ti.clutter_fraction, 0.03);                                      // fitted
  // The other profiles have no cells, no sensitivity loss, no SNR output and no detector values of
  // their own.
  for (const char* name : {"hugin_a3", "oculii_eagle"}) {
    const RadarConfig c = radarProfileConfig(name);
    EXPECT_EQ(c.range_cell_m, 0.0) << name;
    EXPECT_EQ(c.doppler_cell_mps, 0.0) << name;
    EXPECT_EQ(c.cell_max_detections, 0) << name;
    EXPECT_EQ(c.sensitivity_loss_db, 0.0) << name;
    EXPECT_EQ(c.report_snr, 0) << name;
    EXPECT_EQ(c.cfar_threshold_db, 0.0) << name;
    EXPECT_EQ(c.beam_edge_loss_db, 0.0) << name;
    EXPECT_EQ(c.range_loss_db_per_decade, 20.0) << name;
  }
  // The TI's threshold and beam pattern are the sensor's: they replace either detection model's,
  // and explicit values still win.
  for (const char* model : {"independent", "radar_like"}) {
    const RadarConfig c =
        configFor({{"radar_profile", std::string("ti_iwr6843")}, {"radar_detection_model", std::string(model)}}).radar;
    EXPECT_EQ(c.cfar_threshold_db, 6.0) << model;
    EXPECT_EQ(c.beam_edge_loss_db, kTiBeamEdgeLossDb) << model;
    EXPECT_EQ(c.sensitivity_loss_db, kTiSensitivityLossDb) << model;
  }
  EXPECT_EQ(configFor({{"radar_detection_model", std::string("radar_like")}}).radar.cfar_threshold_db,
            radarDetectionModelConfig("radar_like").cfar_threshold_db);
  const RadarConfig set = configFor({{"radar_profile", std::string("ti_iwr6843")},
                                     {"radar_cfar_threshold_db", 9.0},
                                     {"radar_beam_edge_loss_db", 0.0},
                                     {"radar_range_cell_m", 0.0},
                                     {"radar_report_snr", std::int64_t{0}}})
                              .radar;
  EXPECT_EQ(set.cfar_threshold_db, 9.0);
  EXPECT_EQ(set.beam_edge_loss_db, 0.0);
  EXPECT_EQ(set.range_cell_m, 0.0);
  EXPECT_EQ(set.report_snr, 0);
  EXPECT_THROW(configFor({{"radar_report_snr", std::int64_t{2}}}), std::invalid_argument);
}

namespace {

// The TI profile with every reading noise off: the reported range, Doppler and power are the
// detector's own, so its cells can be checked from the output.
SimConfig noiseFreeTi(std::map<std::string, rslam::ParamValue> overrides = {}) {
  std::map<std::string, rslam::ParamValue> o{{"radar_profile", std::string("ti_iwr6843")},
                                             {"world", std::string("indoor")},  // the scene it was fitted in
                                             {"radar_range_noise_m", 0.0},
                                             {"radar_doppler_noise_mps", 0.0},
                                             {"radar_doppler_scale_error", 0.0},
                                             {"radar_power_noise_db", 0.0}};
  for (const auto& [k, v] : overrides) o[k] = v;
  return configFor(o);
}

}  // namespace

TEST(RadarProfiles, TiCellDetectorReportsAtMostItsDetectionsPerRangeDopplerCell) {
  // Without the budget, so that the 100 points per frame do not bound either.
  Simulator sim(noiseFreeTi({{"radar_max_detections", std::int64_t{0}}})),
      no_cells(noiseFreeTi({{"radar_max_detections", std::int64_t{0}}, {"radar_range_cell_m", 0.0}}));
  const RadarConfig& c = sim.config().radar;
  ASSERT_EQ(c.cell_max_detections, 3);
  std::size_t scans_fewer = 0, full_cells = 0;
  for (std::size_t k : {30u, 120u, 250u, 400u, 700u}) {
    const rslam::RadarCloud cloud = sim.radarScan(k);
    ASSERT_GT(cloud.size(), 3u) << "scan " << k;
    const std::vector<float>& range = cloud.extra.at("range");
    // Cells from the reported (noise-free) range and Doppler; a value within 1e-4 of a cell's edge
    // may round either way, so such points are left out.
    std::map<std::pair<long, long>, int> count;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const double r = range[i] / c.range_cell_m, d = cloud.doppler_mps[i] / c.doppler_cell_mps + 0.5;
      if (std::abs(r - std::round(r)) < 1e-4 || std::abs(d - std::round(d)) < 1e-4) continue;
      ++count[{static_cast<long>(std::floor(r)), static_cast<long>(std::floor(d))}];
    }
    for (const auto& [cell, n] : count) {
      ASSERT_LE(n, c.cell_max_detections) << "scan " << k << ": cell (" << cell.first << ", " << cell.second << ")";
      if (n == c.cell_max_detections) ++full_cells;
    }
    if (no_cells.radarScan(k).size() > cloud.size()) ++scans_fewer;
  }
  EXPECT_GT(full_cells, 0u);   // the limit is reached, so it is what bounds these cells
  EXPECT_EQ(scans_fewer, 5u);  // the cells, not the rays, set the yield
}

TEST(RadarProfiles, TiReportsTheSnrAboveTheNoiseFloorAndNothingBelowTheThreshold) {
  Simulator snr(noiseFreeTi()), raw(noiseFreeTi({{"radar_report_snr", std::int64_t{0}}}));
  const RadarConfig& c = snr.config().radar;
  for (std::size_t k : {50u, 300u}) {
    const rslam::RadarCloud a = snr.radarScan(k), b = raw.radarScan(k);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 3u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a.xyz_m[i], b.xyz_m[i]);  // the same detections, only the power's reference moves
      EXPECT_NEAR(a.power_db[i], b.power_db[i] - c.noise_floor_db, 1e-4);
      EXPECT_GE(a.power_db[i], c.cfar_threshold_db - 1e-4);  // the threshold, on the SNR
    }
  }
}
