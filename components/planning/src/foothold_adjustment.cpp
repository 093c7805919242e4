#include "footfall/planning/foothold_adjustment.hpp"

#include <cmath>

namespace footfall::planning {

FootholdAdjustment::FootholdAdjustment(const PlannerOptions& options) : options_(options) {}

namespace {
// Edge distance at (x, y), 0 off `region` (outside the stone counts as the edge).
double EdgeAt(const terrain::TerrainGrid& grid, double x, double y, int region) {
  const int i = grid.IndexOf(x, y);
  if (i < 0 || grid.region[static_cast<std::size_t>(i)] != region) return 0.0;
  return grid.edge_distance[static_cast<std::size_t>(i)];
}
}  // namespace

bool FootholdAdjustment::PullInside(Footstep* q, const terrain::SteppableGeometry& g) const {
  const terrain::TerrainGrid& grid = g.grid;
  const int i0 = grid.IndexOf(q->x, q->y);
  if (i0 < 0) return false;
  const int region = grid.region[static_cast<std::size_t>(i0)];
  if (region == terrain::TerrainGrid::kNoRegion) return false;
  const double hl = 0.5 * options_.foot.length, hw = 0.5 * options_.foot.width;
  const double c = std::cos(q->yaw), s = std::sin(q->yaw);
  const double h = 1.5 * grid.resolution;  // difference step, about the cell size
  const double slack = 0.5 * grid.resolution;
  double x = q->x, y = q->y, moved = 0.0;
  bool any = false;
  for (int it = 0; it < options_.adjust_iterations; ++it) {
    const double d = EdgeAt(grid, x, y, region);
    const double gx = EdgeAt(grid, x + h, y, region) - EdgeAt(grid, x - h, y, region);
    const double gy = EdgeAt(grid, x, y + h, region) - EdgeAt(grid, x, y - h, region);
    const double n = std::hypot(gx, gy);
    if (n < 1e-9) break;
    const double ux = gx / n, uy = gy / n;
    const double reach = hl * std::abs(ux * c + uy * s) + hw * std::abs(-ux * s + uy * c);
    const double need = reach + options_.min_edge_distance + slack - d;
    if (need <= 0.0) break;
    x += need * ux;
    y += need * uy;
    moved += need;
    any = true;
  }
  if (!any || moved > options_.max_adjustment) return false;
  q->x = x;
  q->y = y;
  return true;
}

}  // namespace footfall::planning
