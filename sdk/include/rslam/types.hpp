// Core data types of rslam: plain Eigen/std members only, so that a plugin author needs nothing
// but Eigen to use them. Time is int64 nanoseconds since the epoch of the recording; lengths are
// metres, angles radians, velocities m/s unless a name says otherwise.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rslam {

using StampNs = std::int64_t;

inline double nsToSeconds(StampNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }
inline StampNs secondsToNs(double t_s) { return static_cast<StampNs>(std::llround(t_s * 1e9)); }

// A planar pose (spinning radar, SE(2) evaluation).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Eigen::Isometry3d toIsometry3() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
    return T;
  }
  static Pose2 fromIsometry3(const Eigen::Isometry3d& T) {
    const Eigen::Matrix3d R = T.linear();
    return {T.translation().x(), T.translation().y(), std::atan2(R(1, 0), R(0, 0))};
  }
};

// An SE(3) pose with its stamp; T maps points of the child frame (usually base) into the world.
struct StampedPose {
  StampNs stamp_ns = 0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
};

// Ground truth uses the same representation; a distinct name documents intent at call sites.
using GroundTruthPose = StampedPose;

// An odometry or SLAM pose estimate. covariance is over [x y z roll pitch yaw] in the base frame;
// degraded marks a scan where the estimator fell back to a prior (e.g. too few RANSAC inliers).
struct PoseEstimate {
  StampNs stamp_ns = 0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Vector3d velocity_base_mps = Eigen::Vector3d::Zero();
  bool degraded = false;
};

// A 4D radar point cloud as a structure of arrays: every array has size() entries.
// Points are in the sensor frame of the cloud (frame_id). doppler_mps is the radial velocity of
// the point relative to the sensor, positive when the point moves away (sources convert their
// sensor's convention to this one). power_db is the return strength (dB or the sensor's unit).
struct RadarCloud {
  StampNs stamp_ns = 0;
  std::string frame_id;
  std::vector<Eigen::Vector3f> xyz_m;
  std::vector<float> doppler_mps;
  std::vector<float> power_db;
  // Optional per-point fields by name (e.g. "range", "snr_db", "noise_db"), each of size().
  std::map<std::string, std::vector<float>> extra;

  std::size_t size() const { return xyz_m.size(); }
  bool empty() const { return xyz_m.empty(); }
  void reserve(std::size_t n) {
    xyz_m.reserve(n);
    doppler_mps.reserve(n);
    power_db.reserve(n);
  }
  void push_back(const Eigen::Vector3f& p, float doppler, float power) {
    xyz_m.push_back(p);
    doppler_mps.push_back(doppler);
    power_db.push_back(power);
  }
  // Throws std::invalid_argument naming the field whose length disagrees.
  void checkConsistent() const {
    const auto n = xyz_m.size();
    if (doppler_mps.size() != n || power_db.size() != n)
      throw std::invalid_argument("RadarCloud: doppler_mps/power_db length differs from xyz_m (" + std::to_string(n) +
                                  " points)");
    for (const auto& [name, values] : extra)
      if (values.size() != n)
        throw std::invalid_argument("RadarCloud: extra field '" + name + "' has " + std::to_string(values.size()) +
                                    " values, expected " + std::to_string(n));
  }
};

// A spinning-radar polar power image: one row per azimuth, each with its own angle and capture
// time (the sensor rotates during the scan, so rows are not simultaneous).
struct PolarScan {
  StampNs stamp_ns = 0;             // stamp of the scan (first azimuth by convention)
  double range_resolution_m = 0.0;  // metres per range bin
  int bins = 0;                     // range bins per row
  std::vector<double> azimuth_rad;  // per row, in the sensor frame, counter-clockwise from x
  std::vector<StampNs> azimuth_stamp_ns;
  std::vector<float> power;  // rows × bins, row-major

  int rows() const { return static_cast<int>(azimuth_rad.size()); }
  float at(int row, int bin) const {
    return power[static_cast<std::size_t>(row) * static_cast<std::size_t>(bins) + static_cast<std::size_t>(bin)];
  }
  double binRange_m(int bin) const { return range_resolution_m * (0.5 + bin); }
};

// One IMU sample in the IMU frame. orientation is the AHRS output (world ← imu) when the sensor
// provides one; gyro-only IMUs leave it empty.
struct ImuSample {
  StampNs stamp_ns = 0;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  std::optional<Eigen::Quaterniond> orientation;
};

// A CFEAR oriented surface point: a local Gaussian of the filtered cloud around a voxel centroid.
struct SurfacePoint {
  Eigen::Vector3d mean_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double planarity = 0.0;  // log(1 + (λmax/λmin)/2)
  int count = 0;           // points that formed the Gaussian
};

// A keyframe: the unit the back end and place recognition work on. Clouds are in the base frame.
struct Keyframe {
  std::int64_t id = 0;
  StampNs stamp_ns = 0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();  // odometry estimate
  // Odometry motion from the previous keyframe (prev ← this) and its covariance.
  Eigen::Isometry3d T_prev_this = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> covariance_prev_this = Eigen::Matrix<double, 6, 6>::Identity();
  double distance_travelled_m = 0.0;  // odometry path length from the start
  // The velocity scale k the odometry divided its measured velocities by while integrating
  // T_prev_this (an odometry that estimates it online, e.g. odometry.doppler_imu calibrate_scale,
  // changes it along the run; 1 otherwise). k · (this position − previous position) is that motion
  // as measured, so a consumer chaining odometry over hundreds of metres can re-integrate earlier
  // stretches with a newer estimate instead of mixing the estimates of different times.
  double velocity_scale = 1.0;
  // Gravity direction estimate (roll/pitch) at the keyframe, world ← base rotation without yaw.
  Eigen::Quaterniond levelling = Eigen::Quaterniond::Identity();
  std::shared_ptr<const RadarCloud> cloud;   // e.g. the RANSAC inliers, base frame
  std::vector<SurfacePoint> surface_points;  // base frame
};

// A verified loop constraint between two keyframes: T_from_to maps `to` into `from`.
struct LoopConstraint {
  std::int64_t from_id = 0;
  std::int64_t to_id = 0;
  StampNs stamp_ns = 0;  // time of the query keyframe
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();
  // Information over the pose-graph residual of the edge ([dx dy dz, 2·qx 2·qy 2·qz] in the `from`
  // frame, the residual of optimizer.ceres_pose_graph's edges), as the registration measured it;
  // may be singular along unobservable directions. Used by optimizers configured to weight loops
  // by measured information.
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Identity();
  double probability = 0.0;
  // ≥ 0: this constraint replaces the detector's earlier loop from `from_id` to this keyframe — the
  // edge moved, not a new loop (a degenerate loop whose position along a tunnel's axis was a prior,
  // re-anchored when a better estimate of that prior arrived). An optimizer replaces that edge.
  std::int64_t replaces_to_id = -1;
};

// One loop candidate as a loop-closure node judged it, accepted or not (what loops.csv records).
struct LoopCandidate {
  std::int64_t query_id = 0;
  std::int64_t candidate_id = 0;
  StampNs query_stamp_ns = 0;
  StampNs candidate_stamp_ns = 0;
  int rank = 0;  // 0 = best by retrieval cost
  // Named features in a fixed order per node, e.g. d_sc, d_odom, d_align, C_f, C_o, C_a.
  std::vector<std::pair<std::string, double>> features;
  double probability = 0.0;  // verifier output
  bool accepted = false;     // became a loop constraint
  bool registration_converged = false;
  Eigen::Isometry3d T_query_candidate = Eigen::Isometry3d::Identity();
  // ≥ 0: the record of a moved edge (LoopConstraint::replaces_to_id): it takes the place of the
  // node's earlier accepted record of this query with that candidate; the run keeps the earlier
  // one in loop_revisions.csv.
  std::int64_t replaces_candidate_id = -1;
};

// A place descriptor of one keyframe (or submap of several): a dense matrix plus a retrieval key.
struct PlaceDescriptor {
  std::int64_t keyframe_id = 0;
  StampNs stamp_ns = 0;
  Eigen::MatrixXf cells;  // e.g. rings × sectors (what the descriptor is, for storage and display)
  // Compact rotation-invariant retrieval key (e.g. ScanContext's ring key): retrieval compares it
  // by L2 distance to pre-filter before the full compare(). Empty: no pre-filter (every eligible
  // entry is compared in full). One descriptor configuration gives one key size.
  Eigen::VectorXf key;
  // Query variants (Descriptor::computeQueries): the lateral shift of the origin this one was
  // built with (ScanContext's origin augmentation), metres to the left; 0 for the database's.
  double lateral_offset_m = 0.0;
  // What the descriptor that computed this precomputed for its compare() (e.g. norms, a shift
  // key), so that a retrieval does not rebuild it per candidate. Opaque to everyone else; only the
  // Descriptor object whose address is `prepared_by` reads it. May be null: compare() then works
  // from cells and key alone.
  std::shared_ptr<const void> prepared;
  const void* prepared_by = nullptr;
};

}  // namespace rslam
