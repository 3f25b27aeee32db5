// Configuration of the radar + IMU simulator. Every member has the default that the plugin schema
// (rslam/sim/params.hpp) documents; the schema is generated from a default-constructed SimConfig,
// so the two cannot disagree. Angles are stored in radians here even where the schema speaks
// degrees (configs are written by people, code works in radians).
#pragma once
#include <rslam/geometry.hpp>
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "rslam/types.hpp"

namespace rslam::sim {

using rslam::kPi;  // rslam/geometry.hpp
constexpr double kDegToRad = kPi / 180.0;
constexpr double kGravity_mps2 = 9.80665;

enum class WorldKind { Forest, Mine, Small, Indoor };

struct WorldConfig {
  WorldKind kind = WorldKind::Forest;
  // Scales every route length (loop perimeter, tunnel lengths) without touching widths,
  // densities or sensor models, so short runs stay as hard as long ones.
  double route_length_scale = 1.0;
  // Forest loops driven (forest/small); for the mine: 1 = the outer loop only, 2 = the outer loop
  // and the return leg through the middle cross-cut with opposite-direction revisits.
  int laps = 2;
  double world_yaw_rad = 0.0;  // rotation of the whole world and route about the vertical axis

  // Forest and small world.
  double forest_loop_length_m = 900.0;
  double small_loop_length_m = 100.0;
  double tree_density_per_m2 = 0.1;
  double trunk_radius_min_m = 0.1;
  double trunk_radius_max_m = 0.4;
  double track_width_m = 3.5;  // kept clear of trees, rocks and undergrowth
  double rock_density_per_m2 = 0.01;
  double undergrowth_density_per_m2 = 0.05;
  double forest_extent_m = 55.0;  // geometry is generated up to this distance from the route
  double ground_cell_m = 1.0;
  double hill_amplitude_m = 2.0;
  double hill_wavelength_m = 60.0;
  double bump_amplitude_m = 0.1;
  double bump_wavelength_m = 2.5;
  double ground_roughness_m = 0.05;  // per-vertex jitter seen by the radar, not by the wheels

  // Mine.
  double mine_drift_length_m = 170.0;  // long uniform sections between junctions
  double mine_crosscut_length_m = 110.0;
  double tunnel_width_min_m = 4.0;
  double tunnel_width_max_m = 6.0;
  double tunnel_height_min_m = 4.0;
  double tunnel_height_max_m = 5.0;
  double wall_roughness_m = 0.15;
  double mine_ramp_rise_m = 8.0;         // height gained along each cross-cut
  double mine_meander_m = 3.0;           // lateral bend amplitude of a drift
  double mine_fixture_spacing_m = 30.0;  // mean distance between wall fixtures (cabinets, niches)
  double tunnel_ring_spacing_m = 0.5;

  // Indoor: one floor of a building, sized after the real TI bag (docs/simulator.md "The indoor
  // world and the hand-carried route"): a corridor ring round a block of rooms, a row of rooms on
  // its far side, doors into every room.
  double indoor_length_m = 20.0;  // outer walls, x (scaled by route_length_scale)
  double indoor_width_m = 12.0;   // outer walls, y
  double indoor_corridor_width_m = 2.0;
  double indoor_room_depth_m = 4.0;  // depth of the row of rooms beyond the corridor ring
  double indoor_room_width_m = 5.0;  // nominal width of those rooms (their number rounds)
  double indoor_door_width_m = 1.2;
  double indoor_ceiling_height_m = 2.8;
  int indoor_furniture_per_room = 3;      // cabinets and tables, boxes of Material::Fixture
  double indoor_fixture_spacing_m = 6.0;  // mean distance between corridor wall fixtures, 0: none

  // Moving objects (people in the forest and indoors, vehicles and people in the mine).
  int moving_objects = 4;
};

// How the sensor rig moves: a wheeled base (the default of the outdoor worlds and the mine) or
// carried by a walking person (the indoor world's). auto: the world's own.
enum class Motion { Auto, Wheeled, HandCarried };

struct VehicleConfig {
  double cruise_speed_mps = 1.5;
  double speed_variation_mps = 0.3;
  double min_speed_mps = 1.0;
  double max_speed_mps = 2.0;
  double max_longitudinal_accel_mps2 = 0.3;
  double max_lateral_accel_mps2 = 0.4;
  double lateral_wander_m = 0.3;  // slow weaving around the route so laps do not coincide
  double wheelbase_m = 0.6;
  double track_m = 0.55;
  double start_still_s = 2.0;
  double end_still_s = 2.0;
  double corner_smoothing_m = 2.5;  // rounds route corners (tunnel junctions)

  // Hand-carried (motion: hand_carried, or auto in the indoor world): the base frame is the carried
  // rig itself, at walk_carry_height_m above the floor, x along the walking direction. The route
  // is walked with its own speed profile and stops; the gait adds a vertical bob once per step
  // (phase from the distance walked, so the step frequency is speed / step length) and a roll,
  // pitch, yaw and lateral sway once per stride (two steps), plus a slow pointing wander.
  Motion motion = Motion::Auto;
  double walk_speed_mps = 1.2;
  double walk_speed_variation_mps = 0.15;
  double walk_min_speed_mps = 1.0;
  double walk_max_speed_mps = 1.4;
  double walk_accel_mps2 = 0.5;
  double walk_lateral_accel_mps2 = 0.8;
  double walk_corner_smoothing_m = 0.5;
  double walk_lateral_wander_m = 0.1;
  double walk_stop_spacing_m = 10.0;  // mean distance between stops (exponential), 0: none
  double walk_stop_duration_s = 5.0;  // mean stop (uniform in 0.5-1.5 times this)
  double walk_carry_height_m = 1.3;
  double walk_step_length_m = 0.65;
  double walk_bob_amplitude_m = 0.015;
  double walk_lateral_sway_m = 0.02;
  double walk_roll_sway_rad = 3.5 * kDegToRad;
  double walk_pitch_sway_rad = 3.0 * kDegToRad;
  double walk_yaw_sway_rad = 2.5 * kDegToRad;
  double walk_pointing_wander_rad = 3.0 * kDegToRad;  // slow pitch and yaw wander of the hand
};

// Target power fluctuation between scans (radar_power_fluctuation): Swerling I (exponential RCS,
// many comparable scatterers) and III (chi-square with 4 degrees of freedom, one dominant
// scatterer plus small ones), linear-domain mean 1 so the mean power stays the model's.
enum class PowerFluctuation { None, Swerling1, Swerling3 };

// The defaults are the `hugin_a3` radar profile (rslam/sim/radar_profile.hpp), the simulator's
// sensor since its first version.
struct RadarConfig {
  double rate_hz = 10.0;
  double azimuth_fov_rad = 100.0 * kDegToRad;   // total, centred on the boresight
  double elevation_fov_rad = 30.0 * kDegToRad;  // total
  double min_range_m = 0.5;
  double max_range_m = 50.0;
  int azimuth_rays = 220;
  int elevation_rays = 56;
  double range_noise_m = 0.1;
  double azimuth_noise_rad = 1.0 * kDegToRad;
  double elevation_noise_rad = 2.0 * kDegToRad;
  double doppler_noise_mps = 0.1;
  // Detection budget: a real radar reports at most this many detections per scan (its CFAR peak
  // list is truncated, strongest first); 0: no cap (the Hugin A3-like default, as before profiles).
  int max_detections = 0;
  // Resolution-cell detector (a TI-like single-chip radar's processing, docs/simulator.md "Radar
  // profiles"): echoes are binned into range x Doppler cells of these sizes and at most
  // cell_max_detections of each cell, the strongest, are reported (a few angle peaks per detected
  // cell). 0 (the Hugin A3-like default): every echo is its own detection, as before profiles had
  // cells.
  double range_cell_m = 0.0;
  double doppler_cell_mps = 0.0;
  int cell_max_detections = 0;
  // Power lost in the sensor relative to the simulator's power scale (its antenna gain and
  // transmit power; the radar_power_* values are the Hugin-like scale), on every echo before the
  // threshold. 0: the Hugin A3-like default.
  double sensitivity_loss_db = 0.0;
  // 1: the reported power is the SNR above noise_floor_db (the TI driver's `intensity`); 0: the
  // power on the simulator's scale (the Hugin A3-like default).
  int report_snr = 0;
  double detection_probability = 0.9;
  double detection_incidence_exponent = 1.0;         // hard surfaces: pd *= cos(incidence)^e
  double detection_ground_incidence_exponent = 0.5;  // rough ground scatters diffusely
  double detection_range_falloff = 0.5;              // pd *= 1 - falloff * (range / max_range)^2
  double power_noise_db = 3.0;
  double range_loss_db_per_decade = 20.0;
  double power_incidence_exponent = 1.0;
  double power_ground_incidence_exponent = 0.3;
  double power_ground_db = 34.0;
  double power_trunk_db = 42.0;
  double power_rock_db = 40.0;
  double power_vegetation_db = 33.0;
  double power_wall_db = 40.0;
  double power_fixture_db = 46.0;
  double power_vehicle_db = 50.0;
  double power_person_db = 30.0;
  double ghost_probability = 0.15;  // per detection, if the specular bounce hits something
  double ghost_loss_db = 8.0;
  // Extra Doppler spread of ghosts on top of their path's Doppler: multi-bounce and sidelobe
  // ghosts do not carry the Doppler of one clean path.
  double ghost_doppler_spread_mps = 0.5;
  double clutter_fraction = 0.06;  // clutter points per detection
  double clutter_power_db = 18.0;
  double clutter_doppler_mps = 3.0;  // clutter Doppler is uniform in ±this
  double doppler_sign = 1.0;         // +1: SDK convention (positive = moving away)
  double doppler_scale_error = 0.005;
  double yaw_misalignment_rad = 0.5 * kDegToRad;  // true mount yaw minus the nominal one
  // drawn: the two errors above are drawn per seed, uniformly in ± these ranges (stream
  // "calibration"), so that no method can be tuned to one value; fixed: as given.
  bool draw_calibration_errors = false;
  double doppler_scale_error_range = 0.01;
  double yaw_misalignment_range_rad = 1.0 * kDegToRad;
  Eigen::Vector3d mount_xyz_m{0.35, 0.0, 0.75};
  Eigen::Vector3d mount_rpy_rad{0.0, 0.0, 0.0};
  bool hugin_frame = false;
  bool emit_labels = false;  // extra["label"]: 0 static, 1 moving, 2 ghost, 3 clutter
  bool emit_angles = false;  // extra["azimuth"], extra["elevation"] in radians

  // Radar-like detections (radar_detection_model, rslam/sim/radar_profile.hpp; docs/simulator.md
  // "Radar-like detections"). These defaults are the `independent` model, the simulator before
  // it: with them every scan is what it was, draw for draw.
  // Surface patches: world hit points quantised into cubes of this edge (a mover's in its own
  // frame). A patch's detectability persists from scan to scan: it keeps its state with
  // probability patch_persistence and redraws it otherwise (0: every ray drawn anew, as before).
  double patch_size_m = 0.5;
  double patch_persistence = 0.0;
  double glint_fraction = 0.0;     // share of patches that use glint_persistence instead
  double glint_persistence = 0.0;  // glints flicker: their state is (nearly) redrawn every scan
  PowerFluctuation power_fluctuation = PowerFluctuation::None;  // per patch, redrawn with its state
  // Antenna pattern: power lost at the edge of the field of view, quadratic in the angle from the
  // boresight per axis (dB, separable); applies to every return, clutter included.
  double beam_edge_loss_db = 0.0;
  // Clutter power: clutter_power_db at clutter_reference_range_m, minus this per tenfold range
  // (0: the same at every range), plus N(0, clutter_power_spread_db) drawn before the threshold.
  double clutter_range_loss_db_per_decade = 0.0;
  double clutter_reference_range_m = 1.0;
  double clutter_power_spread_db = 0.0;
  // CFAR-like threshold: only echoes at least cfar_threshold_db above noise_floor_db are
  // detected, before the detection budget (0: no threshold). The floor is where radar_like's 12 dB
  // threshold lands on 0 dB, the power of ground at 50 m (the Hugin's range) at normal incidence.
  double noise_floor_db = -12.0;
  double cfar_threshold_db = 0.0;
};

struct ImuConfig {
  double rate_hz = 200.0;
  double gyro_noise_density_dps_per_sqrt_hz = 0.01;
  double gyro_bias_stability_deg_per_h = 18.0;
  double gyro_bias_correlation_s = 100.0;
  double gyro_initial_bias_dps = 0.0;  // turn-on bias (sigma), 0: estimated away by the AHRS
  double accel_noise_density_ug_per_sqrt_hz = 60.0;
  double accel_bias_stability_ug = 15.0;
  double accel_bias_correlation_s = 100.0;
  double ahrs_roll_pitch_error_rad = 0.5 * kDegToRad;
  double ahrs_roll_pitch_correlation_s = 30.0;
  double ahrs_yaw_random_walk_deg_per_sqrt_s = 0.02;
  double ahrs_yaw_offset_rad = 0.0;  // AHRS yaw zero relative to the ground-truth world
  bool ahrs = true;
  Eigen::Vector3d mount_xyz_m{0.25, 0.0, 0.6};
  Eigen::Vector3d mount_rpy_rad{0.0, 0.0, 0.0};
};

struct SpinningConfig {
  bool enabled = false;
  double rate_hz = 4.0;
  int azimuths = 400;
  double range_resolution_m = 0.0438;
  int bins = 3768;  // ≈ 165 m
  bool counter_clockwise = false;
  double noise_floor_db = 10.0;  // receiver noise floor (mean, exponential speckle around it)
  double beam_width_rad = 1.8 * kDegToRad;
  int beam_rays = 3;       // rays per azimuth across the beam width
  int elevation_rays = 5;  // fan across the vertical beam
  double elevation_fov_rad = 6.0 * kDegToRad;
  double multipath_probability = 0.2;
  Eigen::Vector3d mount_xyz_m{0.0, 0.0, 1.2};
};

struct SimConfig {
  std::uint64_t seed = 1;
  StampNs start_time_ns = 1700000000000000000LL;
  double duration_s = 0.0;               // 0: the whole route
  std::string ground_truth_at = "both";  // radar | imu | both
  WorldConfig world;
  VehicleConfig vehicle;
  RadarConfig radar;
  ImuConfig imu;
  SpinningConfig spinning;
};

}  // namespace rslam::sim
