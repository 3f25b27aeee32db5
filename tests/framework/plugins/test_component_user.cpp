// Test plugin `test.component_user`: a features node that creates a registration component from
// its `registration` parameter and counts the x offset the component returns.
#include <rslam/sdk.hpp>

namespace {
class ComponentUser : public rslam::Features {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.addComponent("registration", rslam::Role::Registration, "test.offset_registration", "The registration to call.");
    return s;
  }
  void configure(const rslam::Params& p, rslam::Context& ctx) override {
    const auto ref = p.getComponent("registration");
    registration_ = ctx.create<rslam::Registration>(ref.plugin, rslam::Role::Registration, ref.params_yaml);
    ctx_ = &ctx;
  }
  std::vector<rslam::PortSpec> inputs() const override { return {{"cloud", rslam::DataKind::RadarCloud, ""}}; }
  std::vector<rslam::PortSpec> outputs() const override { return {{"cloud", rslam::DataKind::RadarCloud, ""}}; }
  void process(std::size_t, const rslam::Message& msg, rslam::Emitter& out) override {
    rslam::AlignmentInput in;
    in.cloud = msg.share<rslam::RadarCloud>();
    const auto r = registration_->align(in, in, Eigen::Isometry3d::Identity());
    ctx_->count("offset_x_m_sum", r.T_target_source.translation().x());
    out.emit(0, msg);
  }

 private:
  std::shared_ptr<rslam::Registration> registration_;
  rslam::Context* ctx_ = nullptr;
};
}  // namespace

RSLAM_PLUGIN(ComponentUser, "test.component_user", "1.0.0", "Test node that uses a registration component")
