// Test plugin `test.offset_registration`: a registration component that returns the initial
// guess shifted by a configured offset, so tests can see that its parameters arrived.
#include <rslam/sdk.hpp>

namespace {
class OffsetRegistration : public rslam::Registration {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("offset_x_m", 0.0, "m", "Added to the guess's x.");
    return s;
  }
  void configure(const rslam::Params& p, rslam::Context&) override { offset_x_m_ = p.getDouble("offset_x_m"); }
  rslam::RegistrationResult align(const rslam::AlignmentInput& source, const rslam::AlignmentInput& target,
                                  const Eigen::Isometry3d& guess) const override {
    rslam::RegistrationResult r;
    r.T_target_source = guess;
    r.T_target_source.translation().x() += offset_x_m_;
    r.converged = true;
    r.source_size = source.cloud ? static_cast<int>(source.cloud->size()) : 0;
    r.target_size = target.cloud ? static_cast<int>(target.cloud->size()) : 0;
    return r;
  }

 private:
  double offset_x_m_ = 0.0;
};
}  // namespace

RSLAM_PLUGIN(OffsetRegistration, "test.offset_registration", "1.0.0", "Test registration: guess plus an offset")
