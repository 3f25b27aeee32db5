// features.surface_points_3d: adds CFEAR oriented surface points (base frame) to each keyframe's
// cloud and passes the keyframe on. The computation lives in rslam_surface_points.
#include <stdexcept>

#include "rslam/plugin.hpp"
#include "rslam/surface_points/surface_points.hpp"

namespace rslam::surface {

class SurfacePoints3dNode : public Features {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.add("radius_m", 3.0, "m", "Neighbourhood radius r of each surface point (CFEAR-3: 3 m).").range(0.01, 1000.0);
    s.add("voxel_factor", 1.0, "", "f: voxel size r/f of the grid that proposes centres; larger f, denser points.")
        .range(0.1, 100.0);
    s.add("min_points", 6, "", "Neighbourhoods with fewer points give no surface point.").range(3, 1e6);
    s.add("intensity_weighting", true, "",
          "Weight points by max(power - intensity_min, 0) (normalised); false for uniform weights.");
    s.add("intensity_min", 0.0, "dB", "z_min: power that gets zero weight.");
    s.add("max_eigenvalue_ratio", 1e4, "", "Reject Gaussians more elongated than this (lambda_max/lambda_min).")
        .min(1.0);
    s.add("min_determinant", 1e-5, "m^6", "Reject Gaussians whose covariance determinant is not above this.").min(0.0);
    s.add("sensor_origin_m", std::vector<double>{0.0, 0.0, 0.0}, "m",
          "Sensor position in the keyframe cloud's (base) frame; normals are flipped towards it.");
    return s;
  }

  void configure(const Params& p, Context& context) override {
    context_ = &context;
    options_.radius_m = p.getDouble("radius_m");
    options_.voxel_factor = p.getDouble("voxel_factor");
    options_.min_points = p.getInt("min_points");
    options_.intensity_weighting = p.getBool("intensity_weighting");
    options_.intensity_min = p.getDouble("intensity_min");
    options_.max_eigenvalue_ratio = p.getDouble("max_eigenvalue_ratio");
    options_.min_determinant = p.getDouble("min_determinant");
    validate(options_);
    const auto origin = p.get<std::vector<double>>("sensor_origin_m");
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
  Context* context_ = nullptr;
  SurfacePointOptions options_;
  Eigen::Vector3d sensor_origin_m_ = Eigen::Vector3d::Zero();
};

}  // namespace rslam::surface

RSLAM_PLUGIN(rslam::surface::SurfacePoints3dNode, "features.surface_points_3d", "1.0.0",
             "CFEAR oriented surface points (intensity-weighted local Gaussians) for keyframe clouds.")
