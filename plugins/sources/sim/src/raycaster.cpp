#include "rslam/sim/raycaster.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace rslam::sim {

namespace {
// Never throw through Embree's C frames: report, and let the failing call's result show it.
void embreeError(void*, RTCError code, const char* str) {
  std::fprintf(stderr, "embree error %d: %s\n", static_cast<int>(code), str ? str : "");
}
constexpr int kBoxVertices = 8;
constexpr int kBoxTriangles = 12;
}  // namespace

struct RayCaster::Impl {
  const World* world = nullptr;
  RTCDevice device = nullptr;
  RTCScene static_scene = nullptr;
  RTCScene dynamic_scene = nullptr;
  RTCGeometry movers_geom = nullptr;
  std::vector<Material> materials;
  std::size_t movers = 0;
  bool movers_placed = false;

  ~Impl() {
    if (static_scene) rtcReleaseScene(static_scene);
    if (dynamic_scene) rtcReleaseScene(dynamic_scene);
    if (device) rtcReleaseDevice(device);
  }

  // The rays of one cast() call and where their hits go. Pass 0 is the static scene, pass 1 the
  // movers.
  struct Batch {
    const std::vector<Eigen::Vector3f>& origins;
    const std::vector<Eigen::Vector3f>& dirs;
    float tnear, tfar;
    int passes;
    std::vector<RayHit>& hits;

    const Eigen::Vector3f& origin(std::size_t i) const { return origins.size() == 1 ? origins[0] : origins[i]; }
    // Second pass (movers) only needs to beat the static hit.
    float farOf(std::size_t i, int pass) const { return (pass == 1 && hits[i].hit) ? hits[i].range_m : tfar; }
  };

  void record(Batch& b, std::size_t i, unsigned geom, unsigned prim, float t, float nx, float ny, float nz,
              int pass) const {
    if (geom == RTC_INVALID_GEOMETRY_ID) return;
    RayHit& h = b.hits[i];
    h.hit = true;
    h.range_m = t;
    Eigen::Vector3f ng(nx, ny, nz);
    const float len = ng.norm();
    ng = len > 0 ? Eigen::Vector3f(ng / len) : Eigen::Vector3f::UnitZ();
    if (ng.dot(b.dirs[i]) > 0) ng = -ng;
    h.normal = ng;
    if (pass == 0) {
      h.material = materials[prim];
      h.mover = -1;
    } else {
      h.mover = static_cast<int>(prim / kBoxTriangles);
      h.material = world->movers[static_cast<std::size_t>(h.mover)].material;
    }
  }

  void castPacket16(Batch& b, RTCIntersectContext& ctx) const {
    const std::size_t n = b.dirs.size();
    RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (std::size_t base = 0; base < n; base += 16) {
      const std::size_t m = std::min<std::size_t>(16, n - base);
      for (int pass = 0; pass < b.passes; ++pass) {
        for (std::size_t k = 0; k < 16; ++k) {
          const std::size_t i = base + std::min(k, m - 1);
          valid[k] = k < m ? -1 : 0;
          const Eigen::Vector3f& o = b.origin(i);
          const Eigen::Vector3f& d = b.dirs[i];
          rh.ray.org_x[k] = o.x();
          rh.ray.org_y[k] = o.y();
          rh.ray.org_z[k] = o.z();
          rh.ray.dir_x[k] = d.x();
          rh.ray.dir_y[k] = d.y();
          rh.ray.dir_z[k] = d.z();
          rh.ray.tnear[k] = b.tnear;
          rh.ray.tfar[k] = b.farOf(i, pass);
          rh.ray.time[k] = 0.0f;
          rh.ray.mask[k] = 0xFFFFFFFFu;
          rh.ray.id[k] = static_cast<unsigned>(k);
          rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, pass == 0 ? static_scene : dynamic_scene, &ctx, &rh);
        for (std::size_t k = 0; k < m; ++k)
          record(b, base + k, rh.hit.geomID[k], rh.hit.primID[k], rh.ray.tfar[k], rh.hit.Ng_x[k], rh.hit.Ng_y[k],
                 rh.hit.Ng_z[k], pass);
      }
    }
  }

  // Stream: chunks of rays through rtcIntersect1M; otherwise one ray at a time.
  void castRays(Batch& b, bool stream, RTCIntersectContext& ctx) const {
    const std::size_t n = b.dirs.size();
    constexpr std::size_t kChunk = 256;
    std::vector<RTCRayHit> rh(stream ? kChunk : 1);
    const std::size_t chunk = rh.size();
    for (std::size_t base = 0; base < n; base += chunk) {
      const std::size_t m = std::min(chunk, n - base);
      for (int pass = 0; pass < b.passes; ++pass) {
        for (std::size_t k = 0; k < m; ++k) {
          const Eigen::Vector3f& o = b.origin(base + k);
          const Eigen::Vector3f& d = b.dirs[base + k];
          RTCRay& r = rh[k].ray;
          r.org_x = o.x();
          r.org_y = o.y();
          r.org_z = o.z();
          r.dir_x = d.x();
          r.dir_y = d.y();
          r.dir_z = d.z();
          r.tnear = b.tnear;
          r.tfar = b.farOf(base + k, pass);
          r.time = 0.0f;
          r.mask = 0xFFFFFFFFu;
          r.id = static_cast<unsigned>(k);
          r.flags = 0;
          rh[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh[k].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        }
        RTCScene scene = pass == 0 ? static_scene : dynamic_scene;
        if (stream)
          rtcIntersect1M(scene, &ctx, rh.data(), static_cast<unsigned>(m), sizeof(RTCRayHit));
        else
          rtcIntersect1(scene, &ctx, rh.data());
        for (std::size_t k = 0; k < m; ++k)
          record(b, base + k, rh[k].hit.geomID, rh[k].hit.primID, rh[k].ray.tfar, rh[k].hit.Ng_x, rh[k].hit.Ng_y,
                 rh[k].hit.Ng_z, pass);
      }
    }
  }
};

RayCaster::RayCaster(const World& world) : impl_(std::make_unique<Impl>()) {
  auto& I = *impl_;
  I.world = &world;
  // One thread: the simulator must run on one core and reproduce bit for bit.
  I.device = rtcNewDevice("threads=1,set_affinity=0");
  if (!I.device) throw std::runtime_error("embree: rtcNewDevice failed");
  rtcSetDeviceErrorFunction(I.device, embreeError, nullptr);

  I.static_scene = rtcNewScene(I.device);
  rtcSetSceneBuildQuality(I.static_scene, RTC_BUILD_QUALITY_HIGH);
  const Mesh& m = world.mesh;
  if (!m.triangles.empty()) {
    RTCGeometry g = rtcNewGeometry(I.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = m.vertices[i][k];
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), m.triangles.size()));
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) t[3 * i + k] = static_cast<unsigned>(m.triangles[i][k]);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(I.static_scene, g, 0);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(I.static_scene);
  I.materials = m.materials;

  I.movers = world.movers.size();
  I.dynamic_scene = rtcNewScene(I.device);
  rtcSetSceneFlags(I.dynamic_scene, RTC_SCENE_FLAG_DYNAMIC);
  if (I.movers > 0) {
    I.movers_geom = rtcNewGeometry(I.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetNewGeometryBuffer(I.movers_geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                            kBoxVertices * I.movers);
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(I.movers_geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), kBoxTriangles * I.movers));
    const unsigned faces[kBoxTriangles][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                              {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    for (std::size_t b = 0; b < I.movers; ++b)
      for (int f = 0; f < kBoxTriangles; ++f)
        for (int k = 0; k < 3; ++k)
          t[3 * (b * kBoxTriangles + f) + k] = static_cast<unsigned>(b * kBoxVertices) + faces[f][k];
    rtcAttachGeometryByID(I.dynamic_scene, I.movers_geom, 0);
    rtcReleaseGeometry(I.movers_geom);
  }
}

RayCaster::~RayCaster() = default;

void RayCaster::updateMovers(double t_s) {
  auto& I = *impl_;
  if (I.movers == 0) return;
  auto* v = static_cast<float*>(rtcGetGeometryBufferData(I.movers_geom, RTC_BUFFER_TYPE_VERTEX, 0));
  for (std::size_t b = 0; b < I.movers; ++b) {
    const MovingObject& m = I.world->movers[b];
    Eigen::Isometry3d T;
    Eigen::Vector3d vel;
    m.stateAt(t_s, T, vel);
    for (int k = 0; k < kBoxVertices; ++k) {
      // Box from 0.3 m below the path (uneven ground) to its height.
      const Eigen::Vector3d local(((k & 1) ? 0.5 : -0.5) * m.size_m.x(), ((k & 2) ? 0.5 : -0.5) * m.size_m.y(),
                                  (k & 4) ? m.size_m.z() : -0.3);
      const Eigen::Vector3d p = T * local;
      for (int c = 0; c < 3; ++c) v[3 * (b * kBoxVertices + k) + c] = static_cast<float>(p[c]);
    }
  }
  rtcUpdateGeometryBuffer(I.movers_geom, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(I.movers_geom);
  rtcCommitScene(I.dynamic_scene);
  I.movers_placed = true;
}

void RayCaster::moverState(int index, double t_s, Eigen::Isometry3d& T, Eigen::Vector3d& v) const {
  impl_->world->movers.at(static_cast<std::size_t>(index)).stateAt(t_s, T, v);
}

void RayCaster::cast(const Eigen::Vector3f& origin, const std::vector<Eigen::Vector3f>& dirs, float tnear, float tfar,
                     std::vector<RayHit>& hits) const {
  cast(std::vector<Eigen::Vector3f>(1, origin), dirs, tnear, tfar, hits);
}

void RayCaster::cast(const std::vector<Eigen::Vector3f>& origins, const std::vector<Eigen::Vector3f>& dirs, float tnear,
                     float tfar, std::vector<RayHit>& hits) const {
  const auto& I = *impl_;
  if (!I.movers_placed && I.movers > 0) const_cast<RayCaster*>(this)->updateMovers(0.0);
  hits.assign(dirs.size(), RayHit{});
  Impl::Batch batch{origins, dirs, tnear, tfar, I.movers > 0 ? 2 : 1, hits};
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  if (mode_ == CastMode::Packet16)
    I.castPacket16(batch, ctx);
  else
    I.castRays(batch, mode_ == CastMode::Stream, ctx);
}

}  // namespace rslam::sim
