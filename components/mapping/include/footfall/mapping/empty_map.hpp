// What an empty map says, shared by both backends so a reason reads the same whichever ran:
// the reset of a TerrainMap to "empty, with a status and a reason" and the reason texts.
#pragma once

#include <cstddef>
#include <string>

#include "footfall/mapping/depth_conversion_stats.hpp"
#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/terrain_mapper.hpp"

namespace footfall::mapping {

/// Leaves `out` empty: no regions, a 0 x 0 grid at the roi's corner, no traversable
/// points, no octree bytes, `status` and `why`. Keeps out->times, counts and frame_seq.
void MakeEmpty(MapStatus status, const std::string& why, const MapperOptions& o, TerrainMap* out);

/// "no valid depth: N pixels, A without a return (NaN/0/inf), B outside [lo, hi] m"
std::string NoValidDepthReason(const DepthConversionStats& ds, const MapperOptions& o);
/// "no point inside the region of interest x [..] y [..] z [..] m (N valid points)"
std::string NoPointsInRegionReason(const MapperOptions& o, std::size_t valid_points);
/// "no plane within 3 deg of level with at least A m^2 of inliers among N voxels"
std::string NoPlanesReason(const MapperOptions& o, std::size_t voxels);
/// "no steppable region: P planes, K pieces; dropped a small, b tilted, c narrow, d forbidden floor"
std::string NoSteppableRegionReason(const MapCounts& c, int pieces);

}  // namespace footfall::mapping
