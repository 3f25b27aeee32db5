// features.range_filter: the registration line (the class is in range_filter.hpp).
#include "range_filter.hpp"

using example::RangeFilter;
RSLAM_PLUGIN(RangeFilter, "features.range_filter", "1.0.0", "Keeps radar points within range and power bounds")
