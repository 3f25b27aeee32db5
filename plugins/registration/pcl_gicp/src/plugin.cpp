// registration.pcl_gicp: PCL Generalized-ICP on AlignmentInput::cloud, for comparison with
// registration.cfear on the same pairs (same RegistrationResult fields).
#include <rslam/sdk.hpp>

#include "rslam/registration/pcl_gicp.hpp"

namespace {

class PclGicpPlugin : public rslam::Registration {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("max_correspondence_distance_m", 2.0, "m", "Largest point distance GICP pairs (and counts as inlier).")
        .min(1e-3);
    s.add("max_iterations", 50, "", "GICP outer iterations.").range(1, 10000);
    s.add("transformation_epsilon", 1e-6, "", "Stop when the transform changes by less than this.").min(0.0);
    s.add("euclidean_fitness_epsilon", 1e-8, "m^2", "Stop when the mean squared error changes by less.").min(0.0);
    s.add("covariance_neighbours", 20, "", "Neighbours of each point's covariance.").range(3, 1000);
    s.add("dof", 3, "", "3: 6-DoF; 2: project the result onto x, y, yaw (planar clouds).").range(2, 3);
    s.add("planar_fixed_axis_information", 1e6, "", "dof 2: information on z, roll, pitch.").min(0.0);
    rslam::addDegeneracyParams(s);
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context&) override {
    o_.max_correspondence_distance_m = p.getDouble("max_correspondence_distance_m");
    o_.max_iterations = p.getInt("max_iterations");
    o_.transformation_epsilon = p.getDouble("transformation_epsilon");
    o_.euclidean_fitness_epsilon = p.getDouble("euclidean_fitness_epsilon");
    o_.covariance_neighbours = p.getInt("covariance_neighbours");
    o_.dof = p.getInt("dof");
    o_.planar_fixed_axis_information = p.getDouble("planar_fixed_axis_information");
    o_.degeneracy = rslam::degeneracyOptionsFromParams(p);
  }

  rslam::RegistrationResult align(const rslam::AlignmentInput& source, const rslam::AlignmentInput& target,
                                  const Eigen::Isometry3d& guess) const override {
    if (!source.cloud || !target.cloud)
      throw std::invalid_argument("registration.pcl_gicp needs AlignmentInput::cloud on both sides (got null)");
    return rslam::gicp::alignGicp(*source.cloud, *target.cloud, guess, o_);
  }

 private:
  rslam::gicp::GicpOptions o_;
};

}  // namespace

RSLAM_PLUGIN(PclGicpPlugin, "registration.pcl_gicp", "1.0.0",
             "PCL Generalized-ICP on the raw clouds (baseline for registration.cfear)")
