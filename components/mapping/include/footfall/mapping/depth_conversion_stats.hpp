// What DepthToPoints saw in one frame, so an empty map can say why.
#pragma once

#include <cstddef>

namespace footfall::mapping {

/// What the conversion saw, so an empty result can say why.
struct DepthConversionStats {
  std::size_t pixels = 0;        ///< width * height
  std::size_t no_return = 0;     ///< NaN, inf, 0 or negative
  std::size_t out_of_range = 0;  ///< finite and > 0 but outside [min_depth, max_depth]
  std::size_t valid = 0;         ///< points written
};

}  // namespace footfall::mapping
