// The last stage both mapper backends share (Sec. IV, the OctoMap step): a map that has
// steppable regions gets the OctoMap bytes of its traversable voxels and, when asked, a
// copy of those voxels, and is marked OK. One function, so the native and the PCL backend
// cannot drift apart in what a good map carries.
#pragma once

#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/octree_builder.hpp"
#include "footfall/mapping/point_set.hpp"
#include "footfall/mapping/terrain_mapper.hpp"

namespace footfall::mapping {

/// Microseconds on the steady clock, for the stage times of TerrainMap::times.
double MapperNowUs();

/// Encodes `traversable` into out->octomap_data (if o.build_octree), copies it into
/// out->traversable_points (if o.keep_traversable_points), sets status OK, clears the empty
/// reason and marks the geometry non-empty; times.octree_us and times.total_us (from
/// `t_start_us`, a MapperNowUs() reading) are filled in.
void FinishSteppableMap(const PointSet& traversable, const MapperOptions& o, double t_start_us, OctreeBuilder* octree,
                        TerrainMap* out);

}  // namespace footfall::mapping
