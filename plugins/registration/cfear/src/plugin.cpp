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
    rslam::cfear::addRegistrationParams(s);
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context&) override {
    const rslam::cfear::RegistrationOptions o = rslam::cfear::registrationOptionsFromParams(p, p.getInt("dof"));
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
