#include "rslam/param_binding.hpp"
#include "rslam/registration/cfear_registration.hpp"

namespace rslam::cfear {

namespace {

// The registration's parameters, bound once to RegistrationOptions (defaults: its initial
// values); registration.cfear and odometry.cfear both declare and read them through this.
const ParamBinding<RegistrationOptions>& registrationBinding() {
  static const ParamBinding<RegistrationOptions> bound = [] {
    ParamBinding<RegistrationOptions> b;
    b.addChoice(
        "cost", [](auto& o) -> auto& { return o.cost; },
        std::vector<std::pair<std::string, Cost>>{
            {"p2p", Cost::PointToPoint}, {"p2l", Cost::PointToLine}, {"p2d", Cost::PointToDistribution}},
        "Residual: p2p point-to-point, p2l point-to-line/plane, p2d point-to-distribution.");
    b.addChoice(
        "loss", [](auto& o) -> auto& { return o.loss; },
        std::vector<std::pair<std::string, Loss>>{
            {"huber", Loss::Huber}, {"cauchy", Loss::Cauchy}, {"none", Loss::None}},
        "Robust loss (CFEAR: Huber 0.1; Cauchy 0.1 for long windows).");
    b.add(
         "loss_scale", [](auto& o) -> auto& { return o.loss_scale; }, "m", "Scale of the robust loss on the residual.")
        .min(1e-9);
    b.add(
         "p2d_regularisation_m2", [](auto& o) -> auto& { return o.p2d_regularisation_m2; }, "m^2",
         "lambda_reg in Sigma' = lambda_reg I + R Sigma_t R^T (p2d); larger flattens the weighting of thin Gaussians.")
        .min(0.0);
    b.addChoice(
        "weighting", [](auto& o) -> auto& { return o.similarity_weights; },
        std::vector<std::pair<std::string, bool>>{{"similarity", true}, {"uniform", false}},
        "similarity: weight = Sim(count) + Sim(normal) + Sim(planarity); uniform: every residual weight 1.");
    b.add(
         "association_radius_m", [](auto& o) -> auto& { return o.association_radius_m; }, "m",
         "Largest source-target distance of a correspondence.")
        .min(1e-3);
    b.add(
         "first_association_radius_m", [](auto& o) -> auto& { return o.first_association_radius_m; }, "m",
         "Association radius on the first outer iteration (poor guess).")
        .min(1e-3);
    b.addAngle(
         "max_normal_angle_deg", [](auto& o) -> auto& { return o.max_normal_angle_rad; },
         "Largest angle between paired normals.")
        .range(0.0, 180.0);
    b.add(
         "max_inner_iterations", [](auto& o) -> auto& { return o.max_inner_iterations; }, "",
         "Ceres iterations per outer iteration.")
        .range(1, 1000);
    b.add(
         "outer_iterations", [](auto& o) -> auto& { return o.outer_iterations; }, "",
         "Re-association iterations (CFEAR: 3-8).")
        .range(1, 100);
    b.add(
         "min_relative_improvement", [](auto& o) -> auto& { return o.min_relative_improvement; }, "",
         "Stop re-associating when the cost improves by less than this.")
        .min(0.0);
    b.add(
        "normalise_outer_cost", [](auto& o) -> auto& { return o.normalise_outer_cost; }, "",
        "Outer-loop stopping rule on the cost per correspondence (true) or CFEAR's summed cost (false).");
    b.add(
         "min_correspondences", [](auto& o) -> auto& { return o.min_correspondences; }, "",
         "Fewer correspondences give converged=false (0: 3 for dof 2, 6 for dof 3).")
        .min(0);
    b.add(
         "planar_fixed_axis_information", [](auto& o) -> auto& { return o.planar_fixed_axis_information; }, "",
         "dof 2: information put on z, roll, pitch (held fixed by the planar solution).")
        .min(0.0);
    return b;
  }();
  return bound;
}

}  // namespace

void addRegistrationParams(ParamSchema& s) {
  registrationBinding().declare(s);
  addDegeneracyParams(s);
}

RegistrationOptions registrationOptionsFromParams(const Params& p, int dof) {
  RegistrationOptions o;
  o.dof = dof;
  registrationBinding().readInto(p, o);
  o.degeneracy = degeneracyOptionsFromParams(p);
  return o;
}

}  // namespace rslam::cfear
