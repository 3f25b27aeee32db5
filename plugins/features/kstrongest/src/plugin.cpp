// features.kstrongest: polar_scan → radar_cloud (the CFEAR k-strongest filter). Motion
// compensation is left to the consumer (odometry.cfear does it with its velocity estimate); the
// cloud carries each point's capture-time offset in extra["time_offset_s"] for that.
#include <rslam/sdk.hpp>

#include "rslam/features/kstrongest.hpp"

namespace {

class KStrongestNode : public rslam::Features {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("k", 12, "", "Strongest bins kept per azimuth row (CFEAR-3: 40).").range(1, 100000);
    s.add("z_min", 60.0, "", "Least bin power kept, in the image's unit.");
    s.add("min_distance_m", 2.5, "m", "Bins closer than this are dropped (antenna near field).").min(0.0);
    s.add("max_distance_m", 0.0, "m", "Bins farther than this are dropped (0: no limit).").min(0.0);
    s.add("frame_id", "", "", "frame_id of the output cloud (empty: none).");
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context&) override {
    o_.k = p.getInt("k");
    o_.z_min = p.getDouble("z_min");
    o_.min_distance_m = p.getDouble("min_distance_m");
    o_.max_distance_m = p.getDouble("max_distance_m");
    rslam::features::validate(o_);
    frame_id_ = p.getString("frame_id");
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
    out.emit(0, rslam::makeMessage(msg.stamp_ns, rslam::features::kStrongest(*scan, o_, frame_id_)));
  }

 private:
  rslam::features::KStrongestOptions o_;
  std::string frame_id_;
};

}  // namespace

RSLAM_PLUGIN(KStrongestNode, "features.kstrongest", "1.0.0",
             "CFEAR k-strongest filter: k strongest bins >= z_min per azimuth of a polar scan")
