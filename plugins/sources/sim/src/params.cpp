#include "rslam/sim/params.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rslam/param_binding.hpp"
#include "rslam/sim/radar_profile.hpp"

namespace rslam::sim {

namespace {

std::vector<double> toList(const Eigen::Vector3d& v, double scale = 1.0) {
  return {v.x() / scale, v.y() / scale, v.z() / scale};
}

// The radar values a profile sets (rslam/sim/radar_profile.hpp), in schema order. Each is a
// parameter whose default kFromProfile means "the profile's value", so that a value set in the
// configuration always wins, even one equal to a profile's. Angles are degrees in the schema and
// radians in RadarConfig (to_config).
struct ProfileField {
  const char* key;
  const char* unit;
  double min, max;  // the valid explicit values (kFromProfile aside)
  double to_config;
  double RadarConfig::*double_member;
  int RadarConfig::*int_member;
  const char* description;
};
constexpr double kFromProfile = -1.0;
constexpr const char* kFromProfileNote = "-1 (the default): the radar_profile's value; any other value overrides it.";
const std::vector<ProfileField> kProfileFields{
    {"radar_rate_hz", "Hz", 0.5, 100.0, 1.0, &RadarConfig::rate_hz, nullptr, "4D radar scan rate."},
    {"radar_azimuth_fov_deg", "deg", 1.0, 360.0, kDegToRad, &RadarConfig::azimuth_fov_rad, nullptr,
     "Total azimuth field of view (±half)."},
    {"radar_elevation_fov_deg", "deg", 1.0, 180.0, kDegToRad, &RadarConfig::elevation_fov_rad, nullptr,
     "Total elevation field of view (±half)."},
    {"radar_min_range_m", "m", 0.0, 100.0, 1.0, &RadarConfig::min_range_m, nullptr, "Closest detectable range."},
    {"radar_max_range_m", "m", 1.0, 1000.0, 1.0, &RadarConfig::max_range_m, nullptr, "Farthest detectable range."},
    {"radar_azimuth_rays", "", 1.0, 4096.0, 1.0, nullptr, &RadarConfig::azimuth_rays,
     "Rays across azimuth per scan (the point density)."},
    {"radar_elevation_rays", "", 1.0, 1024.0, 1.0, nullptr, &RadarConfig::elevation_rays,
     "Rays across elevation per scan."},
    {"radar_range_noise_m", "m", 0.0, 10.0, 1.0, &RadarConfig::range_noise_m, nullptr, "Range noise sigma."},
    {"radar_azimuth_noise_deg", "deg", 0.0, 30.0, kDegToRad, &RadarConfig::azimuth_noise_rad, nullptr,
     "Azimuth noise sigma."},
    {"radar_elevation_noise_deg", "deg", 0.0, 30.0, kDegToRad, &RadarConfig::elevation_noise_rad, nullptr,
     "Elevation noise sigma."},
    {"radar_doppler_noise_mps", "m/s", 0.0, 10.0, 1.0, &RadarConfig::doppler_noise_mps, nullptr,
     "Doppler noise sigma."},
    {"radar_max_detections", "", 0.0, 1e6, 1.0, nullptr, &RadarConfig::max_detections,
     "Detection budget: at most this many points per scan, the strongest (noise-free power) kept; 0: no cap."},
    {"radar_range_cell_m", "m", 0.0, 100.0, 1.0, &RadarConfig::range_cell_m, nullptr,
     "Resolution-cell detector: range cell size. Echoes are binned into range x Doppler cells and at most "
     "radar_cell_max_detections of each cell (the strongest) are reported, after radar_cfar_threshold_db and before "
     "radar_max_detections; 0 (or radar_doppler_cell_mps 0): every echo is a detection."},
    {"radar_doppler_cell_mps", "m/s", 0.0, 100.0, 1.0, &RadarConfig::doppler_cell_mps, nullptr,
     "Resolution-cell detector: Doppler cell size (see radar_range_cell_m); 0: no cells."},
    {"radar_cell_max_detections", "", 0.0, 1000.0, 1.0, nullptr, &RadarConfig::cell_max_detections,
     "Resolution-cell detector: detections reported per range x Doppler cell at most (angle peaks per cell; 0 "
     "counts as 1); unused without cells."},
    {"radar_sensitivity_loss_db", "dB", 0.0, 200.0, 1.0, &RadarConfig::sensitivity_loss_db, nullptr,
     "Power the sensor loses against the simulator's radar_power_* scale (antenna gain, transmit power), on every "
     "echo before the threshold; 0: none."},
    {"radar_report_snr", "", 0.0, 1.0, 1.0, nullptr, &RadarConfig::report_snr,
     "1: each point's power is reported as its SNR above radar_noise_floor_db (the TI driver's intensity); 0: on "
     "the simulator's power scale."},
    // Multipath and false-alarm rates: a sensor's sidelobes, CFAR false-alarm rate and processing
    // set them as much as the scene does (docs/simulator.md "Fitted to the real recording indoors").
    {"radar_ghost_probability", "", 0.0, 1.0, 1.0, &RadarConfig::ghost_probability, nullptr,
     "Probability that a detection's specular bounce (traced) produces a multipath ghost behind the surface."},
    {"radar_clutter_fraction", "", 0.0, 1.0, 1.0, &RadarConfig::clutter_fraction, nullptr,
     "Clutter false alarms per detection (uniform in the field of view, random Doppler)."},
    // A sensor whose CFAR compares each cell with its neighbours reports an SNR against the local
    // level, which falls with range like the echoes do (docs/simulator.md, "Fitted to the real recording indoors").
    {"radar_range_loss_db_per_decade", "dB", 0.0, 60.0, 1.0, &RadarConfig::range_loss_db_per_decade, nullptr,
     "Power loss per tenfold range (of the power the threshold and radar_report_snr see)."},
};

// The detection model's values that a profile replaces when it has its own (a value > 0 in its
// RadarConfig): a sensor's antenna pattern and CFAR threshold are the sensor's, not the model's.
// The Hugin A3-like and Eagle profiles have neither, so the model's values stand for them.
const std::vector<double RadarConfig::*> kProfileDetectorMembers{&RadarConfig::beam_edge_loss_db,
                                                                 &RadarConfig::cfar_threshold_db};

// The radar values a detection model sets (radarDetectionModelConfig), the same way: each
// defaults to kFromProfile, "the radar_detection_model's value". radar_power_fluctuation, a
// choice, has its own "auto" (kFromModelChoice) for that.
constexpr const char* kFromModelNote =
    "-1 (the default): the radar_detection_model's value (independent: the value that leaves the scans as before "
    "detection models; radar_like: docs/simulator.md); any other value overrides it.";
const std::vector<ProfileField> kModelFields{
    {"radar_patch_size_m", "m", 0.01, 100.0, 1.0, &RadarConfig::patch_size_m, nullptr,
     "Edge of the surface patches (cubes in the world, or in a mover's frame) whose detectability and power "
     "fluctuation persist between scans; every ray hitting a patch in a scan shares its state."},
    {"radar_patch_persistence", "", 0.0, 0.99, 1.0, &RadarConfig::patch_persistence, nullptr,
     "Probability that a patch keeps its state (a persistent uniform u: detected where u < the ray's detection "
     "probability) from one scan to the next instead of redrawing it; 0: every ray drawn anew each scan."},
    {"radar_glint_fraction", "", 0.0, 1.0, 1.0, &RadarConfig::glint_fraction, nullptr,
     "Share of patches that are glints: they keep their state with radar_glint_persistence instead."},
    {"radar_glint_persistence", "", 0.0, 0.99, 1.0, &RadarConfig::glint_persistence, nullptr,
     "radar_patch_persistence of glint patches (they flicker: 0 redraws their state every scan)."},
    {"radar_beam_edge_loss_db", "dB", 0.0, 60.0, 1.0, &RadarConfig::beam_edge_loss_db, nullptr,
     "Antenna pattern: power lost at the field of view's edge, (angle / half field of view)^2 times this per axis, "
     "on every return (targets, ghosts, clutter). A radar_profile with its own pattern (ti_iwr6843) replaces the "
     "model's value."},
    {"radar_clutter_range_loss_db_per_decade", "dB", 0.0, 60.0, 1.0, &RadarConfig::clutter_range_loss_db_per_decade,
     nullptr,
     "Clutter power falls by this per tenfold range from radar_clutter_power_db at radar_clutter_reference_range_m; "
     "0: the same at every range."},
    {"radar_clutter_reference_range_m", "m", 0.1, 1000.0, 1.0, &RadarConfig::clutter_reference_range_m, nullptr,
     "Range at which clutter has radar_clutter_power_db."},
    {"radar_clutter_power_spread_db", "dB", 0.0, 30.0, 1.0, &RadarConfig::clutter_power_spread_db, nullptr,
     "Sigma of the clutter power around its range law, drawn before the threshold (on top of the 1 dB reading "
     "noise every clutter point gets)."},
    {"radar_cfar_threshold_db", "dB", 0.0, 100.0, 1.0, &RadarConfig::cfar_threshold_db, nullptr,
     "CFAR-like detection threshold: only echoes (model power with its fluctuation, before the reading noise) at "
     "least this far above radar_noise_floor_db are detected, before radar_max_detections; 0: no threshold. A "
     "radar_profile with its own threshold (ti_iwr6843) replaces the model's value."},
};
constexpr const char* kFromModelChoice = "auto";
const std::vector<std::pair<std::string, PowerFluctuation>> kFluctuations{{"none", PowerFluctuation::None},
                                                                          {"swerling1", PowerFluctuation::Swerling1},
                                                                          {"swerling3", PowerFluctuation::Swerling3}};

std::vector<std::pair<std::string, std::string>> namesAsChoices(const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> choices;
  for (const auto& name : names) choices.emplace_back(name, name);
  return choices;
}
std::vector<std::pair<std::string, std::string>> profileChoices() { return namesAsChoices(radarProfileNames()); }

// What the schema speaks: the simulator's SimConfig, bound member by member, plus the values the
// schema states in another form than SimConfig holds them, each converted in toConfig():
//  - `seed` is signed with kSeedFromRun as its default (SimConfig::seed is the unsigned seed used);
//  - the mounts are list<double> parameters: ParamBinding binds only the Params value types
//    (rslam/param_binding.hpp), not Eigen::Vector3d, and has no per-entry conversion or length
//    check, so each is bound to a list here (default from SimConfig's vector) and checked for
//    3 values and converted (degrees to radians for the _rpy_deg ones) in toConfig();
//  - `radar_profile` and the radar values it sets (kProfileFields): each defaults to kFromProfile,
//    and toConfig() puts the profile's value where it was not set.
struct SimParams {
  SimConfig config;
  std::int64_t seed = kSeedFromRun;
  std::string radar_profile = kDefaultRadarProfile;
  // Per kProfileFields entry (the member of the field's type is used): kFromProfile or explicit.
  std::vector<double> profile_double = std::vector<double>(kProfileFields.size(), kFromProfile);
  std::vector<int> profile_int = std::vector<int>(kProfileFields.size(), static_cast<int>(kFromProfile));
  std::string radar_detection_model = kDefaultDetectionModel;
  std::vector<double> model_double = std::vector<double>(kModelFields.size(), kFromProfile);
  std::string radar_power_fluctuation = kFromModelChoice;
  std::vector<double> radar_mount_xyz_m = toList(config.radar.mount_xyz_m);
  std::vector<double> radar_mount_rpy_deg = toList(config.radar.mount_rpy_rad, kDegToRad);
  std::vector<double> imu_mount_xyz_m = toList(config.imu.mount_xyz_m);
  std::vector<double> imu_mount_rpy_deg = toList(config.imu.mount_rpy_rad, kDegToRad);
  std::vector<double> spinning_mount_xyz_m = toList(config.spinning.mount_xyz_m);
  SimCacheOptions cache;
};

// The sequence cache's own parameters: not simulator parameters (simParamChangesOutput).
constexpr const char* kUseCacheKey = "use_cache";
constexpr const char* kCacheMaxSizeKey = "cache_max_size_mb";

// What every world shares: which world, seed, stamps, duration.
void addRunParams(ParamBinding<SimParams>& b) {
  b.addChoice(
      "world", [](auto& o) -> auto& { return o.config.world.kind; },
      std::vector<std::pair<std::string, WorldKind>>{{"forest", WorldKind::Forest},
                                                     {"mine", WorldKind::Mine},
                                                     {"small", WorldKind::Small},
                                                     {"indoor", WorldKind::Indoor}},
      "Which procedural world to drive: forest (900 m loop driven twice), mine (tunnel network, ~1.8 km with same- "
      "and opposite-direction revisits), small (100 m loop, fast tests) or indoor (one building floor, corridors "
      "and rooms, ~60 m per lap walked with a hand-carried rig: vehicle auto).");
  b.add(
       "seed", [](auto& o) -> auto& { return o.seed; }, "",
       "Seed of world, route and all sensor noise; -1 derives it from the run's seed.")
      .min(-1.0);
  b.add(
      "start_time_ns", [](auto& o) -> auto& { return o.config.start_time_ns; }, "ns",
      "Stamp of the first sample (int64 nanoseconds since the epoch).");
  b.addChoice(
      "ground_truth_at", [](auto& o) -> auto& { return o.config.ground_truth_at; },
      std::vector<std::pair<std::string, std::string>>{{"radar", "radar"}, {"imu", "imu"}, {"both", "both"}},
      "Stamps at which ground-truth base poses are emitted: every radar scan, every IMU sample, or both.");
  b.add(
       "duration_s", [](auto& o) -> auto& { return o.config.duration_s; }, "s",
       "Stop the simulation after this time (0: drive the whole route); shortens runs without changing any model.")
      .range(0.0, 1e6);
}

// The route and the forest.
void addRouteAndForestParams(ParamBinding<SimParams>& b) {
  b.add(
       "route_length_scale", [](auto& o) -> auto& { return o.config.world.route_length_scale; }, "",
       "Scales all route lengths (loop perimeter, tunnel lengths); densities, widths and sensors are unchanged.")
      .range(0.05, 10.0);
  b.add(
       "laps", [](auto& o) -> auto& { return o.config.world.laps; }, "",
       "Forest/small: times the loop is driven (same direction). Mine: 1 = outer loop, 2 = plus the return leg with "
       "opposite-direction revisits, >2 = extra outer loops.")
      .range(1, 20);
  b.addAngle(
       "world_yaw_deg", [](auto& o) -> auto& { return o.config.world.world_yaw_rad; },
       "Rotates the whole world and route about the vertical axis (nothing should depend on it).")
      .range(-360.0, 360.0);
  b.add(
       "forest_loop_length_m", [](auto& o) -> auto& { return o.config.world.forest_loop_length_m; }, "m",
       "Perimeter of the forest loop.")
      .range(50.0, 20000.0);
  b.add(
       "small_loop_length_m", [](auto& o) -> auto& { return o.config.world.small_loop_length_m; }, "m",
       "Perimeter of the small test loop.")
      .range(20.0, 2000.0);
  b.add(
       "tree_density_per_m2", [](auto& o) -> auto& { return o.config.world.tree_density_per_m2; }, "1/m^2",
       "Tree trunks per square metre off the track.")
      .range(0.0, 1.0);
  b.add(
       "trunk_radius_min_m", [](auto& o) -> auto& { return o.config.world.trunk_radius_min_m; }, "m",
       "Smallest trunk radius.")
      .range(0.02, 2.0);
  b.add(
       "trunk_radius_max_m", [](auto& o) -> auto& { return o.config.world.trunk_radius_max_m; }, "m",
       "Largest trunk radius.")
      .range(0.02, 2.0);
  b.add(
       "track_width_m", [](auto& o) -> auto& { return o.config.world.track_width_m; }, "m",
       "Width of the forest track kept clear of trunks, rocks and undergrowth.")
      .range(1.0, 20.0);
  b.add(
       "rock_density_per_m2", [](auto& o) -> auto& { return o.config.world.rock_density_per_m2; }, "1/m^2",
       "Rocks per square metre.")
      .range(0.0, 1.0);
  b.add(
       "undergrowth_density_per_m2", [](auto& o) -> auto& { return o.config.world.undergrowth_density_per_m2; },
       "1/m^2", "Bushes/undergrowth scatterers per square metre.")
      .range(0.0, 2.0);
  b.add(
       "forest_extent_m", [](auto& o) -> auto& { return o.config.world.forest_extent_m; }, "m",
       "Geometry is generated up to this distance from the route.")
      .range(10.0, 500.0);
  b.add(
       "ground_cell_m", [](auto& o) -> auto& { return o.config.world.ground_cell_m; }, "m",
       "Grid size of the ground mesh.")
      .range(0.2, 5.0);
  b.add(
       "hill_amplitude_m", [](auto& o) -> auto& { return o.config.world.hill_amplitude_m; }, "m",
       "Amplitude of the rolling terrain (forest).")
      .range(0.0, 50.0);
  b.add(
       "hill_wavelength_m", [](auto& o) -> auto& { return o.config.world.hill_wavelength_m; }, "m",
       "Feature size of the rolling terrain.")
      .range(5.0, 1000.0);
}

// The ground, the mine, moving objects.
void addGroundAndMineParams(ParamBinding<SimParams>& b) {
  b.add(
       "bump_amplitude_m", [](auto& o) -> auto& { return o.config.world.bump_amplitude_m; }, "m",
       "Amplitude of the small bumps that shake roll and pitch.")
      .range(0.0, 1.0);
  b.add(
       "bump_wavelength_m", [](auto& o) -> auto& { return o.config.world.bump_wavelength_m; }, "m",
       "Feature size of the bumps.")
      .range(0.5, 20.0);
  b.add(
       "ground_roughness_m", [](auto& o) -> auto& { return o.config.world.ground_roughness_m; }, "m",
       "RMS per-vertex roughness of the ground seen by the radar (not by the wheels).")
      .range(0.0, 1.0);
  b.add(
       "mine_drift_length_m", [](auto& o) -> auto& { return o.config.world.mine_drift_length_m; }, "m",
       "Length of each long drift section between main junctions (uniform tunnel).")
      .range(20.0, 5000.0);
  b.add(
       "mine_crosscut_length_m", [](auto& o) -> auto& { return o.config.world.mine_crosscut_length_m; }, "m",
       "Length of the ramped cross-cuts between the two drifts.")
      .range(20.0, 5000.0);
  b.add(
       "tunnel_width_min_m", [](auto& o) -> auto& { return o.config.world.tunnel_width_min_m; }, "m",
       "Smallest tunnel width (drawn per tunnel).")
      .range(2.0, 20.0);
  b.add(
       "tunnel_width_max_m", [](auto& o) -> auto& { return o.config.world.tunnel_width_max_m; }, "m",
       "Largest tunnel width.")
      .range(2.0, 20.0);
  b.add(
       "tunnel_height_min_m", [](auto& o) -> auto& { return o.config.world.tunnel_height_min_m; }, "m",
       "Smallest tunnel height.")
      .range(2.5, 20.0);
  b.add(
       "tunnel_height_max_m", [](auto& o) -> auto& { return o.config.world.tunnel_height_max_m; }, "m",
       "Largest tunnel height.")
      .range(2.5, 20.0);
  b.add(
       "wall_roughness_m", [](auto& o) -> auto& { return o.config.world.wall_roughness_m; }, "m",
       "Peak displacement of the rough tunnel walls.")
      .range(0.0, 1.0);
  b.add(
       "mine_ramp_rise_m", [](auto& o) -> auto& { return o.config.world.mine_ramp_rise_m; }, "m",
       "Height gained along each cross-cut ramp.")
      .range(0.0, 50.0);
  b.add(
       "mine_meander_m", [](auto& o) -> auto& { return o.config.world.mine_meander_m; }, "m",
       "Lateral bend amplitude of the drifts.")
      .range(0.0, 50.0);
  b.add(
       "mine_fixture_spacing_m", [](auto& o) -> auto& { return o.config.world.mine_fixture_spacing_m; }, "m",
       "Mean spacing of wall fixtures (cabinets, niches); 0 disables them.")
      .range(0.0, 10000.0);
  b.add(
       "tunnel_ring_spacing_m", [](auto& o) -> auto& { return o.config.world.tunnel_ring_spacing_m; }, "m",
       "Mesh resolution along the tunnels.")
      .range(0.1, 5.0);
  b.add(
       "moving_objects", [](auto& o) -> auto& { return o.config.world.moving_objects; }, "",
       "People (forest) or vehicles and people (mine) moving back and forth along the route.")
      .range(0, 100);
}

// The indoor world (docs/simulator.md "The indoor world and the hand-carried route"). Sized after
// the real TI bag: its Doppler+IMU odometry spans 4.7 x 4.4 m over a 23 m walk and its points
// reach 18.7 m, so a floor of tens of metres with rooms of a few metres.
void addIndoorParams(ParamBinding<SimParams>& b) {
  b.add(
       "indoor_length_m", [](auto& o) -> auto& { return o.config.world.indoor_length_m; }, "m",
       "Indoor: length of the building floor (outer walls along x), times route_length_scale (at least 12 m); the "
       "real TI bag's points reach 18.7 m.")
      .range(12.0, 500.0);
  b.add(
       "indoor_width_m", [](auto& o) -> auto& { return o.config.world.indoor_width_m; }, "m",
       "Indoor: width of the floor (y): corridor, central block of rooms, corridor, row of rooms.")
      .range(8.0, 200.0);
  b.add(
       "indoor_corridor_width_m", [](auto& o) -> auto& { return o.config.world.indoor_corridor_width_m; }, "m",
       "Indoor: width of the corridor ring (wall centre to wall centre); the route walks its centre line.")
      .range(1.2, 10.0);
  b.add(
       "indoor_room_depth_m", [](auto& o) -> auto& { return o.config.world.indoor_room_depth_m; }, "m",
       "Indoor: depth of the row of rooms beyond the far corridor (the route steps into one of them).")
      .range(3.0, 50.0);
  b.add(
       "indoor_room_width_m", [](auto& o) -> auto& { return o.config.world.indoor_room_width_m; }, "m",
       "Indoor: nominal width of those rooms; their number is the floor's length over this, rounded.")
      .range(3.0, 100.0);
  b.add(
       "indoor_door_width_m", [](auto& o) -> auto& { return o.config.world.indoor_door_width_m; }, "m",
       "Indoor: width of the door openings (2.1 m high, a lintel above); 1.2 m, a wide office door, keeps the "
       "walked path 0.3 m or more from the frames.")
      .range(0.6, 5.0);
  b.add(
       "indoor_ceiling_height_m", [](auto& o) -> auto& { return o.config.world.indoor_ceiling_height_m; }, "m",
       "Indoor: floor-to-ceiling height (a flat ceiling; floor and ceiling are hard, smooth surfaces).")
      .range(2.2, 20.0);
  b.add(
       "indoor_furniture_per_room", [](auto& o) -> auto& { return o.config.world.indoor_furniture_per_room; }, "",
       "Indoor: cabinets and shelves drawn per room (against the walls, never in front of a door; fewer where they "
       "would be); the room the route enters also has the table it walks round.")
      .range(0, 100);
  b.add(
       "indoor_fixture_spacing_m", [](auto& o) -> auto& { return o.config.world.indoor_fixture_spacing_m; }, "m",
       "Indoor: mean spacing of corridor wall fixtures (radiators, cabinets) on each long corridor wall; 0: none.")
      .range(0.0, 1000.0);
}

// Vehicle.
void addVehicleParams(ParamBinding<SimParams>& b) {
  b.add(
       "cruise_speed_mps", [](auto& o) -> auto& { return o.config.vehicle.cruise_speed_mps; }, "m/s",
       "Nominal driving speed.")
      .range(0.1, 20.0);
  b.add(
       "speed_variation_mps", [](auto& o) -> auto& { return o.config.vehicle.speed_variation_mps; }, "m/s",
       "Slow variation of the cruise speed along the route.")
      .range(0.0, 10.0);
  b.add(
       "min_speed_mps", [](auto& o) -> auto& { return o.config.vehicle.min_speed_mps; }, "m/s",
       "Lower clamp of the cruise speed (curves may be slower).")
      .range(0.05, 20.0);
  b.add(
       "max_speed_mps", [](auto& o) -> auto& { return o.config.vehicle.max_speed_mps; }, "m/s",
       "Upper clamp of the cruise speed.")
      .range(0.1, 30.0);
  b.add(
       "max_longitudinal_accel_mps2", [](auto& o) -> auto& { return o.config.vehicle.max_longitudinal_accel_mps2; },
       "m/s^2", "Acceleration and braking limit.")
      .range(0.01, 10.0);
  b.add(
       "max_lateral_accel_mps2", [](auto& o) -> auto& { return o.config.vehicle.max_lateral_accel_mps2; }, "m/s^2",
       "Lateral acceleration limit that slows the vehicle in curves.")
      .range(0.01, 10.0);
  b.add(
       "lateral_wander_m", [](auto& o) -> auto& { return o.config.vehicle.lateral_wander_m; }, "m",
       "Amplitude of the slow weaving around the route centre line.")
      .range(0.0, 5.0);
  b.add(
       "wheelbase_m", [](auto& o) -> auto& { return o.config.vehicle.wheelbase_m; }, "m",
       "Distance between front and rear wheel contacts (pitch from terrain).")
      .range(0.1, 10.0);
  b.add(
       "track_m", [](auto& o) -> auto& { return o.config.vehicle.track_m; }, "m",
       "Distance between left and right wheel contacts (roll from terrain).")
      .range(0.1, 10.0);
  b.add(
       "start_still_s", [](auto& o) -> auto& { return o.config.vehicle.start_still_s; }, "s",
       "Standstill before driving off.")
      .range(0.0, 600.0);
  b.add(
       "end_still_s", [](auto& o) -> auto& { return o.config.vehicle.end_still_s; }, "s", "Standstill after arriving.")
      .range(0.0, 600.0);
  b.add(
       "corner_smoothing_m", [](auto& o) -> auto& { return o.config.vehicle.corner_smoothing_m; }, "m",
       "How much the driver cuts corners at junctions.")
      .range(0.5, 50.0);
}

// The hand-carried rig (vehicle: hand_carried; auto in the indoor world). The gait's values are
// fitted to the real TI bag's IMU while it walks (docs/simulator.md, "The indoor world and the
// hand-carried route"): steps at 1.79 Hz at 1.22 m/s, vertical specific force std 0.89 m/s^2, tilt
// rates 0.24 / 0.29 rad/s RMS (compare_ti_profile.py --imu-gait).
void addHandCarriedParams(ParamBinding<SimParams>& b) {
  b.addChoice(
      "vehicle", [](auto& o) -> auto& { return o.config.vehicle.motion; },
      std::vector<std::pair<std::string, Motion>>{
          {"auto", Motion::Auto}, {"wheeled", Motion::Wheeled}, {"hand_carried", Motion::HandCarried}},
      "How the rig moves: wheeled (a small ground vehicle on the terrain: the cruise_speed_mps ... corner_smoothing_m "
      "parameters), hand_carried (a walking person holds it: the walk_* parameters; the base frame is the rig "
      "itself at walk_carry_height_m, so set radar_mount_xyz_m and imu_mount_xyz_m to offsets on the rig) or auto "
      "(the world's: hand_carried indoors, wheeled elsewhere).");
  b.add(
       "walk_speed_mps", [](auto& o) -> auto& { return o.config.vehicle.walk_speed_mps; }, "m/s",
       "Hand-carried: nominal walking speed (the real TI bag's Doppler speed: 1.28 m/s median while moving).")
      .range(0.1, 5.0);
  b.add(
       "walk_speed_variation_mps", [](auto& o) -> auto& { return o.config.vehicle.walk_speed_variation_mps; }, "m/s",
       "Hand-carried: slow variation of the walking speed (value noise over 10 m).")
      .range(0.0, 2.0);
  b.add(
       "walk_min_speed_mps", [](auto& o) -> auto& { return o.config.vehicle.walk_min_speed_mps; }, "m/s",
       "Hand-carried: lower clamp of the walking speed (turns and stops are slower).")
      .range(0.05, 5.0);
  b.add(
       "walk_max_speed_mps", [](auto& o) -> auto& { return o.config.vehicle.walk_max_speed_mps; }, "m/s",
       "Hand-carried: upper clamp of the walking speed.")
      .range(0.1, 5.0);
  b.add(
       "walk_accel_mps2", [](auto& o) -> auto& { return o.config.vehicle.walk_accel_mps2; }, "m/s^2",
       "Hand-carried: speeding up and slowing down (to stops and through turns).")
      .range(0.05, 10.0);
  b.add(
       "walk_lateral_accel_mps2", [](auto& o) -> auto& { return o.config.vehicle.walk_lateral_accel_mps2; }, "m/s^2",
       "Hand-carried: lateral acceleration limit that slows the walker in turns (about 0.8 m/s at doors).")
      .range(0.05, 10.0);
  b.add(
       "walk_corner_smoothing_m", [](auto& o) -> auto& { return o.config.vehicle.walk_corner_smoothing_m; }, "m",
       "Hand-carried: how much the walker cuts corners (small: turns at doors stay inside the openings).")
      .range(0.1, 10.0);
  b.add(
       "walk_lateral_wander_m", [](auto& o) -> auto& { return o.config.vehicle.walk_lateral_wander_m; }, "m",
       "Hand-carried: amplitude of the slow weaving about the corridor's centre line (over 8 m).")
      .range(0.0, 2.0);
  b.add(
       "walk_stop_spacing_m", [](auto& o) -> auto& { return o.config.vehicle.walk_stop_spacing_m; }, "m",
       "Hand-carried: mean distance walked between stops (exponential gaps, none within 3 m of the ends); 0: no "
       "stops. The real TI bag stands still in about half of its scans.")
      .range(0.0, 10000.0);
  b.add(
       "walk_stop_duration_s", [](auto& o) -> auto& { return o.config.vehicle.walk_stop_duration_s; }, "s",
       "Hand-carried: mean length of a stop (uniform in 0.5-1.5 times this).")
      .range(0.0, 600.0);
  b.add(
       "walk_carry_height_m", [](auto& o) -> auto& { return o.config.vehicle.walk_carry_height_m; }, "m",
       "Hand-carried: height of the rig (the base frame) above the floor, at mid-bob (chest height).")
      .range(0.2, 3.0);
  b.add(
       "walk_step_length_m", [](auto& o) -> auto& { return o.config.vehicle.walk_step_length_m; }, "m",
       "Hand-carried: distance per step; one vertical bob per step, so the step frequency is speed / this (1.85 Hz "
       "at 1.2 m/s; the real TI bag's accelerometer: 1.79 Hz at 1.22 m/s, 0.68 m).")
      .range(0.1, 2.0);
  b.add(
       "walk_bob_amplitude_m", [](auto& o) -> auto& { return o.config.vehicle.walk_bob_amplitude_m; }, "m",
       "Hand-carried: vertical bob amplitude, once per step (±25 % slow variation): 3 cm peak to peak, fitted to the "
       "real TI bag's vertical specific force while walking (std 0.89 m/s^2; the trunk moves 4-5 cm, the hand "
       "damps it).")
      .range(0.0, 0.5);
  b.add(
       "walk_lateral_sway_m", [](auto& o) -> auto& { return o.config.vehicle.walk_lateral_sway_m; }, "m",
       "Hand-carried: sideways sway amplitude, once per stride (two steps).")
      .range(0.0, 0.5);
  b.addAngle(
       "walk_roll_sway_deg", [](auto& o) -> auto& { return o.config.vehicle.walk_roll_sway_rad; },
       "Hand-carried: roll sway amplitude, once per stride (with the pitch: the real bag's tilt rates).")
      .range(0.0, 45.0);
  b.addAngle(
       "walk_pitch_sway_deg", [](auto& o) -> auto& { return o.config.vehicle.walk_pitch_sway_rad; },
       "Hand-carried: pitch sway amplitude, once per step.")
      .range(0.0, 45.0);
  b.addAngle(
       "walk_yaw_sway_deg", [](auto& o) -> auto& { return o.config.vehicle.walk_yaw_sway_rad; },
       "Hand-carried: yaw sway amplitude about the walking direction, once per stride.")
      .range(0.0, 45.0);
  b.addAngle(
       "walk_pointing_wander_deg", [](auto& o) -> auto& { return o.config.vehicle.walk_pointing_wander_rad; },
       "Hand-carried: amplitude of the hand's slow pitch and yaw wander (value noise over 5 m walked).")
      .range(0.0, 45.0);
}

// 4D radar: the profile and its values (rate, field of view, rays, noise, budget), detection.
void addRadarGeometryParams(ParamBinding<SimParams>& b) {
  b.addChoice(
      "radar_profile", [](auto& o) -> auto& { return o.radar_profile; }, profileChoices(),
      "The real sensor the 4D radar imitates (docs/simulator.md: every value and its source): hugin_a3 (dense "
      "short-range imaging radar, the Mine-and-Forest sensor), ti_iwr6843 (sparse IWR6843AOP, the real TI bag's "
      "sensor) or oculii_eagle (long-range automotive 4D radar). It sets the radar_* parameters whose default is -1; "
      "a value set explicitly always wins.");
  for (std::size_t k = 0; k < kProfileFields.size(); ++k) {
    const ProfileField& f = kProfileFields[k];
    const std::string description = std::string(f.description) + " " + kFromProfileNote;
    if (f.int_member)
      b.add(
           f.key, [k](auto& o) -> auto& { return o.profile_int[k]; }, f.unit, description)
          .range(kFromProfile, f.max);
    else
      b.add(
           f.key, [k](auto& o) -> auto& { return o.profile_double[k]; }, f.unit, description)
          .range(kFromProfile, f.max);
  }
  b.add(
       "radar_detection_probability", [](auto& o) -> auto& { return o.config.radar.detection_probability; }, "",
       "Detection probability at normal incidence and short range.")
      .range(0.0, 1.0);
  b.add(
       "radar_detection_incidence_exponent",
       [](auto& o) -> auto& { return o.config.radar.detection_incidence_exponent; }, "",
       "pd *= cos(incidence)^e on hard surfaces.")
      .range(0.0, 10.0);
  b.add(
       "radar_detection_ground_incidence_exponent",
       [](auto& o) -> auto& { return o.config.radar.detection_ground_incidence_exponent; }, "",
       "pd *= cos(incidence)^e on ground and vegetation (diffuse scatterers).")
      .range(0.0, 10.0);
  b.add(
       "radar_detection_range_falloff", [](auto& o) -> auto& { return o.config.radar.detection_range_falloff; }, "",
       "pd *= 1 - falloff * (range / max_range)^2.")
      .range(0.0, 1.0);
  b.add(
       "radar_power_noise_db", [](auto& o) -> auto& { return o.config.radar.power_noise_db; }, "dB",
       "Power noise sigma (fluctuating RCS).")
      .range(0.0, 30.0);
  b.add(
       "radar_power_incidence_exponent", [](auto& o) -> auto& { return o.config.radar.power_incidence_exponent; }, "",
       "Power += 10 e log10(cos(incidence)) on hard surfaces.")
      .range(0.0, 10.0);
  b.add(
       "radar_power_ground_incidence_exponent",
       [](auto& o) -> auto& { return o.config.radar.power_ground_incidence_exponent; }, "",
       "Same on ground and vegetation.")
      .range(0.0, 10.0);
}

// 4D radar: returned power, ghosts, clutter.
void addRadarPowerParams(ParamBinding<SimParams>& b) {
  b.add(
       "radar_power_ground_db", [](auto& o) -> auto& { return o.config.radar.power_ground_db; }, "dB",
       "Return power of ground at 1 m, normal incidence (as strong as other targets).")
      .range(-50.0, 150.0);
  b.add(
       "radar_power_trunk_db", [](auto& o) -> auto& { return o.config.radar.power_trunk_db; }, "dB",
       "Return power of tree trunks.")
      .range(-50.0, 150.0);
  b.add(
       "radar_power_rock_db", [](auto& o) -> auto& { return o.config.radar.power_rock_db; }, "dB",
       "Return power of rocks.")
      .range(-50.0, 150.0);
  b.add(
       "radar_power_vegetation_db", [](auto& o) -> auto& { return o.config.radar.power_vegetation_db; }, "dB",
       "Return power of undergrowth.")
      .range(-50.0, 150.0);
  b.add(
       "radar_power_wall_db", [](auto& o) -> auto& { return o.config.radar.power_wall_db; }, "dB",
       "Return power of tunnel walls.")
      .range(-50.0, 150.0);
  b.add(
       "radar_power_fixture_db", [](auto& o) -> auto& { return o.config.radar.power_fixture_db; }, "dB",
       "Return power of wall fixtures (metal cabinets).")
      .range(-50.0, 150.0);
  b.add(
       "radar_power_vehicle_db", [](auto& o) -> auto& { return o.config.radar.power_vehicle_db; }, "dB",
       "Return power of vehicles.")
      .range(-50.0, 150.0);
  b.add(
       "radar_power_person_db", [](auto& o) -> auto& { return o.config.radar.power_person_db; }, "dB",
       "Return power of people.")
      .range(-50.0, 150.0);
  b.add(
       "radar_ghost_loss_db", [](auto& o) -> auto& { return o.config.radar.ghost_loss_db; }, "dB",
       "Extra loss of a multipath ghost.")
      .range(0.0, 60.0);
  b.add(
       "radar_ghost_doppler_spread_mps", [](auto& o) -> auto& { return o.config.radar.ghost_doppler_spread_mps; },
       "m/s", "Sigma of extra Doppler spread of ghosts beyond their traced path's Doppler.")
      .range(0.0, 20.0);
  b.add(
       "radar_clutter_power_db", [](auto& o) -> auto& { return o.config.radar.clutter_power_db; }, "dB",
       "Power of clutter points.")
      .range(-50.0, 150.0);
  b.add(
       "radar_clutter_doppler_mps", [](auto& o) -> auto& { return o.config.radar.clutter_doppler_mps; }, "m/s",
       "Clutter Doppler is uniform in ±this.")
      .range(0.0, 100.0);
  b.add(
       "radar_doppler_sign", [](auto& o) -> auto& { return o.config.radar.doppler_sign; }, "",
       "+1: SDK convention (positive = moving away); -1: a sensor reporting approach as positive.")
      .range(-1.0, 1.0);
  b.add(
       "radar_doppler_scale_error", [](auto& o) -> auto& { return o.config.radar.doppler_scale_error; }, "",
       "Relative Doppler scale error (calibration error, e.g. 0.005 = 0.5 %).")
      .range(-0.5, 0.5);
  b.addAngle(
       "radar_yaw_misalignment_deg", [](auto& o) -> auto& { return o.config.radar.yaw_misalignment_rad; },
       "Unknown yaw error of the real radar mount against the configured one (radar-to-IMU misalignment).")
      .range(-45.0, 45.0);
  b.addChoice(
      "radar_calibration_errors", [](auto& o) -> auto& { return o.config.radar.draw_calibration_errors; },
      std::vector<std::pair<std::string, bool>>{{"fixed", false}, {"drawn", true}},
      "fixed: the radar's Doppler scale error and mount yaw error are radar_doppler_scale_error and "
      "radar_yaw_misalignment_deg; drawn: drawn per seed, uniformly within ± radar_doppler_scale_error_range and "
      "± radar_yaw_misalignment_range_deg (metrics.json counters truth_radar_* and rslam sim print the values).");
  b.add(
       "radar_doppler_scale_error_range", [](auto& o) -> auto& { return o.config.radar.doppler_scale_error_range; }, "",
       "radar_calibration_errors: drawn — half-width of the Doppler scale error's range.")
      .range(0.0, 0.5);
  b.addAngle(
       "radar_yaw_misalignment_range_deg", [](auto& o) -> auto& { return o.config.radar.yaw_misalignment_range_rad; },
       "radar_calibration_errors: drawn — half-width of the mount yaw error's range.")
      .range(0.0, 45.0);
  b.add(
      "radar_mount_xyz_m", [](auto& o) -> auto& { return o.radar_mount_xyz_m; }, "m",
      "Nominal radar position in the base frame.");
  b.add(
       "radar_mount_rpy_deg", [](auto& o) -> auto& { return o.radar_mount_rpy_deg; }, "deg",
       "Nominal radar roll, pitch, yaw in the base frame.")
      .range(-360.0, 360.0);
  b.add(
      "hugin_frame", [](auto& o) -> auto& { return o.config.radar.hugin_frame; }, "",
      "Emit points in the Hugin frame (y forward, x right) instead of x forward.");
  b.add(
      "radar_emit_labels", [](auto& o) -> auto& { return o.config.radar.emit_labels; }, "",
      "Add extra[\"label\"] per point: 0 static, 1 moving, 2 ghost, 3 clutter (ground truth; for evaluation only).");
  b.add(
      "radar_emit_angles", [](auto& o) -> auto& { return o.config.radar.emit_angles; }, "",
      "Add extra[\"azimuth\"] and extra[\"elevation\"] in radians (another Hugin driver's fields).");
}

// 4D radar: the detection model and the values it sets (docs/simulator.md "Radar-like detections").
void addRadarDetectionModelParams(ParamBinding<SimParams>& b) {
  b.addChoice(
      "radar_detection_model", [](auto& o) -> auto& { return o.radar_detection_model; },
      namesAsChoices(radarDetectionModelNames()),
      "How detections come about, for any radar_profile: independent (each ray's hit detected anew every scan, "
      "Gaussian power noise, clutter in a narrow power band: the simulator before detection models) or radar_like "
      "(persistent surface patches with flickering glints, Swerling I power, clutter falling with range and angle "
      "that overlaps the targets' power, a CFAR-like threshold before the budget). It sets the parameters below "
      "whose default is -1 (or auto); a value set explicitly always wins.");
  for (std::size_t k = 0; k < kModelFields.size(); ++k) {
    const ProfileField& f = kModelFields[k];
    b.add(
         f.key, [k](auto& o) -> auto& { return o.model_double[k]; }, f.unit,
         std::string(f.description) + " " + kFromModelNote)
        .range(kFromProfile, f.max);
  }
  std::vector<std::pair<std::string, std::string>> fluctuations{{kFromModelChoice, kFromModelChoice}};
  for (const auto& [name, value] : kFluctuations) fluctuations.emplace_back(name, name);
  b.addChoice(
      "radar_power_fluctuation", [](auto& o) -> auto& { return o.radar_power_fluctuation; }, fluctuations,
      "Target power fluctuation, per patch, redrawn with the patch's state (so from scan to scan at "
      "radar_patch_persistence 0): none, swerling1 (exponential RCS, mean 1) or swerling3 (chi-square with 4 degrees "
      "of freedom, mean 1), on top of radar_power_noise_db; auto (the default): the radar_detection_model's "
      "(independent: none, radar_like: swerling1).");
  b.add(
       "radar_noise_floor_db", [](auto& o) -> auto& { return o.config.radar.noise_floor_db; }, "dB",
       "Receiver noise floor, on the scale of the radar_power_* values; radar_cfar_threshold_db is above it.")
      .range(-100.0, 150.0);
}

// IMU and AHRS.
void addImuAndAhrsParams(ParamBinding<SimParams>& b) {
  b.add(
       "imu_rate_hz", [](auto& o) -> auto& { return o.config.imu.rate_hz; }, "Hz", "IMU sample rate.")
      .range(1.0, 2000.0);
  b.add(
       "gyro_noise_density_dps_per_sqrt_hz",
       [](auto& o) -> auto& { return o.config.imu.gyro_noise_density_dps_per_sqrt_hz; }, "deg/s/sqrt(Hz)",
       "Gyro white noise density.")
      .range(0.0, 10.0);
  b.add(
       "gyro_bias_stability_deg_per_h", [](auto& o) -> auto& { return o.config.imu.gyro_bias_stability_deg_per_h; },
       "deg/h", "Gyro in-run bias stability (sigma of the Gauss-Markov bias).")
      .range(0.0, 10000.0);
  b.add(
       "gyro_bias_correlation_s", [](auto& o) -> auto& { return o.config.imu.gyro_bias_correlation_s; }, "s",
       "Correlation time of the gyro bias.")
      .range(0.1, 1e6);
  b.add(
       "gyro_initial_bias_dps", [](auto& o) -> auto& { return o.config.imu.gyro_initial_bias_dps; }, "deg/s",
       "Sigma of a constant turn-on gyro bias (0: compensated by the AHRS).")
      .range(0.0, 10.0);
  b.add(
       "accel_noise_density_ug_per_sqrt_hz",
       [](auto& o) -> auto& { return o.config.imu.accel_noise_density_ug_per_sqrt_hz; }, "ug/sqrt(Hz)",
       "Accelerometer white noise density.")
      .range(0.0, 10000.0);
  b.add(
       "accel_bias_stability_ug", [](auto& o) -> auto& { return o.config.imu.accel_bias_stability_ug; }, "ug",
       "Accelerometer in-run bias stability.")
      .range(0.0, 100000.0);
  b.add(
       "accel_bias_correlation_s", [](auto& o) -> auto& { return o.config.imu.accel_bias_correlation_s; }, "s",
       "Correlation time of the accelerometer bias.")
      .range(0.1, 1e6);
  b.add(
      "ahrs", [](auto& o) -> auto& { return o.config.imu.ahrs; }, "",
      "Emit the AHRS orientation with each IMU sample.");
  b.addAngle(
       "ahrs_roll_pitch_error_deg", [](auto& o) -> auto& { return o.config.imu.ahrs_roll_pitch_error_rad; },
       "Sigma of the AHRS roll and pitch errors.")
      .range(0.0, 30.0);
  b.add(
       "ahrs_roll_pitch_correlation_s", [](auto& o) -> auto& { return o.config.imu.ahrs_roll_pitch_correlation_s; },
       "s", "Correlation time of the roll/pitch errors.")
      .range(0.1, 1e6);
  b.add(
       "ahrs_yaw_random_walk_deg_per_sqrt_s",
       [](auto& o) -> auto& { return o.config.imu.ahrs_yaw_random_walk_deg_per_sqrt_s; }, "deg/sqrt(s)",
       "AHRS yaw random walk on top of the integrated gyro bias (unreferenced heading).")
      .range(0.0, 10.0);
  b.addAngle(
       "ahrs_yaw_offset_deg", [](auto& o) -> auto& { return o.config.imu.ahrs_yaw_offset_rad; },
       "AHRS yaw zero relative to the ground-truth world frame.")
      .range(-360.0, 360.0);
  b.add(
      "imu_mount_xyz_m", [](auto& o) -> auto& { return o.imu_mount_xyz_m; }, "m", "IMU position in the base frame.");
  b.add(
       "imu_mount_rpy_deg", [](auto& o) -> auto& { return o.imu_mount_rpy_deg; }, "deg",
       "IMU roll, pitch, yaw in the base frame (the real rig: [0, 0, -90]).")
      .range(-360.0, 360.0);
}

// Spinning radar.
void addSpinningRadarParams(ParamBinding<SimParams>& b) {
  b.add(
      "spinning", [](auto& o) -> auto& { return o.config.spinning.enabled; }, "",
      "Also simulate a Navtech-like spinning radar on port `polar`.");
  b.add(
       "spinning_rate_hz", [](auto& o) -> auto& { return o.config.spinning.rate_hz; }, "Hz", "Revolutions per second.")
      .range(0.5, 50.0);
  b.add(
       "spinning_azimuths", [](auto& o) -> auto& { return o.config.spinning.azimuths; }, "",
       "Azimuth rows per revolution.")
      .range(8, 10000);
  b.add(
       "spinning_range_resolution_m", [](auto& o) -> auto& { return o.config.spinning.range_resolution_m; }, "m",
       "Range bin size.")
      .range(0.005, 5.0);
  b.add(
       "spinning_bins", [](auto& o) -> auto& { return o.config.spinning.bins; }, "", "Range bins per azimuth.")
      .range(16, 20000);
  b.add(
      "spinning_counter_clockwise", [](auto& o) -> auto& { return o.config.spinning.counter_clockwise; }, "",
      "Rotate counter-clockwise (some datasets) instead of clockwise.");
  b.add(
       "spinning_noise_floor_db", [](auto& o) -> auto& { return o.config.spinning.noise_floor_db; }, "dB",
       "Mean receiver noise floor.")
      .range(-50.0, 100.0);
  b.addAngle(
       "spinning_beam_width_deg", [](auto& o) -> auto& { return o.config.spinning.beam_width_rad; },
       "Horizontal beam width.")
      .range(0.1, 20.0);
  b.add(
       "spinning_beam_rays", [](auto& o) -> auto& { return o.config.spinning.beam_rays; }, "",
       "Rays across the beam width per azimuth.")
      .range(1, 64);
  b.add(
       "spinning_elevation_rays", [](auto& o) -> auto& { return o.config.spinning.elevation_rays; }, "",
       "Rays across the vertical beam per azimuth.")
      .range(1, 64);
  b.addAngle(
       "spinning_elevation_fov_deg", [](auto& o) -> auto& { return o.config.spinning.elevation_fov_rad; },
       "Vertical beam width.")
      .range(0.1, 90.0);
  b.add(
       "spinning_multipath_probability", [](auto& o) -> auto& { return o.config.spinning.multipath_probability; }, "",
       "Probability that a return also produces a traced multipath echo.")
      .range(0.0, 1.0);
  b.add(
      "spinning_mount_xyz_m", [](auto& o) -> auto& { return o.spinning_mount_xyz_m; }, "m",
      "Spinning radar position in the base frame.");
}

// The sequence cache (only when the run has a cache folder: rslam run --cache-dir, rslam bench).
void addCacheParams(ParamBinding<SimParams>& b) {
  b.add(
      kUseCacheKey, [](auto& o) -> auto& { return o.cache.use_cache; }, "",
      "Replay the sequence from the run's cache folder when it was simulated before with the same parameters, seed "
      "and simulator build, and store it there otherwise; false always simulates (and stores nothing).");
  b.add(
       kCacheMaxSizeKey, [](auto& o) -> auto& { return o.cache.max_size_mb; }, "MB",
       "Largest sequence stored in the cache (spinning-radar polar images are large); a larger one is simulated and "
       "not stored.")
      .range(1.0, 1e9);
}

// Every parameter of source.sim, declared once; the order here is the schema's
// (docs/config-reference.md).
const ParamBinding<SimParams>& binding() {
  static const ParamBinding<SimParams> bound = [] {
    ParamBinding<SimParams> b;
    addRunParams(b);
    addRouteAndForestParams(b);
    addGroundAndMineParams(b);
    addIndoorParams(b);
    addVehicleParams(b);
    addHandCarriedParams(b);
    addRadarGeometryParams(b);
    addRadarPowerParams(b);
    addRadarDetectionModelParams(b);
    addImuAndAhrsParams(b);
    addSpinningRadarParams(b);
    addCacheParams(b);
    return b;
  }();
  return bound;
}

Eigen::Vector3d toVector3(const std::vector<double>& v, const char* key, double scale = 1.0) {
  if (v.size() != 3) throw std::invalid_argument(std::string("sim: parameter '") + key + "' needs exactly 3 values");
  return Eigen::Vector3d(v[0], v[1], v[2]) * scale;
}

// The source's value (a profile's or a detection model's) unless the field was set (anything but
// kFromProfile), checked against the field's range (the schema's lower bound is kFromProfile, so
// it cannot check this itself).
void applyFields(const std::vector<ProfileField>& fields, const std::vector<double>& doubles,
                 const std::vector<int>& ints, const RadarConfig& source, const char* source_key, RadarConfig& radar) {
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const ProfileField& f = fields[k];
    const double value = f.int_member ? static_cast<double>(ints[k]) : doubles[k];
    if (value != kFromProfile && (value < f.min || value > f.max)) {
      std::ostringstream what;
      what << "sim: parameter '" << f.key << "' = " << value << " is outside [" << f.min << ", " << f.max
           << "]; -1 takes the " << source_key << "'s value";
      throw std::invalid_argument(what.str());
    }
    if (f.int_member)
      radar.*f.int_member = value == kFromProfile ? source.*f.int_member : ints[k];
    else
      radar.*f.double_member = value == kFromProfile ? source.*f.double_member : value * f.to_config;
  }
}

void applyProfile(const SimParams& o, RadarConfig& radar) {
  applyFields(kProfileFields, o.profile_double, o.profile_int, radarProfileConfig(o.radar_profile), "radar_profile",
              radar);
}

void applyDetectionModel(const SimParams& o, RadarConfig& radar) {
  RadarConfig model = radarDetectionModelConfig(o.radar_detection_model);
  const RadarConfig profile = radarProfileConfig(o.radar_profile);
  for (const auto member : kProfileDetectorMembers)
    if (profile.*member > 0.0) model.*member = profile.*member;
  applyFields(kModelFields, o.model_double, {}, model, "radar_detection_model", radar);
  radar.power_fluctuation = model.power_fluctuation;
  for (const auto& [name, value] : kFluctuations)
    if (name == o.radar_power_fluctuation) radar.power_fluctuation = value;
}

const char* fluctuationName(PowerFluctuation f) {
  for (const auto& [name, value] : kFluctuations)
    if (value == f) return name.c_str();
  return "none";
}

// Read with the profile name checked first: the binding's own message for a bad choice does not
// list the profiles (the runtime's validation does, but library users call this directly).
SimParams readParams(const Params& params) {
  if (params.has("radar_profile")) radarProfileConfig(params.getString("radar_profile"));
  if (params.has("radar_detection_model")) radarDetectionModelConfig(params.getString("radar_detection_model"));
  SimParams o;
  binding().readInto(params, o);
  return o;
}

SimConfig toConfig(const SimParams& o, std::uint64_t run_seed) {
  SimConfig c = o.config;
  applyProfile(o, c.radar);
  applyDetectionModel(o, c.radar);
  c.seed = o.seed == kSeedFromRun ? run_seed : static_cast<std::uint64_t>(o.seed);
  c.radar.mount_xyz_m = toVector3(o.radar_mount_xyz_m, "radar_mount_xyz_m");
  c.radar.mount_rpy_rad = toVector3(o.radar_mount_rpy_deg, "radar_mount_rpy_deg", kDegToRad);
  c.imu.mount_xyz_m = toVector3(o.imu_mount_xyz_m, "imu_mount_xyz_m");
  c.imu.mount_rpy_rad = toVector3(o.imu_mount_rpy_deg, "imu_mount_rpy_deg", kDegToRad);
  c.spinning.mount_xyz_m = toVector3(o.spinning_mount_xyz_m, "spinning_mount_xyz_m");
  return c;
}

}  // namespace

ParamSchema simParamSchema() {
  ParamSchema s;
  const SimParams defaults;  // named: declare()'s default argument SimParams{} trips GCC's -Wmaybe-uninitialized
  binding().declare(s, defaults);
  return s;
}

SimConfig simConfigFromParams(const Params& params, std::uint64_t run_seed) {
  return toConfig(readParams(params), run_seed);
}

Params simResolvedParams(const Params& params) {
  const SimConfig c = toConfig(readParams(params), 0);
  std::map<std::string, ParamValue> values = params.values();
  values.erase("radar_profile");
  for (const ProfileField& f : kProfileFields) {
    if (f.int_member) {
      values[f.key] = static_cast<std::int64_t>(c.radar.*f.int_member);
    } else {
      // Rounded to 1e-9 like ParamBinding::addAngle: 100 deg reads back as 100, not 100.00000000000001.
      const double v = c.radar.*f.double_member / f.to_config;
      values[f.key] = f.to_config == 1.0 ? v : std::round(v * 1e9) / 1e9;
    }
  }
  values.erase("radar_detection_model");
  for (const ProfileField& f : kModelFields) values[f.key] = c.radar.*f.double_member;
  values["radar_power_fluctuation"] = std::string(fluctuationName(c.radar.power_fluctuation));
  return Params(std::move(values));
}

SimCacheOptions simCacheOptionsFromParams(const Params& params) { return readParams(params).cache; }

bool simParamChangesOutput(const std::string& key) { return key != kUseCacheKey && key != kCacheMaxSizeKey; }

Params simDefaultParams() {
  Params p;
  const ParamSchema schema = simParamSchema();
  for (const auto& spec : schema.specs()) p.set(spec.key, spec.default_value);
  return p;
}

}  // namespace rslam::sim
