// Test plugin whose constructor throws: the loader must report it, not crash.
#include <rslam/sdk.hpp>

#include <stdexcept>

namespace {
class Broken : public rslam::Features {
 public:
  Broken() { throw std::runtime_error("constructor failed on purpose"); }
  static rslam::ParamSchema schema() { return {}; }
  void configure(const rslam::Params&, rslam::Context&) override {}
  std::vector<rslam::PortSpec> outputs() const override { return {}; }
  void process(std::size_t, const rslam::Message&, rslam::Emitter&) override {}
};
}  // namespace

RSLAM_PLUGIN(Broken, "test.factory_throws", "1.0.0", "Test plugin whose factory throws")
