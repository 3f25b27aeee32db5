#include "rslam/sim/params.hpp"

#include <stdexcept>

namespace rslam::sim {

namespace {

template <typename V>
void visitWorldParams(WorldConfig& w, V& v) {
  v.num("route_length_scale", w.route_length_scale, "",
        "Scales all route lengths (loop perimeter, tunnel lengths); densities, widths and sensors are unchanged.", 0.05,
        10.0);
  v.integer("laps", w.laps, "",
            "Forest/small: times the loop is driven (same direction). Mine: 1 = outer loop, 2 = plus the return leg "
            "with opposite-direction revisits, >2 = extra outer loops.",
            1, 20);
  v.deg("world_yaw_deg", w.world_yaw_rad,
        "Rotates the whole world and route about the vertical axis (nothing should depend on it).", -360.0, 360.0);
  v.num("forest_loop_length_m", w.forest_loop_length_m, "m", "Perimeter of the forest loop.", 50.0, 20000.0);
  v.num("small_loop_length_m", w.small_loop_length_m, "m", "Perimeter of the small test loop.", 20.0, 2000.0);
  v.num("tree_density_per_m2", w.tree_density_per_m2, "1/m^2", "Tree trunks per square metre off the track.", 0.0, 1.0);
  v.num("trunk_radius_min_m", w.trunk_radius_min_m, "m", "Smallest trunk radius.", 0.02, 2.0);
  v.num("trunk_radius_max_m", w.trunk_radius_max_m, "m", "Largest trunk radius.", 0.02, 2.0);
  v.num("track_width_m", w.track_width_m, "m", "Width of the forest track kept clear of trunks, rocks and undergrowth.",
        1.0, 20.0);
  v.num("rock_density_per_m2", w.rock_density_per_m2, "1/m^2", "Rocks per square metre.", 0.0, 1.0);
  v.num("undergrowth_density_per_m2", w.undergrowth_density_per_m2, "1/m^2",
        "Bushes/undergrowth scatterers per square metre.", 0.0, 2.0);
  v.num("forest_extent_m", w.forest_extent_m, "m", "Geometry is generated up to this distance from the route.", 10.0,
        500.0);
  v.num("ground_cell_m", w.ground_cell_m, "m", "Grid size of the ground mesh.", 0.2, 5.0);
  v.num("hill_amplitude_m", w.hill_amplitude_m, "m", "Amplitude of the rolling terrain (forest).", 0.0, 50.0);
  v.num("hill_wavelength_m", w.hill_wavelength_m, "m", "Feature size of the rolling terrain.", 5.0, 1000.0);
  v.num("bump_amplitude_m", w.bump_amplitude_m, "m", "Amplitude of the small bumps that shake roll and pitch.", 0.0,
        1.0);
  v.num("bump_wavelength_m", w.bump_wavelength_m, "m", "Feature size of the bumps.", 0.5, 20.0);
  v.num("ground_roughness_m", w.ground_roughness_m, "m",
        "RMS per-vertex roughness of the ground seen by the radar (not by the wheels).", 0.0, 1.0);
  v.num("mine_drift_length_m", w.mine_drift_length_m, "m",
        "Length of each long drift section between main junctions (uniform tunnel).", 20.0, 5000.0);
  v.num("mine_crosscut_length_m", w.mine_crosscut_length_m, "m",
        "Length of the ramped cross-cuts between the two drifts.", 20.0, 5000.0);
  v.num("tunnel_width_min_m", w.tunnel_width_min_m, "m", "Smallest tunnel width (drawn per tunnel).", 2.0, 20.0);
  v.num("tunnel_width_max_m", w.tunnel_width_max_m, "m", "Largest tunnel width.", 2.0, 20.0);
  v.num("tunnel_height_min_m", w.tunnel_height_min_m, "m", "Smallest tunnel height.", 2.5, 20.0);
  v.num("tunnel_height_max_m", w.tunnel_height_max_m, "m", "Largest tunnel height.", 2.5, 20.0);
  v.num("wall_roughness_m", w.wall_roughness_m, "m", "Peak displacement of the rough tunnel walls.", 0.0, 1.0);
  v.num("mine_ramp_rise_m", w.mine_ramp_rise_m, "m", "Height gained along each cross-cut ramp.", 0.0, 50.0);
  v.num("mine_meander_m", w.mine_meander_m, "m", "Lateral bend amplitude of the drifts.", 0.0, 50.0);
  v.num("mine_fixture_spacing_m", w.mine_fixture_spacing_m, "m",
        "Mean spacing of wall fixtures (cabinets, niches); 0 disables them.", 0.0, 10000.0);
  v.num("tunnel_ring_spacing_m", w.tunnel_ring_spacing_m, "m", "Mesh resolution along the tunnels.", 0.1, 5.0);
  v.integer("moving_objects", w.moving_objects, "",
            "People (forest) or vehicles and people (mine) moving back and forth along the route.", 0, 100);
}

template <typename V>
void visitVehicleParams(VehicleConfig& ve, V& v) {
  v.num("cruise_speed_mps", ve.cruise_speed_mps, "m/s", "Nominal driving speed.", 0.1, 20.0);
  v.num("speed_variation_mps", ve.speed_variation_mps, "m/s", "Slow variation of the cruise speed along the route.",
        0.0, 10.0);
  v.num("min_speed_mps", ve.min_speed_mps, "m/s", "Lower clamp of the cruise speed (curves may be slower).", 0.05,
        20.0);
  v.num("max_speed_mps", ve.max_speed_mps, "m/s", "Upper clamp of the cruise speed.", 0.1, 30.0);
  v.num("max_longitudinal_accel_mps2", ve.max_longitudinal_accel_mps2, "m/s^2", "Acceleration and braking limit.", 0.01,
        10.0);
  v.num("max_lateral_accel_mps2", ve.max_lateral_accel_mps2, "m/s^2",
        "Lateral acceleration limit that slows the vehicle in curves.", 0.01, 10.0);
  v.num("lateral_wander_m", ve.lateral_wander_m, "m", "Amplitude of the slow weaving around the route centre line.",
        0.0, 5.0);
  v.num("wheelbase_m", ve.wheelbase_m, "m", "Distance between front and rear wheel contacts (pitch from terrain).", 0.1,
        10.0);
  v.num("track_m", ve.track_m, "m", "Distance between left and right wheel contacts (roll from terrain).", 0.1, 10.0);
  v.num("start_still_s", ve.start_still_s, "s", "Standstill before driving off.", 0.0, 600.0);
  v.num("end_still_s", ve.end_still_s, "s", "Standstill after arriving.", 0.0, 600.0);
  v.num("corner_smoothing_m", ve.corner_smoothing_m, "m", "How much the driver cuts corners at junctions.", 0.5, 50.0);
}

template <typename V>
void visitRadarParams(RadarConfig& r, V& v) {
  v.num("radar_rate_hz", r.rate_hz, "Hz", "4D radar scan rate.", 0.5, 100.0);
  v.deg("radar_azimuth_fov_deg", r.azimuth_fov_rad, "Total azimuth field of view (±half).", 1.0, 360.0);
  v.deg("radar_elevation_fov_deg", r.elevation_fov_rad, "Total elevation field of view (±half).", 1.0, 180.0);
  v.num("radar_min_range_m", r.min_range_m, "m", "Closest detectable range.", 0.0, 100.0);
  v.num("radar_max_range_m", r.max_range_m, "m", "Farthest detectable range (short-range profile).", 1.0, 1000.0);
  v.integer("radar_azimuth_rays", r.azimuth_rays, "", "Rays across azimuth per scan (the point density).", 1, 4096);
  v.integer("radar_elevation_rays", r.elevation_rays, "", "Rays across elevation per scan.", 1, 1024);
  v.num("radar_range_noise_m", r.range_noise_m, "m", "Range noise sigma.", 0.0, 10.0);
  v.deg("radar_azimuth_noise_deg", r.azimuth_noise_rad, "Azimuth noise sigma.", 0.0, 30.0);
  v.deg("radar_elevation_noise_deg", r.elevation_noise_rad, "Elevation noise sigma.", 0.0, 30.0);
  v.num("radar_doppler_noise_mps", r.doppler_noise_mps, "m/s", "Doppler noise sigma.", 0.0, 10.0);
  v.num("radar_detection_probability", r.detection_probability, "",
        "Detection probability at normal incidence and short range.", 0.0, 1.0);
  v.num("radar_detection_incidence_exponent", r.detection_incidence_exponent, "",
        "pd *= cos(incidence)^e on hard surfaces.", 0.0, 10.0);
  v.num("radar_detection_ground_incidence_exponent", r.detection_ground_incidence_exponent, "",
        "pd *= cos(incidence)^e on ground and vegetation (diffuse scatterers).", 0.0, 10.0);
  v.num("radar_detection_range_falloff", r.detection_range_falloff, "", "pd *= 1 - falloff * (range / max_range)^2.",
        0.0, 1.0);
  v.num("radar_power_noise_db", r.power_noise_db, "dB", "Power noise sigma (fluctuating RCS).", 0.0, 30.0);
  v.num("radar_range_loss_db_per_decade", r.range_loss_db_per_decade, "dB", "Power loss per tenfold range.", 0.0, 60.0);
  v.num("radar_power_incidence_exponent", r.power_incidence_exponent, "",
        "Power += 10 e log10(cos(incidence)) on hard surfaces.", 0.0, 10.0);
  v.num("radar_power_ground_incidence_exponent", r.power_ground_incidence_exponent, "",
        "Same on ground and vegetation.", 0.0, 10.0);
  v.num("radar_power_ground_db", r.power_ground_db, "dB",
        "Return power of ground at 1 m, normal incidence (as strong as other targets).", -50.0, 150.0);
  v.num("radar_power_trunk_db", r.power_trunk_db, "dB", "Return power of tree trunks.", -50.0, 150.0);
  v.num("radar_power_rock_db", r.power_rock_db, "dB", "Return power of rocks.", -50.0, 150.0);
  v.num("radar_power_vegetation_db", r.power_vegetation_db, "dB", "Return power of undergrowth.", -50.0, 150.0);
  v.num("radar_power_wall_db", r.power_wall_db, "dB", "Return power of tunnel walls.", -50.0, 150.0);
  v.num("radar_power_fixture_db", r.power_fixture_db, "dB", "Return power of wall fixtures (metal cabinets).", -50.0,
        150.0);
  v.num("radar_power_vehicle_db", r.power_vehicle_db, "dB", "Return power of vehicles.", -50.0, 150.0);
  v.num("radar_power_person_db", r.power_person_db, "dB", "Return power of people.", -50.0, 150.0);
  v.num("radar_ghost_probability", r.ghost_probability, "",
        "Probability that a detection's specular bounce (traced) produces a multipath ghost behind the surface.", 0.0,
        1.0);
  v.num("radar_ghost_loss_db", r.ghost_loss_db, "dB", "Extra loss of a multipath ghost.", 0.0, 60.0);
  v.num("radar_ghost_doppler_spread_mps", r.ghost_doppler_spread_mps, "m/s",
        "Sigma of extra Doppler spread of ghosts beyond their traced path's Doppler.", 0.0, 20.0);
  v.num("radar_clutter_fraction", r.clutter_fraction, "",
        "Clutter false alarms per detection (uniform in the field of view, random Doppler).", 0.0, 1.0);
  v.num("radar_clutter_power_db", r.clutter_power_db, "dB", "Power of clutter points.", -50.0, 150.0);
  v.num("radar_clutter_doppler_mps", r.clutter_doppler_mps, "m/s", "Clutter Doppler is uniform in ±this.", 0.0, 100.0);
  v.num("radar_doppler_sign", r.doppler_sign, "",
        "+1: SDK convention (positive = moving away); -1: a sensor reporting approach as positive.", -1.0, 1.0);
  v.num("radar_doppler_scale_error", r.doppler_scale_error, "",
        "Relative Doppler scale error (calibration error, e.g. 0.005 = 0.5 %).", -0.5, 0.5);
  v.deg("radar_yaw_misalignment_deg", r.yaw_misalignment_rad,
        "Unknown yaw error of the real radar mount against the configured one (radar-to-IMU misalignment).", -45.0,
        45.0);
  v.vec3("radar_mount_xyz_m", r.mount_xyz_m, "m", "Nominal radar position in the base frame.");
  v.vec3deg("radar_mount_rpy_deg", r.mount_rpy_rad, "Nominal radar roll, pitch, yaw in the base frame.");
  v.flag("hugin_frame", r.hugin_frame, "Emit points in the Hugin frame (y forward, x right) instead of x forward.");
  v.flag("radar_emit_labels", r.emit_labels,
         "Add extra[\"label\"] per point: 0 static, 1 moving, 2 ghost, 3 clutter (ground truth; for evaluation only).");
  v.flag("radar_emit_angles", r.emit_angles,
         "Add extra[\"azimuth\"] and extra[\"elevation\"] in radians (another Hugin driver's fields).");
}

template <typename V>
void visitImuParams(ImuConfig& i, V& v) {
  v.num("imu_rate_hz", i.rate_hz, "Hz", "IMU sample rate.", 1.0, 2000.0);
  v.num("gyro_noise_density_dps_per_sqrt_hz", i.gyro_noise_density_dps_per_sqrt_hz, "deg/s/sqrt(Hz)",
        "Gyro white noise density.", 0.0, 10.0);
  v.num("gyro_bias_stability_deg_per_h", i.gyro_bias_stability_deg_per_h, "deg/h",
        "Gyro in-run bias stability (sigma of the Gauss-Markov bias).", 0.0, 10000.0);
  v.num("gyro_bias_correlation_s", i.gyro_bias_correlation_s, "s", "Correlation time of the gyro bias.", 0.1, 1e6);
  v.num("gyro_initial_bias_dps", i.gyro_initial_bias_dps, "deg/s",
        "Sigma of a constant turn-on gyro bias (0: compensated by the AHRS).", 0.0, 10.0);
  v.num("accel_noise_density_ug_per_sqrt_hz", i.accel_noise_density_ug_per_sqrt_hz, "ug/sqrt(Hz)",
        "Accelerometer white noise density.", 0.0, 10000.0);
  v.num("accel_bias_stability_ug", i.accel_bias_stability_ug, "ug", "Accelerometer in-run bias stability.", 0.0,
        100000.0);
  v.num("accel_bias_correlation_s", i.accel_bias_correlation_s, "s", "Correlation time of the accelerometer bias.", 0.1,
        1e6);
  v.flag("ahrs", i.ahrs, "Emit the AHRS orientation with each IMU sample.");
  v.deg("ahrs_roll_pitch_error_deg", i.ahrs_roll_pitch_error_rad, "Sigma of the AHRS roll and pitch errors.", 0.0,
        30.0);
  v.num("ahrs_roll_pitch_correlation_s", i.ahrs_roll_pitch_correlation_s, "s",
        "Correlation time of the roll/pitch errors.", 0.1, 1e6);
  v.num("ahrs_yaw_random_walk_deg_per_sqrt_s", i.ahrs_yaw_random_walk_deg_per_sqrt_s, "deg/sqrt(s)",
        "AHRS yaw random walk on top of the integrated gyro bias (unreferenced heading).", 0.0, 10.0);
  v.deg("ahrs_yaw_offset_deg", i.ahrs_yaw_offset_rad, "AHRS yaw zero relative to the ground-truth world frame.", -360.0,
        360.0);
  v.vec3("imu_mount_xyz_m", i.mount_xyz_m, "m", "IMU position in the base frame.");
  v.vec3deg("imu_mount_rpy_deg", i.mount_rpy_rad,
            "IMU roll, pitch, yaw in the base frame (the real rig: [0, 0, -90]).");
}

template <typename V>
void visitSpinningParams(SpinningConfig& s, V& v) {
  v.flag("spinning", s.enabled, "Also simulate a Navtech-like spinning radar on port `polar`.");
  v.num("spinning_rate_hz", s.rate_hz, "Hz", "Revolutions per second.", 0.5, 50.0);
  v.integer("spinning_azimuths", s.azimuths, "", "Azimuth rows per revolution.", 8, 10000);
  v.num("spinning_range_resolution_m", s.range_resolution_m, "m", "Range bin size.", 0.005, 5.0);
  v.integer("spinning_bins", s.bins, "", "Range bins per azimuth.", 16, 20000);
  v.flag("spinning_counter_clockwise", s.counter_clockwise,
         "Rotate counter-clockwise (some datasets) instead of clockwise.");
  v.num("spinning_noise_floor_db", s.noise_floor_db, "dB", "Mean receiver noise floor.", -50.0, 100.0);
  v.deg("spinning_beam_width_deg", s.beam_width_rad, "Horizontal beam width.", 0.1, 20.0);
  v.integer("spinning_beam_rays", s.beam_rays, "", "Rays across the beam width per azimuth.", 1, 64);
  v.integer("spinning_elevation_rays", s.elevation_rays, "", "Rays across the vertical beam per azimuth.", 1, 64);
  v.deg("spinning_elevation_fov_deg", s.elevation_fov_rad, "Vertical beam width.", 0.1, 90.0);
  v.num("spinning_multipath_probability", s.multipath_probability, "",
        "Probability that a return also produces a traced multipath echo.", 0.0, 1.0);
  v.vec3("spinning_mount_xyz_m", s.mount_xyz_m, "m", "Spinning radar position in the base frame.");
}

// One list of parameters, walked by two visitors: one writes the schema, one reads Params. The
// order here is the schema's (docs/config-reference.md).
template <typename V>
void visitParams(SimConfig& c, V& v) {
  v.num("duration_s", c.duration_s, "s",
        "Stop the simulation after this time (0: drive the whole route); shortens runs without changing any model.",
        0.0, 1e6);
  visitWorldParams(c.world, v);
  visitVehicleParams(c.vehicle, v);
  visitRadarParams(c.radar, v);
  visitImuParams(c.imu, v);
  visitSpinningParams(c.spinning, v);
}

struct SchemaWriter {
  ParamSchema& s;
  void num(const char* k, double& f, const char* unit, const char* d, double lo, double hi) {
    s.add(k, f, unit, d).range(lo, hi);
  }
  void deg(const char* k, double& f_rad, const char* d, double lo, double hi) {
    s.add(k, f_rad / kDegToRad, "deg", d).range(lo, hi);
  }
  void integer(const char* k, int& f, const char* unit, const char* d, double lo, double hi) {
    s.add(k, f, unit, d).range(lo, hi);
  }
  void flag(const char* k, bool& f, const char* d) { s.add(k, f, "", d); }
  void vec3(const char* k, Eigen::Vector3d& f, const char* unit, const char* d) {
    s.add(k, std::vector<double>{f.x(), f.y(), f.z()}, unit, d);
  }
  void vec3deg(const char* k, Eigen::Vector3d& f, const char* d) {
    s.add(k, std::vector<double>{f.x() / kDegToRad, f.y() / kDegToRad, f.z() / kDegToRad}, "deg", d)
        .range(-360.0, 360.0);
  }
};

struct ParamsReader {
  const Params& p;
  void num(const char* k, double& f, const char*, const char*, double, double) { f = p.getDouble(k); }
  void deg(const char* k, double& f_rad, const char*, double, double) { f_rad = p.getAngleRad(k); }
  void integer(const char* k, int& f, const char*, const char*, double, double) { f = p.getInt(k); }
  void flag(const char* k, bool& f, const char*) { f = p.getBool(k); }
  Eigen::Vector3d list3(const char* k) const {
    const auto v = p.get<std::vector<double>>(k);
    if (v.size() != 3) throw std::invalid_argument(std::string("sim: parameter '") + k + "' needs exactly 3 values");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  void vec3(const char* k, Eigen::Vector3d& f, const char*, const char*) { f = list3(k); }
  void vec3deg(const char* k, Eigen::Vector3d& f, const char*) { f = list3(k) * kDegToRad; }
};

const char* worldName(WorldKind k) {
  switch (k) {
    case WorldKind::Forest:
      return "forest";
    case WorldKind::Mine:
      return "mine";
    case WorldKind::Small:
      return "small";
  }
  return "forest";
}

}  // namespace

ParamSchema simParamSchema() {
  SimConfig c;
  ParamSchema s;
  s.add("world", worldName(c.world.kind), "",
        "Which procedural world to drive: forest (900 m loop driven twice), mine (tunnel network, ~1.8 km with same- "
        "and opposite-direction revisits) or small (100 m loop, fast tests).")
      .choices({"forest", "mine", "small"});
  s.add("seed", kSeedFromRun, "", "Seed of world, route and all sensor noise; -1 derives it from the run's seed.")
      .min(-1.0);
  s.add("start_time_ns", c.start_time_ns, "ns", "Stamp of the first sample (int64 nanoseconds since the epoch).");
  s.add("ground_truth_at", c.ground_truth_at, "",
        "Stamps at which ground-truth base poses are emitted: every radar scan, every IMU sample, or both.")
      .choices({"radar", "imu", "both"});
  SchemaWriter w{s};
  visitParams(c, w);
  return s;
}

SimConfig simConfigFromParams(const Params& params, std::uint64_t run_seed) {
  SimConfig c;
  const std::string world = params.getString("world");
  if (world == "forest")
    c.world.kind = WorldKind::Forest;
  else if (world == "mine")
    c.world.kind = WorldKind::Mine;
  else if (world == "small")
    c.world.kind = WorldKind::Small;
  else
    throw std::invalid_argument("sim: unknown world '" + world + "' (forest, mine, small)");
  const auto seed = params.get<std::int64_t>("seed");
  c.seed = seed == kSeedFromRun ? run_seed : static_cast<std::uint64_t>(seed);
  c.start_time_ns = params.get<std::int64_t>("start_time_ns");
  c.ground_truth_at = params.getString("ground_truth_at");
  ParamsReader r{params};
  visitParams(c, r);
  return c;
}

Params simDefaultParams() {
  Params p;
  const ParamSchema schema = simParamSchema();
  for (const auto& spec : schema.specs()) p.set(spec.key, spec.default_value);
  return p;
}

}  // namespace rslam::sim
