// Small geometry and numeric helpers every plugin needs the same way: π and degree conversion,
// the [x y z qx qy qz qw] pose list of configs and files (one parser, one set of checks, so a
// value that passes in one plugin cannot fail in another), and the splitmix64 mixer behind seeds.
// Plain Eigen and std.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rslam {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
// Written as deg · π / 180 (not deg · (π / 180)) so that results stay bit-identical to the
// expressions they replaced.
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

// [x, y, z, qx, qy, qz, qw] → isometry. Checks: 7 values, all finite, a quaternion within 1e-3
// of unit length (a typo is an error rather than a silently rescaled rotation; it is then
// normalised). `what` names the value in the message (a parameter key, a file and line).
inline Eigen::Isometry3d poseFromList(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 7)
    throw std::invalid_argument(what + ": expected 7 numbers [x, y, z, qx, qy, qz, qw], got " +
                                std::to_string(v.size()));
  for (double d : v)
    if (!std::isfinite(d)) throw std::invalid_argument(what + ": contains a NaN or infinite number");
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (std::abs(q.norm() - 1.0) > 1e-3)
    throw std::invalid_argument(what + ": the quaternion [qx, qy, qz, qw] is not unit (norm " +
                                std::to_string(q.norm()) + ")");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return T;
}

// The inverse of poseFromList: [x, y, z, qx, qy, qz, qw] with a unit quaternion.
inline std::vector<double> poseToList(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.rotation());
  return {T.translation().x(), T.translation().y(), T.translation().z(), q.x(), q.y(), q.z(), q.w()};
}

// splitmix64's finaliser (Steele, Lea & Flood 2014): decorrelates consecutive integers, e.g.
// per-node or per-scan seeds derived from one run seed.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace rslam
