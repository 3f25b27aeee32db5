// Helpers of the Oxford polar tests: scratch folders and synthetic polar scans shaped like the
// dataset's (400 azimuths turning clockwise, per-row capture stamps across a 0.25 s revolution),
// with fewer range bins so that the files stay small.
#pragma once
#include <gtest/gtest.h>
#include <rslam/geometry.hpp>
#include <rslam/types.hpp>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "rslam/oxford/polar_png.hpp"
#include "rslam/testing/scratch.hpp"

namespace rslam::oxford::test {

using rslam::kPi;                                     // rslam/geometry.hpp
constexpr StampNs kStart_ns = 1547131046353776000LL;  // an Oxford-like µs epoch stamp
constexpr StampNs kPeriod_ns = 250000000LL;           // 4 Hz

// A fresh folder per test under the gtest temporary folder.
inline std::filesystem::path scratchDir() { return rslam::testing::scratchDir("rslam_oxford"); }

// Scan k: stamps on the µs grid and azimuths on the encoder grid when `on_grid`, else off both
// (ns stamps, arbitrary angles) to exercise the rounding; power covers [-5, 300] (clamped on write).
inline PolarScan syntheticScan(int k, int rows = 400, int bins = 200, bool on_grid = true,
                               const PolarFormat& f = PolarFormat{}) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(1000 + k));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PolarScan s;
  s.stamp_ns = kStart_ns + k * kPeriod_ns + (on_grid ? 0 : 123);
  s.range_resolution_m = f.range_resolution_m;
  s.bins = bins;
  for (int r = 0; r < rows; ++r) {
    // Encoder step r·N/rows; azimuthFromEncoder makes it clockwise like the Navtech.
    const auto enc = static_cast<std::uint16_t>((static_cast<long long>(r) * f.encoder_size) / rows);
    const double step = 2.0 * kPi / f.encoder_size;
    const double az = azimuthFromEncoder(enc, f) + (on_grid ? 0.0 : 0.37 * step);
    s.azimuth_rad.push_back(az);
    s.azimuth_stamp_ns.push_back(s.stamp_ns + (kPeriod_ns * r) / rows + (on_grid ? 0 : 499));
    for (int b = 0; b < bins; ++b) s.power.push_back(static_cast<float>(-5.0 + 305.0 * u(rng)));
  }
  return s;
}

// Absolute poses with some roll and pitch, as ground truth of scan k.
inline Eigen::Isometry3d truePose(int k) {
  const double t = 0.25 * k;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.02 * std::sin(t), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.01 * std::cos(2 * t), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(5.0 * std::sin(0.3 * t), 5.0 * (1.0 - std::cos(0.3 * t)), 0.1 * std::sin(t));
  return T;
}

// Writes n synthetic scans and their ground truth as a dataset folder.
inline void writeDataset(const std::filesystem::path& dir, int n, int bins = 200) {
  FolderWriter w(dir.string(), PolarFormat{});
  std::vector<StampedPose> gt;
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(w.write(syntheticScan(k, 400, bins)));
    gt.push_back({kStart_ns + k * kPeriod_ns, truePose(k)});
  }
  w.finish(gt);
}

// Cyclic angle difference in (−π, π].
inline double angleDiff(double a, double b) {
  double d = std::fmod(a - b, 2.0 * kPi);
  if (d > kPi) d -= 2.0 * kPi;
  if (d <= -kPi) d += 2.0 * kPi;
  return d;
}

inline double poseError(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return (A.matrix() - B.matrix()).cwiseAbs().maxCoeff();
}

}  // namespace rslam::oxford::test
