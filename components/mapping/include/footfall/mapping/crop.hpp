// Stage 2 of Sec. IV: keep the points inside the region of interest.
#pragma once

#include <cstddef>

#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/point_set.hpp"

namespace footfall::mapping {

/// Copies the points of `in` with x in [x_min, x_max), y in [y_min, y_max), z in
/// [z_min, z_max] into `out` (reused; grows to in.size once). Returns out->size.
std::size_t CropToRegionOfInterest(const PointSet& in, const RegionOfInterest& roi, PointSet* out);

}  // namespace footfall::mapping
