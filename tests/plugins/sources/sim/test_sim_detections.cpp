// Radar-like detections (`radar_detection_model`, docs/simulator.md "Radar-like detections"): the
// default is the simulator as it was; persistent patches are seen again in the next scan more
// often than independent rays and glints flicker; Swerling power has the heavier tail it should;
// clutter power falls with range and angle and overlaps the targets'; the CFAR-like threshold acts
// before the budget; a scan depends only on (seed, index), whatever the order or thread; the
// switch resolves to its documented values and explicit values win. Real simulator, small world.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "rslam/sim/params.hpp"
#include "rslam/sim/radar_profile.hpp"
#include "rslam/sim/sequence_cache.hpp"
#include "rslam/sim/simulator.hpp"

using namespace rslam::sim;

namespace {

using Overrides = std::map<std::string, rslam::ParamValue>;

rslam::Params paramsFor(const Overrides& overrides) {
  rslam::Params p = simDefaultParams();
  p.set("world", std::string("small"));
  p.set("seed", std::int64_t{5});
  for (const auto& [k, v] : overrides) {
    if (!p.has(k)) throw std::logic_error("unknown parameter " + k);
    p.set(k, v);
  }
  return p;
}

SimConfig configFor(const Overrides& overrides) { return simConfigFromParams(paramsFor(overrides), 0); }

Overrides with(Overrides base, const Overrides& more) {
  for (const auto& [k, v] : more) base[k] = v;
  return base;
}

// The independent model's values of every radar-like parameter, set explicitly.
const Overrides kIndependentValues{{"radar_patch_size_m", 0.5},
                                   {"radar_patch_persistence", 0.0},
                                   {"radar_glint_fraction", 0.0},
                                   {"radar_glint_persistence", 0.0},
                                   {"radar_beam_edge_loss_db", 0.0},
                                   {"radar_clutter_range_loss_db_per_decade", 0.0},
                                   {"radar_clutter_reference_range_m", 1.0},
                                   {"radar_clutter_power_spread_db", 0.0},
                                   {"radar_cfar_threshold_db", 0.0},
                                   {"radar_power_fluctuation", std::string("none")}};

// No measurement noise: a point is its ray's noise-free hit, so clouds can be compared as sets.
const Overrides kNoiseFree{{"radar_range_noise_m", 0.0},
                           {"radar_azimuth_noise_deg", 0.0},
                           {"radar_elevation_noise_deg", 0.0},
                           {"radar_doppler_noise_mps", 0.0},
                           {"radar_power_noise_db", 0.0}};

// Scan 40 of the small world, seed 5, default configuration (tests/plugins/sources/sim/
// test_sim_profiles.cpp pins the same scan): the simulator before detection models.
constexpr std::size_t kPinnedScan40Points = 7348;
constexpr double kPinnedScan40SumX_m = 88555.254103541374;

void expectSameScan(const rslam::RadarCloud& a, const rslam::RadarCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.xyz_m[i], b.xyz_m[i]) << "point " << i;
    ASSERT_EQ(a.doppler_mps[i], b.doppler_mps[i]) << "point " << i;
    ASSERT_EQ(a.power_db[i], b.power_db[i]) << "point " << i;
  }
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

double kurtosis(const std::vector<double>& v) {
  const double m = mean(v);
  double m2 = 0.0, m4 = 0.0;
  for (double x : v) {
    m2 += (x - m) * (x - m);
    m4 += (x - m) * (x - m) * (x - m) * (x - m);
  }
  m2 /= static_cast<double>(v.size());
  m4 /= static_cast<double>(v.size());
  return m4 / (m2 * m2);
}

// Overlap coefficient of two samples' distributions (1 dB bins): the probability mass they share.
double overlap(const std::vector<double>& a, const std::vector<double>& b) {
  std::map<long, double> ha, hb;
  for (double x : a) ha[std::lround(std::floor(x))] += 1.0 / static_cast<double>(a.size());
  for (double x : b) hb[std::lround(std::floor(x))] += 1.0 / static_cast<double>(b.size());
  double shared = 0.0;
  for (const auto& [bin, pa] : ha)
    if (hb.count(bin)) shared += std::min(pa, hb[bin]);
  return shared;
}

// Persistence over consecutive scans, from the hits' patches (ScanTruth::hit_patch_ids).
struct Persistence {
  double rays_after_detected = 0.0;  // detection rate of rays whose patch was detected the scan before
  double rays_after_missed = 0.0;    // ... whose patch was hit but not detected the scan before
  double patches_again = 0.0;        // share of patches detected in k, hit in k + 1, also detected there
  double detection_rate = 0.0;       // of all hits
};

Persistence measurePersistence(const Overrides& overrides, std::size_t first, std::size_t scans) {
  Simulator sim(configFor(overrides));
  std::vector<std::unordered_map<std::uint64_t, bool>> patch_detected(scans);  // per scan: patch -> any ray detected
  std::vector<ScanTruth> truths(scans);
  for (std::size_t s = 0; s < scans; ++s) {
    sim.radarScan(first + s, &truths[s]);
    const ScanTruth& t = truths[s];
    for (std::size_t i = 0; i < t.hit_patch_ids.size(); ++i) {
      bool& d = patch_detected[s][t.hit_patch_ids[i]];
      d = d || t.hit_detected[i];
    }
  }
  double after_det = 0, after_det_n = 0, after_miss = 0, after_miss_n = 0, again = 0, again_n = 0, det = 0, hits = 0;
  for (std::size_t s = 0; s + 1 < scans; ++s) {
    const ScanTruth& next = truths[s + 1];
    for (std::size_t i = 0; i < next.hit_patch_ids.size(); ++i) {
      const auto before = patch_detected[s].find(next.hit_patch_ids[i]);
      if (before == patch_detected[s].end()) continue;
      (before->second ? after_det : after_miss) += next.hit_detected[i];
      (before->second ? after_det_n : after_miss_n) += 1;
    }
    for (const auto& [patch, detected] : patch_detected[s]) {
      const auto after = patch_detected[s + 1].find(patch);
      if (!detected || after == patch_detected[s + 1].end()) continue;
      again += after->second;
      again_n += 1;
    }
  }
  for (const ScanTruth& t : truths)
    for (auto d : t.hit_detected) {
      det += d;
      hits += 1;
    }
  return {after_det / after_det_n, after_miss / after_miss_n, again / again_n, det / hits};
}

}  // namespace

TEST(RadarDetections, DefaultIsTheIndependentModelAndLeavesScansUnchanged) {
  const rslam::Params defaults = simDefaultParams();
  EXPECT_EQ(defaults.getString("radar_detection_model"), "independent");
  EXPECT_EQ(defaults.getString("radar_power_fluctuation"), "auto");
  const RadarConfig d = configFor({}).radar;
  EXPECT_EQ(d.patch_persistence, 0.0);
  EXPECT_EQ(d.glint_fraction, 0.0);
  EXPECT_EQ(d.power_fluctuation, PowerFluctuation::None);
  EXPECT_EQ(d.beam_edge_loss_db, 0.0);
  EXPECT_EQ(d.clutter_range_loss_db_per_decade, 0.0);
  EXPECT_EQ(d.clutter_power_spread_db, 0.0);
  EXPECT_EQ(d.cfar_threshold_db, 0.0);
  // The pinned scan from before detection models.
  Simulator def(configFor({}));
  const rslam::RadarCloud pin = def.radarScan(40);
  double sum_x = 0.0;
  for (const auto& p : pin.xyz_m) sum_x += p.x();
  EXPECT_EQ(pin.size(), kPinnedScan40Points);
  EXPECT_NEAR(sum_x, kPinnedScan40SumX_m, 1e-6);
  // The independent values set explicitly, and asking for the truth, change nothing, bit for bit.
  Simulator same(configFor(with(kIndependentValues, {{"radar_detection_model", std::string("independent")}})));
  for (std::size_t k : {0u, 40u, 333u}) {
    SCOPED_TRACE(k);
    ScanTruth truth;
    expectSameScan(def.radarScan(k), same.radarScan(k));
    expectSameScan(def.radarScan(k), def.radarScan(k, &truth));
    EXPECT_EQ(truth.hit_patch_ids.size(), truth.hits);
  }
}

TEST(RadarDetections, PatchesPersistFromScanToScanAndGlintsFlicker) {
  // Rays whose patch was detected in the scan before are detected again far more often than rays
  // whose patch was missed; independently drawn rays show almost no such memory.
  const Persistence indep = measurePersistence({}, 200, 30);
  const Persistence persist = measurePersistence({{"radar_patch_persistence", 0.8}}, 200, 30);
  const Persistence glints =
      measurePersistence({{"radar_patch_persistence", 0.8}, {"radar_glint_fraction", 1.0}}, 200, 30);
  const Persistence like = measurePersistence({{"radar_detection_model", std::string("radar_like")}}, 200, 30);
  for (const auto& [name, m] : std::map<std::string, Persistence>{
           {"independent", indep}, {"persistence 0.8", persist}, {"all glints", glints}, {"radar_like", like}})
    std::printf("%-16s after detected %.3f after missed %.3f patches again %.3f detection rate %.3f\n", name.c_str(),
                m.rays_after_detected, m.rays_after_missed, m.patches_again, m.detection_rate);
  const double lift_indep = indep.rays_after_detected - indep.rays_after_missed;
  const double lift_persist = persist.rays_after_detected - persist.rays_after_missed;
  EXPECT_GT(lift_persist, lift_indep + 0.3);
  EXPECT_GT(persist.patches_again, indep.patches_again);
  EXPECT_GT(like.rays_after_detected - like.rays_after_missed, lift_indep + 0.2);
  // Glints (here every patch) redraw their state every scan: no more memory than independent rays.
  EXPECT_LT(glints.rays_after_detected - glints.rays_after_missed, lift_indep + 0.05);
  // The share of hits detected is the rays' detection probability in every model.
  EXPECT_NEAR(persist.detection_rate, indep.detection_rate, 0.04);
  EXPECT_NEAR(glints.detection_rate, indep.detection_rate, 0.04);
}

TEST(RadarDetections, SwerlingFluctuationHasTheHeavierTailItShould) {
  // Power fluctuation alone draws nothing from the scan's stream: the same points in the same
  // order, only their power moved by the patch's fluctuation.
  Simulator none(configFor({})), sw1(configFor({{"radar_power_fluctuation", std::string("swerling1")}})),
      sw3(configFor({{"radar_power_fluctuation", std::string("swerling3")}}));
  std::vector<double> d1, d3, lin_none, lin_sw1;
  for (std::size_t k = 100; k < 400; k += 60) {
    ScanTruth truth;
    const rslam::RadarCloud a = none.radarScan(k, &truth), b = sw1.radarScan(k), c = sw3.radarScan(k);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), c.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.xyz_m[i], b.xyz_m[i]);
      if (truth.labels[i] != PointLabel::Static) continue;
      d1.push_back(b.power_db[i] - a.power_db[i]);
      d3.push_back(c.power_db[i] - a.power_db[i]);
      lin_none.push_back(std::pow(10.0, a.power_db[i] / 10.0));
      lin_sw1.push_back(std::pow(10.0, b.power_db[i] / 10.0));
    }
  }
  std::vector<double> lin1, lin3;
  for (double x : d1) lin1.push_back(std::pow(10.0, x / 10.0));
  for (double x : d3) lin3.push_back(std::pow(10.0, x / 10.0));
  std::printf("swerling1: mean %.3f, sd %.2f dB; swerling3: mean %.3f, sd %.2f dB\n", mean(lin1), stddev(d1),
              mean(lin3), stddev(d3));
  std::printf("static power p99 - p50: none %.2f dB, swerling1 %.2f dB; linear kurtosis none %.1f swerling1 %.1f\n",
              10 * std::log10(quantile(lin_none, 0.99) / quantile(lin_none, 0.5)),
              10 * std::log10(quantile(lin_sw1, 0.99) / quantile(lin_sw1, 0.5)), kurtosis(lin_none), kurtosis(lin_sw1));
  // Mean 1 in the linear domain (patches are shared by many rays, so the sample is clumped).
  EXPECT_NEAR(mean(lin1), 1.0, 0.1);
  EXPECT_NEAR(mean(lin3), 1.0, 0.1);
  // In dB, 10 log10 of an exponential has sigma 5.57 dB, of chi-square-4 / 4 3.49 dB.
  EXPECT_NEAR(stddev(d1), 5.57, 0.5);
  EXPECT_NEAR(stddev(d3), 3.49, 0.4);
  // Deep fades: P(X < 0.1) = 1 - exp(-0.1) = 0.095 for Swerling I.
  EXPECT_NEAR(static_cast<double>(std::count_if(d1.begin(), d1.end(), [](double x) { return x < -10.0; })) /
                  static_cast<double>(d1.size()),
              0.095, 0.03);
  // And the reported power's upper tail is heavier than with Gaussian dB noise alone.
  EXPECT_GT(quantile(lin_sw1, 0.99) / quantile(lin_sw1, 0.5), 1.5 * quantile(lin_none, 0.99) / quantile(lin_none, 0.5));
  EXPECT_GT(kurtosis(lin_sw1), kurtosis(lin_none));
}

TEST(RadarDetections, ClutterPowerFallsWithRangeAndAngleAndOverlapsTargets) {
  struct Powers {
    std::vector<double> clutter, targets, near, far, centre, edge;
  };
  const auto collect = [](const Overrides& o) {
    Simulator sim(configFor(o));
    const RadarConfig& c = sim.config().radar;
    Powers p;
    for (std::size_t k = 100; k < 1300; k += 40) {
      ScanTruth truth;
      const rslam::RadarCloud cloud = sim.radarScan(k, &truth);
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const double pw = cloud.power_db[i];
        if (truth.labels[i] != PointLabel::Clutter) {
          if (truth.labels[i] == PointLabel::Static) p.targets.push_back(pw);
          continue;
        }
        p.clutter.push_back(pw);
        const double r = truth.true_range_m[i];
        const Eigen::Vector3f& x = cloud.xyz_m[i];
        const double az = std::abs(std::atan2(x.y(), x.x())) / (0.5 * c.azimuth_fov_rad);
        if (r < 5.0) p.near.push_back(pw);
        if (r > 20.0) p.far.push_back(pw);
        if (r > 10.0 && r < 20.0 && az < 0.3) p.centre.push_back(pw);
        if (r > 10.0 && r < 20.0 && az > 0.8) p.edge.push_back(pw);
      }
    }
    return p;
  };
  const Powers indep = collect({});
  const Powers like = collect({{"radar_detection_model", std::string("radar_like")}});
  const Powers law = collect({{"radar_detection_model", std::string("radar_like")}, {"radar_cfar_threshold_db", 0.0}});
  const double ov_indep = overlap(indep.clutter, indep.targets), ov_like = overlap(like.clutter, like.targets);
  std::printf("clutter/target overlap: independent %.3f (clutter sd %.2f dB), radar_like %.3f (sd %.2f dB)\n", ov_indep,
              stddev(indep.clutter), ov_like, stddev(like.clutter));
  std::printf("radar_like clutter without threshold: median near %.1f far %.1f dB; centre %.1f edge %.1f dB\n",
              quantile(law.near, 0.5), quantile(law.far, 0.5), quantile(law.centre, 0.5), quantile(law.edge, 0.5));
  EXPECT_LT(ov_indep, 0.3);  // the narrow 18 dB spike
  EXPECT_GT(ov_like, 0.55);
  EXPECT_GT(ov_like, ov_indep + 0.3);
  // Independent clutter has one power wherever it is; radar-like clutter falls with range (20 dB
  // per decade from < 5 m to > 20 m: over 12 dB between the medians) and towards the edge of the
  // field of view (3 dB at the edge: the medians differ by over 1.5 dB).
  EXPECT_NEAR(quantile(indep.near, 0.5), quantile(indep.far, 0.5), 0.5);
  EXPECT_GT(quantile(law.near, 0.5) - quantile(law.far, 0.5), 12.0);
  EXPECT_GT(quantile(law.centre, 0.5) - quantile(law.edge, 0.5), 1.5);
}

TEST(RadarDetections, ThresholdDropsWeakEchoesBeforeTheBudget) {
  const Overrides base =
      with(kNoiseFree, {{"radar_power_fluctuation", std::string("swerling1")}, {"radar_noise_floor_db", 0.0}});
  Simulator all(configFor(base)), thr(configFor(with(base, {{"radar_cfar_threshold_db", 10.0}}))),
      thr_floor(configFor(with(base, {{"radar_cfar_threshold_db", 6.0}, {"radar_noise_floor_db", 4.0}}))),
      both(configFor(with(base, {{"radar_cfar_threshold_db", 10.0}, {"radar_max_detections", std::int64_t{1500}}}))),
      roomy(configFor(with(base, {{"radar_cfar_threshold_db", 10.0}, {"radar_max_detections", std::int64_t{90000}}})));
  for (std::size_t k : {60u, 500u}) {
    SCOPED_TRACE(k);
    ScanTruth truth;
    const rslam::RadarCloud a = all.radarScan(k), t = thr.radarScan(k, &truth), b = both.radarScan(k),
                            f = thr_floor.radarScan(k);
    ASSERT_LT(t.size(), a.size());
    ASSERT_GT(t.size(), 1500u);
    EXPECT_EQ(f.size(), t.size());  // the threshold counts from the noise floor
    // Everything kept is at least 10 dB above the floor (clutter keeps its 1 dB reading noise).
    for (std::size_t i = 0; i < t.size(); ++i)
      EXPECT_GE(t.power_db[i], truth.labels[i] == PointLabel::Clutter ? 10.0 - 6.0 : 10.0 - 1e-4) << "point " << i;
    // The budget keeps the strongest of what passed the threshold: a subset, none weaker than any
    // point it dropped.
    ASSERT_EQ(b.size(), 1500u);
    std::set<std::tuple<float, float, float>> passed;
    for (const auto& p : t.xyz_m) passed.insert({p.x(), p.y(), p.z()});
    std::set<std::tuple<float, float, float>> kept;
    float weakest_kept = 1e9f;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const auto key = std::make_tuple(b.xyz_m[i].x(), b.xyz_m[i].y(), b.xyz_m[i].z());
      EXPECT_TRUE(passed.count(key)) << "point " << i << " did not pass the threshold";
      kept.insert(key);
      weakest_kept = std::min(weakest_kept, b.power_db[i]);
    }
    for (std::size_t i = 0; i < t.size(); ++i)
      if (!kept.count({t.xyz_m[i].x(), t.xyz_m[i].y(), t.xyz_m[i].z()})) {
        EXPECT_LE(t.power_db[i], weakest_kept + 1.5f)
            << "a dropped point is stronger than a kept one";  // clutter noise
      }
    // A budget larger than what passed keeps all of it and brings nothing weak back.
    EXPECT_EQ(roomy.radarScan(k).size(), t.size());
  }
}

TEST(RadarDetections, ScansDependOnlyOnSeedAndIndexWhateverTheOrderOrThread) {
  const Overrides like{{"radar_detection_model", std::string("radar_like")}};
  Simulator a(configFor(like)), b(configFor(like)), other(configFor(with(like, {{"seed", std::int64_t{6}}})));
  std::map<std::size_t, rslam::RadarCloud> fwd, back;
  for (std::size_t k : {49u, 50u, 51u, 700u}) fwd[k] = a.radarScan(k);
  for (std::size_t k : {700u, 51u, 50u, 49u}) back[k] = b.radarScan(k);
  for (const auto& [k, cloud] : fwd) {
    SCOPED_TRACE(k);
    expectSameScan(cloud, back[k]);
  }
  // Another simulator in another thread, while this one simulates too.
  rslam::RadarCloud threaded, here;
  std::thread worker([&] {
    Simulator c(configFor(like));
    threaded = c.radarScan(50);
  });
  here = a.radarScan(51);
  worker.join();
  expectSameScan(threaded, fwd[50]);
  expectSameScan(here, fwd[51]);
  const rslam::RadarCloud o = other.radarScan(50);
  EXPECT_FALSE(o.size() == fwd[50].size() && o.xyz_m == fwd[50].xyz_m);
}

TEST(RadarDetections, ModelSwitchResolvesToItsValuesAndExplicitValuesWin) {
  const RadarConfig m = radarDetectionModelConfig("radar_like");
  const RadarConfig like = configFor({{"radar_detection_model", std::string("radar_like")}}).radar;
  EXPECT_EQ(like.patch_size_m, m.patch_size_m);
  EXPECT_EQ(like.patch_persistence, m.patch_persistence);
  EXPECT_EQ(like.glint_fraction, m.glint_fraction);
  EXPECT_EQ(like.glint_persistence, m.glint_persistence);
  EXPECT_EQ(like.power_fluctuation, PowerFluctuation::Swerling1);
  EXPECT_EQ(like.beam_edge_loss_db, m.beam_edge_loss_db);
  EXPECT_EQ(like.clutter_range_loss_db_per_decade, m.clutter_range_loss_db_per_decade);
  EXPECT_EQ(like.clutter_reference_range_m, m.clutter_reference_range_m);
  EXPECT_EQ(like.clutter_power_spread_db, m.clutter_power_spread_db);
  EXPECT_EQ(like.cfar_threshold_db, m.cfar_threshold_db);
  EXPECT_GT(like.patch_persistence, 0.0);
  EXPECT_GT(like.cfar_threshold_db, 0.0);
  // The model is independent of the profile: the TI profile's values stay, and the TI's own
  // threshold and beam pattern (the sensor's) replace the model's; the patches are the model's.
  const RadarConfig ti =
      configFor({{"radar_detection_model", std::string("radar_like")}, {"radar_profile", std::string("ti_iwr6843")}})
          .radar;
  EXPECT_EQ(ti.max_detections, 100);
  EXPECT_EQ(ti.patch_persistence, m.patch_persistence);
  EXPECT_EQ(ti.cfar_threshold_db, radarProfileConfig("ti_iwr6843").cfar_threshold_db);
  EXPECT_NE(ti.cfar_threshold_db, m.cfar_threshold_db);
  EXPECT_EQ(ti.beam_edge_loss_db, radarProfileConfig("ti_iwr6843").beam_edge_loss_db);
  // Explicit values win, under either model.
  const RadarConfig set = configFor({{"radar_detection_model", std::string("radar_like")},
                                     {"radar_patch_persistence", 0.5},
                                     {"radar_power_fluctuation", std::string("swerling3")},
                                     {"radar_cfar_threshold_db", 0.0}})
                              .radar;
  EXPECT_EQ(set.patch_persistence, 0.5);
  EXPECT_EQ(set.power_fluctuation, PowerFluctuation::Swerling3);
  EXPECT_EQ(set.cfar_threshold_db, 0.0);
  EXPECT_EQ(set.glint_fraction, m.glint_fraction);
  EXPECT_EQ(configFor({{"radar_glint_fraction", 0.3}}).radar.glint_fraction, 0.3);
  // Errors name the key.
  try {
    configFor({{"radar_patch_persistence", 1.5}});
    ADD_FAILURE() << "radar_patch_persistence = 1.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radar_patch_persistence"), std::string::npos) << e.what();
  }
  try {
    configFor({{"radar_detection_model", std::string("swerling")}});
    ADD_FAILURE() << "an unknown detection model was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("radar_detection_model"), std::string::npos) << what;
    EXPECT_NE(what.find("independent, radar_like"), std::string::npos) << what;
  }
  // The cache key holds the values in force: the model and the same values set explicitly are
  // one sequence; the two models are two.
  const std::string identity = "library 0123\n";
  const std::string key_like =
      sequenceKeyText(paramsFor({{"radar_detection_model", std::string("radar_like")}}), 5, identity);
  const std::string key_indep = sequenceKeyText(paramsFor({}), 5, identity);
  const Overrides explicit_like{{"radar_patch_size_m", m.patch_size_m},
                                {"radar_patch_persistence", m.patch_persistence},
                                {"radar_glint_fraction", m.glint_fraction},
                                {"radar_glint_persistence", m.glint_persistence},
                                {"radar_beam_edge_loss_db", m.beam_edge_loss_db},
                                {"radar_clutter_range_loss_db_per_decade", m.clutter_range_loss_db_per_decade},
                                {"radar_clutter_reference_range_m", m.clutter_reference_range_m},
                                {"radar_clutter_power_spread_db", m.clutter_power_spread_db},
                                {"radar_cfar_threshold_db", m.cfar_threshold_db},
                                {"radar_power_fluctuation", std::string("swerling1")}};
  EXPECT_NE(key_like, key_indep);
  EXPECT_EQ(sequenceKeyText(paramsFor(explicit_like), 5, identity), key_like);
  EXPECT_EQ(key_indep.find("radar_detection_model"), std::string::npos) << key_indep;
  EXPECT_NE(key_indep.find("\nradar_patch_persistence=0\n"), std::string::npos) << key_indep;
}
