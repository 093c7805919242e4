// The raster lookup of the sampling loop: TerrainGrid::IndexOf with the division by the
// resolution replaced by one multiplication (tens of lookups per sample).
#pragma once

#include "footfall/terrain/steppable_geometry.hpp"

namespace footfall::planning {

struct GridLookup {
  explicit GridLookup(const terrain::TerrainGrid& g)
      : ox(g.origin_x), oy(g.origin_y), inv(1.0 / g.resolution), w(g.width), h(g.height) {}
  /// Cell index of (x, y), or -1 outside the raster (NaN included).
  int Index(double x, double y) const {
    const double fx = (x - ox) * inv, fy = (y - oy) * inv;
    if (!(fx >= 0.0) || !(fy >= 0.0)) return -1;
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    if (ix >= w || iy >= h) return -1;
    return iy * w + ix;
  }
  double ox, oy, inv;
  int w, h;
};

}  // namespace footfall::planning
