// features.range_filter — an example third-party plugin: keeps the radar points whose range
// and power lie inside configured bounds, and counts what it dropped. It shows every piece a
// plugin needs: a role interface (rslam::Features), a parameter schema, ports, a Context counter,
// and the RSLAM_PLUGIN registration line (range_filter.cpp). The class is in a header so that its
// unit test (test_range_filter.cpp, built with the SDK's <rslam/testing.hpp>) can drive it.
#pragma once
#include <rslam/sdk.hpp>

namespace example {

class RangeFilter : public rslam::Features {
 public:
  // The one place each parameter is declared: key, default, unit, description, valid range.
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    s.add("min_range_m", 1.0, "m", "Points closer than this are dropped (near-field clutter).").min(0.0);
    s.add("max_range_m", 80.0, "m", "Points farther than this are dropped.").min(0.0);
    s.add("min_power_db", -1000.0, "dB", "Points weaker than this are dropped.");
    return s;
  }

  void configure(const rslam::Params& p, rslam::Context& context) override {
    min_range_m_ = p.getDouble("min_range_m");
    max_range_m_ = p.getDouble("max_range_m");
    min_power_db_ = p.getDouble("min_power_db");
    if (max_range_m_ <= min_range_m_)
      throw std::invalid_argument("max_range_m (" + std::to_string(max_range_m_) + ") must exceed min_range_m (" +
                                  std::to_string(min_range_m_) + ")");
    context_ = &context;
  }

  std::vector<rslam::PortSpec> inputs() const override {
    return {{"cloud", rslam::DataKind::RadarCloud, "radar scan to filter"}};
  }
  std::vector<rslam::PortSpec> outputs() const override {
    return {{"cloud", rslam::DataKind::RadarCloud, "the points inside the bounds"}};
  }

  void process(std::size_t, const rslam::Message& msg, rslam::Emitter& out) override {
    const rslam::RadarCloud& in = *msg.get<rslam::RadarCloud>();
    rslam::RadarCloud kept;
    kept.stamp_ns = in.stamp_ns;
    kept.frame_id = in.frame_id;
    kept.reserve(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const double r = in.xyz_m[i].norm();
      if (r < min_range_m_ || r > max_range_m_ || in.power_db[i] < min_power_db_) continue;
      kept.push_back(in.xyz_m[i], in.doppler_mps[i], in.power_db[i]);
      for (const auto& [name, values] : in.extra) kept.extra[name].push_back(values[i]);
    }
    context_->count("points_in", static_cast<double>(in.size()));
    context_->count("points_dropped", static_cast<double>(in.size() - kept.size()));
    out.emit(0, rslam::makeMessage(msg.stamp_ns, std::move(kept)));
  }

 private:
  double min_range_m_ = 1.0, max_range_m_ = 80.0, min_power_db_ = -1000.0;
  rslam::Context* context_ = nullptr;
};

}  // namespace example
