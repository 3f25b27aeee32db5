// Test plugin `test.thrower`: a features node that fails on the N-th message, or in configure —
// with a std::exception, with something that is not one (an int), or by crashing (a null-pointer
// write, abort()).
#include <rslam/sdk.hpp>

#include <cstdlib>
#include <stdexcept>

namespace {
class Thrower : public rslam::Features {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("throw_at", 3, "", "Throw while processing this message (0-based).").min(0);
    s.add("throw_in_configure", false, "", "Throw from configure() instead.");
    s.add("failure", "exception", "", "How it fails: exception (std::runtime_error), int (throw 42), segfault, abort.")
        .choices({"exception", "int", "segfault", "abort"});
    return s;
  }
  void configure(const rslam::Params& p, rslam::Context&) override {
    if (p.getBool("throw_in_configure")) throw std::invalid_argument("configure refused the parameters");
    throw_at_ = p.getInt("throw_at");
    failure_ = p.getString("failure");
  }
  std::vector<rslam::PortSpec> inputs() const override { return {{"cloud", rslam::DataKind::RadarCloud, ""}}; }
  std::vector<rslam::PortSpec> outputs() const override { return {{"cloud", rslam::DataKind::RadarCloud, ""}}; }
  void process(std::size_t, const rslam::Message& msg, rslam::Emitter& out) override {
    if (seen_++ == throw_at_) {
      if (failure_ == "int") throw 42;
      if (failure_ == "segfault") {
        volatile int* nowhere = nullptr;
        *nowhere = 1;
      }
      if (failure_ == "abort") std::abort();
      throw std::runtime_error("deliberate failure on message " + std::to_string(throw_at_));
    }
    out.emit(0, msg);
  }

 private:
  int throw_at_ = 3, seen_ = 0;
  std::string failure_ = "exception";
};
}  // namespace

RSLAM_PLUGIN(Thrower, "test.thrower", "1.0.0", "Test node that throws")
