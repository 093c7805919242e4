// Ground truth for the steppable geometry: turns terrain boxes (a scenario's `terrain:`
// list) into the SteppableGeometry a perfect mapper would produce, with exact edge
// distances. Planner tests and benchmarks, mapping tests and the scenario judge compare
// against it.
//
// What is steppable: the part of each box's top face that no higher box covers (seen from
// above), and, when the floor is not forbidden, the floor where no box stands.
// Region ids: region i is box i (every box gets a region, also one hidden by others, so a
// test can map a step back to its stone); the floor, when steppable, is the last region.
// Edge distance of a cell: the exact Euclidean distance from the cell's centre to the
// boundary of its visible region (the nearest side of its own top face or of a higher box
// covering part of it), capped at `max_edge_distance`. All planes are horizontal
// (scenario boxes have yaw only).
#pragma once

#include <vector>

#include "footfall/terrain/steppable_geometry.hpp"
#include "footfall/terrain/terrain_box.hpp"

namespace footfall::terrain {

struct BoxRasterizerOptions {
  double resolution = 0.01;         ///< m per cell, > 0
  bool floor_steppable = false;     ///< false: the floor is forbidden (scenario key
                                    ///< `forbidden_ground: true`), so it is not steppable
  double floor_z = 0.0;             ///< m, height of the floor plane
  double margin = 0.1;              ///< m of raster around the boxes' extent (auto bounds)
  bool auto_bounds = true;          ///< true: raster = boxes' x-y extent + margin;
                                    ///< false: [min_x, max_x] x [min_y, max_y] below
  double min_x = -1.0, min_y = -1.0, max_x = 1.0, max_y = 1.0;  ///< m, when !auto_bounds
  double max_edge_distance = 1.0;   ///< m, cap of the edge-distance layer (the floor's)
  double stamp_s = 0.0;             ///< copied to SteppableGeometry::stamp_s
};

/// Rasterizes `boxes` into a SteppableGeometry (regions, grid, stamp).
/// @throws std::invalid_argument if an option or a box is invalid (the message names the
///         field and its value), or the raster would exceed 50 million cells.
SteppableGeometry RasterizeBoxes(const std::vector<TerrainBox>& boxes,
                                 const BoxRasterizerOptions& options = {});

}  // namespace footfall::terrain
