// Configuration values as the pipeline validator reads and writes them (internal to the
// framework library: pipeline.cpp builds graphs, param_values.cpp converts and checks values).
#pragma once
#include <cstdint>
#include <string>

#include "rslam/framework/config.hpp"
#include "rslam/params.hpp"

namespace rslam::detail {

inline std::string where(const ConfigNode& n) { return n.loc.str(); }
// A node name: letters, digits and '_', not starting with a digit.
bool isIdentifier(const std::string& s);
// A whole decimal integer (optional sign) that fits int64.
bool parseInt(const std::string& s, std::int64_t& out);
ConfigNode scalarNode(std::string text, bool quoted = false);
// A validated value back as configuration (what a component receives: paths already resolved).
ConfigNode toConfigNode(const ParamValue& v);

}  // namespace rslam::detail
