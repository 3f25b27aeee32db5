// registration.pcl_gicp: PCL Generalized-ICP on AlignmentInput::cloud, for comparison with
// registration.cfear on the same pairs (same RegistrationResult fields).
#include <rslam/param_binding.hpp>
#include <rslam/sdk.hpp>

#include "rslam/registration/pcl_gicp.hpp"

namespace {

class PclGicpPlugin : public rslam::Registration {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    const rslam::gicp::GicpOptions defaults;
    binding().declare(s, defaults);
    rslam::addDegeneracyParams(s);
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context&) override {
    binding().readInto(p, o_);
    o_.degeneracy = rslam::degeneracyOptionsFromParams(p);
  }

  rslam::RegistrationResult align(const rslam::AlignmentInput& source, const rslam::AlignmentInput& target,
                                  const Eigen::Isometry3d& guess) const override {
    if (!source.cloud || !target.cloud)
      throw std::invalid_argument("registration.pcl_gicp needs AlignmentInput::cloud on both sides (got null)");
    return rslam::gicp::alignGicp(*source.cloud, *target.cloud, guess, o_);
  }

 private:
  // GICP's parameters, bound once to GicpOptions (defaults: its initial values); the degeneracy
  // keys are the SDK's (rslam::addDegeneracyParams).
  static const rslam::ParamBinding<rslam::gicp::GicpOptions>& binding() {
    static const rslam::ParamBinding<rslam::gicp::GicpOptions> bound = [] {
      rslam::ParamBinding<rslam::gicp::GicpOptions> b;
      b.add(
           "max_correspondence_distance_m", [](auto& o) -> auto& { return o.max_correspondence_distance_m; }, "m",
           "Largest point distance GICP pairs (and counts as inlier).")
          .min(1e-3);
      b.add(
           "max_iterations", [](auto& o) -> auto& { return o.max_iterations; }, "", "GICP outer iterations.")
          .range(1, 10000);
      b.add(
           "transformation_epsilon", [](auto& o) -> auto& { return o.transformation_epsilon; }, "",
           "Stop when the transform changes by less than this.")
          .min(0.0);
      b.add(
           "euclidean_fitness_epsilon", [](auto& o) -> auto& { return o.euclidean_fitness_epsilon; }, "m^2",
           "Stop when the mean squared error changes by less.")
          .min(0.0);
      b.add(
           "covariance_neighbours", [](auto& o) -> auto& { return o.covariance_neighbours; }, "",
           "Neighbours of each point's covariance.")
          .range(3, 1000);
      b.add(
           "dof", [](auto& o) -> auto& { return o.dof; }, "",
           "3: 6-DoF; 2: project the result onto x, y, yaw (planar clouds).")
          .range(2, 3);
      b.add(
           "planar_fixed_axis_information", [](auto& o) -> auto& { return o.planar_fixed_axis_information; }, "",
           "dof 2: information on z, roll, pitch.")
          .min(0.0);
      return b;
    }();
    return bound;
  }

  rslam::gicp::GicpOptions o_;
};

}  // namespace

RSLAM_PLUGIN(PclGicpPlugin, "registration.pcl_gicp", "1.0.0",
             "PCL Generalized-ICP on the raw clouds (baseline for registration.cfear)")
