#include "rslam/quality/cfear_quality.hpp"

#include <rslam/param_binding.hpp>

#include <cmath>

#include "kdtree.hpp"

namespace rslam::quality {

double huberCost(double residual, double delta) {
  const double a = std::abs(residual);
  return a <= delta ? 0.5 * a * a : delta * (a - 0.5 * delta);
}

QualityMeasures evaluateCfearQuality(const std::vector<SurfacePoint>& source, const std::vector<SurfacePoint>& target,
                                     const Eigen::Isometry3d& T, const CfearQualityOptions& o) {
  QualityMeasures m;
  const double c_a = 0.5 * static_cast<double>(source.size() + target.size());
  double cost = 0.0;
  int correspondences = 0;
  if (!source.empty() && !target.empty()) {
    // Only finite target means enter the tree (NaN would corrupt its splits); tree index → target.
    PointVector<3> means;
    std::vector<std::size_t> target_of;
    means.reserve(target.size());
    for (std::size_t k = 0; k < target.size(); ++k)
      if (target[k].mean_m.allFinite()) {
        means.push_back(target[k].mean_m);
        target_of.push_back(k);
      }
    const PointVectorAdaptor<3> adaptor{means};
    const KdTree<3> tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));  // builds the index

    const double radius_sq = o.association_radius_m * o.association_radius_m;
    const double min_cos = std::cos(o.max_normal_angle_rad);
    const Eigen::Matrix3d R = T.linear();
    for (const auto& s : source) {
      if (!s.mean_m.allFinite()) continue;
      const Eigen::Vector3d p = T * s.mean_m;
      std::uint32_t index = 0;
      double dist_sq = 0.0;
      if (tree.knnSearch(p.data(), 1, &index, &dist_sq) != 1 || dist_sq > radius_sq) continue;
      const SurfacePoint& t = target[target_of[index]];
      // Normals are unit by construction; normalising again keeps the residual in metres even
      // for hand-made input, and a zero normal (no direction) cannot form a P2L residual.
      const double n_t_norm = t.normal.norm();
      if (!(n_t_norm > 1e-12)) continue;
      const Eigen::Vector3d n_t = t.normal / n_t_norm;
      if (o.use_normal_check) {
        const Eigen::Vector3d n_s = R * s.normal;
        const double n_s_norm = n_s.norm();
        if (!(n_s_norm > 1e-12)) continue;
        const double c = n_t.dot(n_s) / n_s_norm;
        if ((o.normal_ignore_sign ? std::abs(c) : c) < min_cos) continue;
      }
      cost += huberCost(n_t.dot(p - t.mean_m), o.huber_delta);
      ++correspondences;
    }
  }
  m.values = {{"C_f", cost}, {"C_o", static_cast<double>(correspondences)}, {"C_a", c_a}};
  m.valid = correspondences > 0;
  return m;
}

namespace {

// The measure's parameters, bound once to CfearQualityOptions (defaults: its initial values).
const ParamBinding<CfearQualityOptions>& cfearQualityBinding() {
  static const ParamBinding<CfearQualityOptions> bound = [] {
    ParamBinding<CfearQualityOptions> b;
    b.add(
         "association_radius_m", [](auto& o) -> auto& { return o.association_radius_m; }, "m",
         "A source surface point pairs with its nearest target surface point only within this distance.")
        .range(1e-3, 100.0);
    b.add(
        "use_normal_check", [](auto& o) -> auto& { return o.use_normal_check; }, "",
        "Reject correspondences whose normals differ by more than max_normal_angle_deg.");
    b.addAngle(
         "max_normal_angle_deg", [](auto& o) -> auto& { return o.max_normal_angle_rad; },
         "Largest angle between corresponding normals.")
        .range(0.0, 180.0);
    b.add(
        "normal_ignore_sign", [](auto& o) -> auto& { return o.normal_ignore_sign; }, "",
        "Compare normals up to sign (surfaces seen from opposite sides still match).");
    b.add(
         "huber_delta", [](auto& o) -> auto& { return o.huber_delta; }, "m",
         "Huber loss scale on the point-to-line residual (TBV: 0.3).")
        .range(1e-6, 100.0);
    return b;
  }();
  return bound;
}

}  // namespace

ParamSchema CfearQuality::schema() {
  ParamSchema s;
  cfearQualityBinding().declare(s);
  return s;
}

CfearQualityOptions CfearQuality::optionsFrom(const Params& p) {
  CfearQualityOptions o;
  cfearQualityBinding().readInto(p, o);
  return o;
}

}  // namespace rslam::quality
