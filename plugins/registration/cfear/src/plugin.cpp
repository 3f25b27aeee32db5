// registration.cfear: the CFEAR surface-point registration as a component plugin, created by
// nodes (odometry, loop closure) through Context::create<rslam::Registration>.
#include <rslam/sdk.hpp>

#include "rslam/registration/cfear_registration.hpp"

namespace {

class CfearRegistrationPlugin : public rslam::Registration {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("dof", 2, "", "2: x, y, yaw (spinning radar, points use x, y); 3: x, y, z, roll, pitch, yaw (4D radar).")
        .range(2, 3);
    s.add("cost", "p2l", "", "Residual: p2p point-to-point, p2l point-to-line/plane, p2d point-to-distribution.")
        .choices({"p2p", "p2l", "p2d"});
    s.add("loss", "huber", "", "Robust loss (CFEAR: Huber 0.1; Cauchy 0.1 for long windows).")
        .choices({"huber", "cauchy", "none"});
    s.add("loss_scale", 0.1, "m", "Scale of the robust loss on the residual.").min(1e-9);
    s.add("p2d_regularisation_m2", 0.1, "m^2",
          "lambda_reg in Sigma' = lambda_reg I + R Sigma_t R^T (p2d); larger flattens the weighting of thin Gaussians.")
        .min(0.0);
    s.add("weighting", "similarity", "",
          "similarity: weight = Sim(count) + Sim(normal) + Sim(planarity); uniform: every residual weight 1.")
        .choices({"similarity", "uniform"});
    s.add("association_radius_m", 2.0, "m", "Largest source-target distance of a correspondence.").min(1e-3);
    s.add("first_association_radius_m", 4.0, "m", "Association radius on the first outer iteration (poor guess).")
        .min(1e-3);
    s.add("max_normal_angle_deg", 30.0, "deg", "Largest angle between paired normals.").range(0.0, 180.0);
    s.add("max_inner_iterations", 20, "", "Ceres iterations per outer iteration.").range(1, 1000);
    s.add("outer_iterations", 8, "", "Re-association iterations (CFEAR: 3-8).").range(1, 100);
    s.add("min_relative_improvement", 1e-5, "", "Stop re-associating when the cost improves by less than this.")
        .min(0.0);
    s.add("min_correspondences", 0, "", "Fewer correspondences give converged=false (0: 3 for dof 2, 6 for dof 3).")
        .min(0);
    s.add("planar_fixed_axis_information", 1e6, "",
          "dof 2: information put on z, roll, pitch (held fixed by the planar solution).")
        .min(0.0);
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context&) override {
    rslam::cfear::RegistrationOptions o;
    o.dof = p.getInt("dof");
    o.cost = rslam::cfear::parseCost(p.getString("cost"));
    o.loss = rslam::cfear::parseLoss(p.getString("loss"));
    o.loss_scale = p.getDouble("loss_scale");
    o.p2d_regularisation_m2 = p.getDouble("p2d_regularisation_m2");
    o.similarity_weights = p.getString("weighting") == "similarity";
    o.association_radius_m = p.getDouble("association_radius_m");
    o.first_association_radius_m = p.getDouble("first_association_radius_m");
    o.max_normal_angle_rad = p.getAngleRad("max_normal_angle_deg");
    o.max_inner_iterations = p.getInt("max_inner_iterations");
    o.outer_iterations = p.getInt("outer_iterations");
    o.min_relative_improvement = p.getDouble("min_relative_improvement");
    o.min_correspondences = p.getInt("min_correspondences");
    o.planar_fixed_axis_information = p.getDouble("planar_fixed_axis_information");
    registration_ = std::make_unique<rslam::cfear::CfearRegistration>(o);
  }

  rslam::RegistrationResult align(const rslam::AlignmentInput& source, const rslam::AlignmentInput& target,
                                  const Eigen::Isometry3d& initial_guess_target_source) const override {
    if (!registration_) throw std::logic_error("registration.cfear: align() called before configure()");
    return registration_->align(source.surface_points, target.surface_points, initial_guess_target_source).result;
  }

 private:
  std::unique_ptr<rslam::cfear::CfearRegistration> registration_;
};

}  // namespace

RSLAM_PLUGIN(CfearRegistrationPlugin, "registration.cfear", "1.0.0",
             "CFEAR surface-point registration (2D or 3D; p2p/p2l/p2d; Ceres)")
