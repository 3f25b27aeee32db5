// Procedural worlds: a static triangle mesh with a material per triangle, moving boxes, and the
// route the vehicle drives. Generation is a pure function of (WorldConfig, seed).
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "rslam/sim/config.hpp"
#include "rslam/sim/noise.hpp"

namespace rslam::sim {

enum class Material : std::uint8_t { Ground, Trunk, Rock, Vegetation, Wall, Fixture, Vehicle, Person, Count };

const char* toString(Material m);

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<Material> materials;  // one per triangle

  std::size_t triangleCount() const { return triangles.size(); }
  int addVertex(const Eigen::Vector3d& p) {
    vertices.push_back(p.cast<float>());
    return static_cast<int>(vertices.size()) - 1;
  }
  void addTriangle(int a, int b, int c, Material m) {
    triangles.emplace_back(a, b, c);
    materials.push_back(m);
  }
  void addQuad(int a, int b, int c, int d, Material m) {
    addTriangle(a, b, c, m);
    addTriangle(a, c, d, m);
  }
};

// Smooth ground seen by the wheels (C2). The radar mesh samples the same function and adds
// per-vertex roughness on top.
struct Terrain {
  std::uint64_t seed = 0;
  double hill_amplitude_m = 0.0;
  double hill_wavelength_m = 60.0;
  double bump_amplitude_m = 0.0;
  double bump_wavelength_m = 2.5;

  double height(double x_m, double y_m) const {
    const ValueNoise hills(seed), bumps(seed + 1);
    return hill_amplitude_m * hills.fbm(x_m / hill_wavelength_m, y_m / hill_wavelength_m) +
           bump_amplitude_m * bumps.at(x_m / bump_wavelength_m, y_m / bump_wavelength_m);
  }
};

// A box moving back and forth along a polyline (a walking person, a mine vehicle).
struct MovingObject {
  Material material = Material::Person;
  Eigen::Vector3d size_m{0.5, 0.5, 1.8};  // length (along motion), width, height
  std::vector<Eigen::Vector3d> path;      // world frame, z = ground under the path
  std::vector<double> path_s;             // cumulative length of path
  double speed_mps = 1.2;
  double phase_m = 0.0;  // distance along the ping-pong cycle at t = 0

  // Pose of the box centre at the bottom face (x along motion) and its world velocity.
  void stateAt(double t_s, Eigen::Isometry3d& T_world_box, Eigen::Vector3d& velocity_mps) const;
};

struct World {
  WorldKind kind = WorldKind::Forest;
  std::string name;
  Mesh mesh;  // world frame
  std::vector<MovingObject> movers;
  Terrain terrain;  // local frame
  // Route in the local (un-rotated) frame, densely sampled, z = base height under the terrain
  // bumps (0 in the forest, the tunnel floor in the mine).
  std::vector<Eigen::Vector3d> route_local;
  double nominal_route_length_m = 0.0;
  // World frame = yaw rotation of the local frame (parameter world_yaw_deg).
  Eigen::Isometry3d T_world_local = Eigen::Isometry3d::Identity();

  double groundHeightLocal(double x_m, double y_m, double base_z_m) const {
    return base_z_m + terrain.height(x_m, y_m);
  }
};

World buildWorld(const WorldConfig& config, std::uint64_t seed);

// Polyline helpers shared by the world builders and the trajectory.
double polylineLength(const std::vector<Eigen::Vector3d>& pts);
std::vector<Eigen::Vector3d> resamplePolyline(const std::vector<Eigen::Vector3d>& pts, double spacing_m);

}  // namespace rslam::sim
