// Deterministic randomness helpers. Lattice noise is a pure function of (seed, position), so the
// terrain seen by the wheels and the mesh seen by the radar agree exactly, independent of the
// order in which anything is generated.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <rslam/geometry.hpp>
#include <string_view>

namespace rslam::sim {

using rslam::splitmix64;  // rslam/geometry.hpp

// Seed of an independent stream: one per subsystem (world, route, radar, imu, ...), so adding
// draws to one subsystem never changes another's numbers.
inline std::uint64_t streamSeed(std::uint64_t seed, std::string_view subsystem, std::uint64_t index = 0) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the name
  for (char c : subsystem) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return splitmix64(splitmix64(seed ^ h) + index);
}

inline std::mt19937_64 makeRng(std::uint64_t seed, std::string_view subsystem, std::uint64_t index = 0) {
  return std::mt19937_64(streamSeed(seed, subsystem, index));
}

// Uniform in [-1, 1] from an integer lattice point.
inline double latticeValue(std::uint64_t seed, std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  std::uint64_t h = splitmix64(seed ^ static_cast<std::uint64_t>(ix) * 0x8DA6B343ULL);
  h = splitmix64(h ^ static_cast<std::uint64_t>(iy) * 0xD8163841ULL);
  h = splitmix64(h ^ static_cast<std::uint64_t>(iz) * 0xCB1AB31FULL);
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// Quintic fade: C2-continuous, so vehicle accelerations derived from the terrain stay bounded.
inline double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Value noise in [-1, 1] with unit feature size.
class ValueNoise {
 public:
  explicit ValueNoise(std::uint64_t seed = 0) : seed_(seed) {}

  double at(double x) const { return at(x, 0.5, 0.5); }
  double at(double x, double y) const { return at(x, y, 0.5); }
  double at(double x, double y, double z) const {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy),
               iz = static_cast<std::int64_t>(fz);
    const double u = fade(x - fx), v = fade(y - fy), w = fade(z - fz);
    auto L = [&](int dx, int dy, int dz) { return latticeValue(seed_, ix + dx, iy + dy, iz + dz); };
    auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    const double x00 = lerp(L(0, 0, 0), L(1, 0, 0), u), x10 = lerp(L(0, 1, 0), L(1, 1, 0), u);
    const double x01 = lerp(L(0, 0, 1), L(1, 0, 1), u), x11 = lerp(L(0, 1, 1), L(1, 1, 1), u);
    return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
  }
  // Two octaves: large features plus half-size detail, still in about [-1, 1].
  double fbm(double x, double y, double z = 0.5) const {
    return 0.7 * at(x, y, z) + 0.3 * at(2.03 * x + 17.1, 2.03 * y - 5.3, 2.03 * z + 3.7);
  }

 private:
  std::uint64_t seed_;
};

}  // namespace rslam::sim
