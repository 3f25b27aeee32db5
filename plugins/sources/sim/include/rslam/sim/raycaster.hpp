// Ray casting against the world with Intel Embree 3: one static scene (the world mesh, built
// once) and one small dynamic scene (the moving boxes, updated per scan). Embree types stay in
// the .cpp so users of this header need no Embree include path.
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "rslam/sim/world.hpp"

namespace rslam::sim {

struct RayHit {
  bool hit = false;
  float range_m = 0.0f;
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  // unit, facing the ray origin
  Material material = Material::Ground;
  int mover = -1;  // index into World::movers, -1 for static geometry
};

// How rays are handed to Embree (measured in benchmarks/sim; Packet16 is the default).
enum class CastMode { Single, Stream, Packet16 };

class RayCaster {
 public:
  explicit RayCaster(const World& world);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Places the moving boxes at their positions at time t (call before casting a scan).
  void updateMovers(double t_s);
  // State of mover `index` (as World::movers) at time t.
  void moverState(int index, double t_s, Eigen::Isometry3d& T_world_box, Eigen::Vector3d& velocity_mps) const;
  void setMode(CastMode mode) { mode_ = mode; }
  CastMode mode() const { return mode_; }
  // Casts rays from one origin along unit directions (world frame), nearest hit in [tnear, tfar].
  void cast(const Eigen::Vector3f& origin, const std::vector<Eigen::Vector3f>& directions, float tnear_m, float tfar_m,
            std::vector<RayHit>& hits) const;
  // Casts rays with individual origins.
  void cast(const std::vector<Eigen::Vector3f>& origins, const std::vector<Eigen::Vector3f>& directions, float tnear_m,
            float tfar_m, std::vector<RayHit>& hits) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CastMode mode_ = CastMode::Packet16;
};

}  // namespace rslam::sim
