// The ScanContext family as an SDK `Descriptor` (what descriptor.scancontext exports), usable
// without the plugin loader by tests and benchmarks. compute() attaches the full ScanContext
// (column norms, sector key, occupancy) as the PlaceDescriptor's `prepared` data, so a retrieval's
// compare() does not rebuild them per candidate; computeQueries() returns one variant per origin
// augmentation offset.
#pragma once
#include <rslam/params.hpp>
#include <rslam/roles.hpp>

#include "rslam/scancontext/descriptor.hpp"

namespace rslam::scancontext {

class ScanContextPlace : public rslam::Descriptor {
 public:
  explicit ScanContextPlace(DescriptorConfig config = {});

  static ParamSchema schema();
  void configure(const Params& params, Context& context) override;

  PlaceDescriptor compute(const std::vector<std::shared_ptr<const Keyframe>>& submap) const override;
  std::vector<PlaceDescriptor> computeQueries(
      const std::vector<std::shared_ptr<const Keyframe>>& submap) const override;
  Match compare(const PlaceDescriptor& query, const PlaceDescriptor& candidate) const override;

  const ScanContextDescriptor& descriptor() const { return descriptor_; }
  // The PlaceDescriptor of a ScanContext made by descriptor(), with it attached as prepared data.
  PlaceDescriptor wrap(ScanContext sc) const;

 private:
  ScanContextDescriptor descriptor_;
};

}  // namespace rslam::scancontext
