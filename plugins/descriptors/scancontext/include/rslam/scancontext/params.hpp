// Parameter declarations of the ScanContext descriptor (one declaration: schema and reader).
#pragma once
#include <rslam/params.hpp>

#include "rslam/scancontext/descriptor.hpp"

namespace rslam::scancontext {

void addDescriptorParams(ParamSchema& schema);
DescriptorConfig descriptorConfigFromParams(const Params& params);

}  // namespace rslam::scancontext
