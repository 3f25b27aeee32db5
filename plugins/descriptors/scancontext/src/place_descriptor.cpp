#include "rslam/scancontext/place_descriptor.hpp"

#include "rslam/scancontext/params.hpp"

namespace rslam::scancontext {

ScanContextPlace::ScanContextPlace(DescriptorConfig config) : descriptor_(std::move(config)) {}

ParamSchema ScanContextPlace::schema() {
  ParamSchema s;
  addDescriptorParams(s);
  return s;
}

void ScanContextPlace::configure(const Params& params, Context& /*context*/) {
  descriptor_ = ScanContextDescriptor(descriptorConfigFromParams(params));
}

PlaceDescriptor ScanContextPlace::wrap(ScanContext sc) const {
  PlaceDescriptor d = sc.toPlaceDescriptor();
  d.lateral_offset_m = sc.lateral_offset_m;
  d.prepared = std::make_shared<const ScanContext>(std::move(sc));
  d.prepared_by = this;
  return d;
}

PlaceDescriptor ScanContextPlace::compute(const std::vector<std::shared_ptr<const Keyframe>>& submap) const {
  return wrap(descriptor_.compute(submap));
}

std::vector<PlaceDescriptor> ScanContextPlace::computeQueries(
    const std::vector<std::shared_ptr<const Keyframe>>& submap) const {
  std::vector<PlaceDescriptor> out;
  for (ScanContext& sc : descriptor_.computeAugmented(submap)) out.push_back(wrap(std::move(sc)));
  return out;
}

Descriptor::Match ScanContextPlace::compare(const PlaceDescriptor& query, const PlaceDescriptor& candidate) const {
  // Prepared data only from this object (same configuration); otherwise rebuilt from the cells.
  const auto view = [this](const PlaceDescriptor& p, ScanContext& storage) -> const ScanContext& {
    if (p.prepared && p.prepared_by == this) return *std::static_pointer_cast<const ScanContext>(p.prepared);
    storage = descriptor_.fromPlaceDescriptor(p);
    storage.lateral_offset_m = p.lateral_offset_m;
    return storage;
  };
  ScanContext qs, cs;
  const scancontext::Match m = descriptor_.compare(view(query, qs), view(candidate, cs));
  Match out;
  out.distance = m.distance;
  out.yaw_rad = m.yaw_rad;
  return out;
}

}  // namespace rslam::scancontext
