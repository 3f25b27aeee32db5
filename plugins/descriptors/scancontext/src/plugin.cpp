// descriptor.scancontext: the ScanContext family (original, TBV, Intensity ScanContext) as a
// Descriptor component; every variant is a parameter, the algorithm lives in rslam_scancontext.
#include <rslam/sdk.hpp>

#include "rslam/scancontext/descriptor.hpp"
#include "rslam/scancontext/params.hpp"

namespace {

namespace sc = rslam::scancontext;

class ScanContextPlugin : public rslam::Descriptor {
 public:
  static rslam::ParamSchema schema() {
    rslam::ParamSchema s;
    sc::addDescriptorParams(s);
    return s;
  }

  void configure(const rslam::Params& params, rslam::Context& /*context*/) override {
    descriptor_ = sc::ScanContextDescriptor(sc::descriptorConfigFromParams(params));
  }

  rslam::PlaceDescriptor compute(const std::vector<std::shared_ptr<const rslam::Keyframe>>& submap) const override {
    return descriptor_.compute(submap).toPlaceDescriptor();
  }

  // PlaceDescriptor carries only cells and ring key, so the column norms and sector key are
  // rebuilt here; a loop node that compares many pairs should hold sc::ScanContext instead.
  Match compare(const rslam::PlaceDescriptor& query, const rslam::PlaceDescriptor& candidate) const override {
    const sc::Match m = descriptor_.compare(descriptor_.fromPlaceDescriptor(query), descriptor_.fromPlaceDescriptor(candidate));
    Match out;
    out.distance = m.distance;
    out.yaw_rad = m.yaw_rad;
    return out;
  }

 private:
  sc::ScanContextDescriptor descriptor_;
};

}  // namespace

RSLAM_PLUGIN(ScanContextPlugin, "descriptor.scancontext", "1.0.0",
             "ScanContext place descriptor (original, TBV, intensity variants), submap-accumulated and levelled.")
