// Parameter declarations shared by the descriptor plugin and any node that owns a LoopRetriever,
// so both expose the same keys, defaults and ranges.
#pragma once
#include <rslam/params.hpp>

#include "rslam/scancontext/descriptor.hpp"
#include "rslam/scancontext/retrieval.hpp"

namespace rslam::scancontext {

void addDescriptorParams(ParamSchema& schema);
DescriptorConfig descriptorConfigFromParams(const Params& params);

void addRetrievalParams(ParamSchema& schema);
RetrievalConfig retrievalConfigFromParams(const Params& params);

}  // namespace rslam::scancontext
