// Test plugin `test.circle_source`: a vehicle driving a circle, emitting a radar cloud (a ring of
// static points with exact Doppler) and a ground-truth pose per scan. Small, real data for
// exercising the runtime.
#include <rslam/sdk.hpp>

#include <cmath>

namespace {
class CircleSource : public rslam::Source {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("scans", 50, "", "Number of scans to emit.").range(0, 1000000);
    s.add("rate_hz", 10.0, "Hz", "Scan rate.").range(0.1, 1000.0);
    s.add("radius_m", 20.0, "m", "Radius of the driven circle.").min(1.0);
    s.add("speed_mps", 1.5, "m/s", "Vehicle speed.").range(0.0, 50.0);
    s.add("start_s", 100.0, "s", "Stamp of the first scan.").min(0.0);
    return s;
  }
  void configure(const rslam::Params& p, rslam::Context&) override {
    scans_ = p.getInt("scans");
    rate_hz_ = p.getDouble("rate_hz");
    radius_m_ = p.getDouble("radius_m");
    speed_mps_ = p.getDouble("speed_mps");
    start_ns_ = rslam::secondsToNs(p.getDouble("start_s"));
  }
  std::vector<rslam::PortSpec> outputs() const override {
    return {{"radar", rslam::DataKind::RadarCloud, "ring of static points"},
            {"ground_truth", rslam::DataKind::GroundTruth, "true pose per scan"}};
  }
  bool next(rslam::Emitter& out) override {
    if (index_ >= scans_) return false;
    const double t = index_ / rate_hz_;
    const rslam::StampNs stamp = start_ns_ + rslam::secondsToNs(t);
    if (!gt_done_) {
      rslam::GroundTruthPose gt;
      gt.stamp_ns = stamp;
      gt.T_world_base = poseAt(t);
      out.emit(1, rslam::makeMessage(stamp, gt));
      gt_done_ = true;
      return true;
    }
    rslam::RadarCloud c;
    c.stamp_ns = stamp;
    c.frame_id = "base";
    for (int k = 0; k < 36; ++k) {
      const double a = k * 10.0 * M_PI / 180.0;
      const Eigen::Vector3f p(static_cast<float>(10 * std::cos(a)), static_cast<float>(10 * std::sin(a)), 0.f);
      // Vehicle moves along +x of its base frame: a static point recedes at -v·d.
      c.push_back(p, static_cast<float>(-speed_mps_ * std::cos(a)), 20.f);
    }
    out.emit(0, rslam::makeMessage(stamp, c));
    gt_done_ = false;
    ++index_;
    return true;
  }
  double progress() const override { return scans_ ? static_cast<double>(index_) / scans_ : 1.0; }

 private:
  Eigen::Isometry3d poseAt(double t) const {
    const double ang = speed_mps_ * t / radius_m_;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(radius_m_ * std::sin(ang), radius_m_ * (1 - std::cos(ang)), 0.0);
    T.linear() = Eigen::AngleAxisd(ang, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
  }
  int scans_ = 0, index_ = 0;
  double rate_hz_ = 10, radius_m_ = 20, speed_mps_ = 1.5;
  rslam::StampNs start_ns_ = 0;
  bool gt_done_ = false;
};
}  // namespace

RSLAM_PLUGIN(CircleSource, "test.circle_source", "1.0.0", "Test source: a circle drive with ground truth")
