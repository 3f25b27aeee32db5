// features.surface_points_3d: adds CFEAR oriented surface points (base frame) to each keyframe's
// cloud and passes the keyframe on. The computation lives in rslam_surface_points.
#include <stdexcept>

#include "rslam/param_binding.hpp"
#include "rslam/plugin.hpp"
#include "rslam/surface_points/surface_points.hpp"

namespace rslam::surface {

// Every parameter, bound once: the defaults are these initial values.
struct Options {
  SurfacePointOptions surface;
  std::vector<double> sensor_origin_m{0.0, 0.0, 0.0};
};

class SurfacePoints3dNode : public Features {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    const Options defaults;
    binding().declare(s, defaults);
    return s;
  }

  void configure(const Params& p, Context& context) override {
    context_ = &context;
    Options o;
    binding().readInto(p, o);
    options_ = o.surface;
    validate(options_);
    const auto& origin = o.sensor_origin_m;
    if (origin.size() != 3)
      throw std::invalid_argument("sensor_origin_m: expected 3 values [x, y, z], got " + std::to_string(origin.size()));
    sensor_origin_m_ = Eigen::Vector3d(origin[0], origin[1], origin[2]);
  }

  std::vector<PortSpec> inputs() const override {
    return {{"keyframe", DataKind::Keyframe, "keyframes with a cloud in the base frame", false}};
  }
  std::vector<PortSpec> outputs() const override {
    return {{"keyframe", DataKind::Keyframe, "the same keyframes with surface_points filled (base frame)", false}};
  }

  void process(std::size_t, const Message& msg, Emitter& out) override {
    const auto* in = msg.get<Keyframe>();
    if (!in) return;
    Keyframe kf = *in;  // the cloud is shared, not copied
    if (kf.cloud) {
      kf.surface_points = computeSurfacePoints3d(*kf.cloud, sensor_origin_m_, options_);
    } else {
      kf.surface_points.clear();
      context_->count("keyframes_without_cloud");
    }
    if (kf.surface_points.empty()) context_->count("keyframes_without_surface_points");
    context_->count("surface_points", static_cast<double>(kf.surface_points.size()));
    out.emit(0, makeMessage(msg.stamp_ns, std::move(kf)));
  }

 private:
  static const ParamBinding<Options>& binding() {
    static const ParamBinding<Options> bound = [] {
      ParamBinding<Options> b;
      b.add(
           "radius_m", [](auto& o) -> auto& { return o.surface.radius_m; }, "m",
           "Neighbourhood radius r of each surface point (CFEAR-3: 3 m).")
          .range(0.01, 1000.0);
      b.add(
           "voxel_factor", [](auto& o) -> auto& { return o.surface.voxel_factor; }, "",
           "f: voxel size r/f of the grid that proposes centres; larger f, denser points.")
          .range(0.1, 100.0);
      b.add(
           "min_points", [](auto& o) -> auto& { return o.surface.min_points; }, "",
           "Neighbourhoods with fewer points give no surface point.")
          .range(3, 1e6);
      b.add(
          "intensity_weighting", [](auto& o) -> auto& { return o.surface.intensity_weighting; }, "",
          "Weight points by max(power - intensity_min, 0) (normalised); false for uniform weights.");
      b.add(
          "intensity_min", [](auto& o) -> auto& { return o.surface.intensity_min; }, "dB",
          "z_min: power that gets zero weight.");
      b.add(
           "max_eigenvalue_ratio", [](auto& o) -> auto& { return o.surface.max_eigenvalue_ratio; }, "",
           "Reject Gaussians more elongated than this (lambda_max/lambda_min).")
          .min(1.0);
      b.add(
           "min_determinant", [](auto& o) -> auto& { return o.surface.min_determinant; }, "m^6",
           "Reject Gaussians whose covariance determinant is not above this.")
          .min(0.0);
      b.add(
          "sensor_origin_m", [](auto& o) -> auto& { return o.sensor_origin_m; }, "m",
          "Sensor position in the keyframe cloud's (base) frame; normals are flipped towards it.");
      return b;
    }();
    return bound;
  }

  Context* context_ = nullptr;
  SurfacePointOptions options_;
  Eigen::Vector3d sensor_origin_m_ = Eigen::Vector3d::Zero();
};

}  // namespace rslam::surface

RSLAM_PLUGIN(rslam::surface::SurfacePoints3dNode, "features.surface_points_3d", "1.0.0",
             "CFEAR oriented surface points (intensity-weighted local Gaussians) for keyframe clouds.")
