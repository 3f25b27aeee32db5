// features.kstrongest: polar_scan → radar_cloud (the CFEAR k-strongest filter). Motion
// compensation is left to the consumer (odometry.cfear does it with its velocity estimate); the
// cloud carries each point's capture-time offset in extra["time_offset_s"] for that.
#include <rslam/param_binding.hpp>
#include <rslam/sdk.hpp>

#include "rslam/features/kstrongest.hpp"

namespace {

// Every parameter, bound once: the defaults are these initial values.
struct Options {
  rslam::features::KStrongestOptions filter;
  std::string frame_id;
};

class KStrongestNode : public rslam::Features {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    const Options defaults;
    binding().declare(s, defaults);
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context&) override {
    binding().readInto(p, o_);
    rslam::features::validate(o_.filter);
  }

  std::vector<rslam::PortSpec> inputs() const override {
    return {{"scan", rslam::DataKind::PolarScan, "spinning-radar polar image"}};
  }
  std::vector<rslam::PortSpec> outputs() const override {
    return {{"cloud", rslam::DataKind::RadarCloud, "k strongest returns per azimuth, sensor frame"}};
  }

  void process(std::size_t, const rslam::Message& msg, rslam::Emitter& out) override {
    const auto* scan = msg.get<rslam::PolarScan>();
    if (!scan) throw std::invalid_argument("features.kstrongest: expected a polar_scan message");
    out.emit(0, rslam::makeMessage(msg.stamp_ns, rslam::features::kStrongest(*scan, o_.filter, o_.frame_id)));
  }

 private:
  static const rslam::ParamBinding<Options>& binding() {
    static const rslam::ParamBinding<Options> bound = [] {
      rslam::ParamBinding<Options> b;
      b.add(
           "k", [](auto& o) -> auto& { return o.filter.k; }, "", "Strongest bins kept per azimuth row (CFEAR-3: 40).")
          .range(1, 100000);
      b.add(
          "z_min", [](auto& o) -> auto& { return o.filter.z_min; }, "", "Least bin power kept, in the image's unit.");
      b.add(
           "min_distance_m", [](auto& o) -> auto& { return o.filter.min_distance_m; }, "m",
           "Bins closer than this are dropped (antenna near field).")
          .min(0.0);
      b.add(
           "max_distance_m", [](auto& o) -> auto& { return o.filter.max_distance_m; }, "m",
           "Bins farther than this are dropped (0: no limit).")
          .min(0.0);
      b.add(
          "frame_id", [](auto& o) -> auto& { return o.frame_id; }, "", "frame_id of the output cloud (empty: none).");
      return b;
    }();
    return bound;
  }

  Options o_;
};

}  // namespace

RSLAM_PLUGIN(KStrongestNode, "features.kstrongest", "1.0.0",
             "CFEAR k-strongest filter: k strongest bins >= z_min per azimuth of a polar scan")
