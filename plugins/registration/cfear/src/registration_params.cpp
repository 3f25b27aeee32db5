#include <cmath>

#include "rslam/registration/cfear_registration.hpp"

namespace rslam::cfear {

void addRegistrationParams(ParamSchema& s) {
  const RegistrationOptions d;
  s.add("cost", "p2l", "", "Residual: p2p point-to-point, p2l point-to-line/plane, p2d point-to-distribution.")
      .choices({"p2p", "p2l", "p2d"});
  s.add("loss", "huber", "", "Robust loss (CFEAR: Huber 0.1; Cauchy 0.1 for long windows).")
      .choices({"huber", "cauchy", "none"});
  s.add("loss_scale", d.loss_scale, "m", "Scale of the robust loss on the residual.").min(1e-9);
  s.add("p2d_regularisation_m2", d.p2d_regularisation_m2, "m^2",
        "lambda_reg in Sigma' = lambda_reg I + R Sigma_t R^T (p2d); larger flattens the weighting of thin Gaussians.")
      .min(0.0);
  s.add("weighting", "similarity", "",
        "similarity: weight = Sim(count) + Sim(normal) + Sim(planarity); uniform: every residual weight 1.")
      .choices({"similarity", "uniform"});
  s.add("association_radius_m", d.association_radius_m, "m", "Largest source-target distance of a correspondence.")
      .min(1e-3);
  s.add("first_association_radius_m", d.first_association_radius_m, "m",
        "Association radius on the first outer iteration (poor guess).")
      .min(1e-3);
  s.add("max_normal_angle_deg", d.max_normal_angle_rad * 180.0 / M_PI, "deg", "Largest angle between paired normals.")
      .range(0.0, 180.0);
  s.add("max_inner_iterations", d.max_inner_iterations, "", "Ceres iterations per outer iteration.").range(1, 1000);
  s.add("outer_iterations", d.outer_iterations, "", "Re-association iterations (CFEAR: 3-8).").range(1, 100);
  s.add("min_relative_improvement", d.min_relative_improvement, "",
        "Stop re-associating when the cost improves by less than this.")
      .min(0.0);
  s.add("normalise_outer_cost", d.normalise_outer_cost, "",
        "Outer-loop stopping rule on the cost per correspondence (true) or CFEAR's summed cost (false).");
  s.add("min_correspondences", d.min_correspondences, "",
        "Fewer correspondences give converged=false (0: 3 for dof 2, 6 for dof 3).")
      .min(0);
  s.add("planar_fixed_axis_information", d.planar_fixed_axis_information, "",
        "dof 2: information put on z, roll, pitch (held fixed by the planar solution).")
      .min(0.0);
  addDegeneracyParams(s);
}

RegistrationOptions registrationOptionsFromParams(const Params& p, int dof) {
  RegistrationOptions o;
  o.dof = dof;
  o.cost = parseCost(p.getString("cost"));
  o.loss = parseLoss(p.getString("loss"));
  o.loss_scale = p.getDouble("loss_scale");
  o.p2d_regularisation_m2 = p.getDouble("p2d_regularisation_m2");
  o.similarity_weights = p.getString("weighting") == "similarity";
  o.association_radius_m = p.getDouble("association_radius_m");
  o.first_association_radius_m = p.getDouble("first_association_radius_m");
  o.max_normal_angle_rad = p.getAngleRad("max_normal_angle_deg");
  o.max_inner_iterations = p.getInt("max_inner_iterations");
  o.outer_iterations = p.getInt("outer_iterations");
  o.min_relative_improvement = p.getDouble("min_relative_improvement");
  o.normalise_outer_cost = p.getBool("normalise_outer_cost");
  o.min_correspondences = p.getInt("min_correspondences");
  o.planar_fixed_axis_information = p.getDouble("planar_fixed_axis_information");
  o.degeneracy = degeneracyOptionsFromParams(p);
  return o;
}

}  // namespace rslam::cfear
