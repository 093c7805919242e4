#include "footfall/planning/foothold_adjustment.hpp"

#include <cmath>

#include "footfall/planning/grid_lookup.hpp"

namespace footfall::planning {

FootholdAdjustment::FootholdAdjustment(const PlannerOptions& options) : options_(options) {}

namespace {
// Edge distance at (x, y), 0 off `region` (outside the stone counts as the edge).
double EdgeAt(const terrain::TerrainGrid& grid, const GridLookup& lookup, double x, double y,
              int region) {
  const int i = lookup.Index(x, y);
  if (i < 0 || grid.region[static_cast<std::size_t>(i)] != region) return 0.0;
  return grid.edge_distance[static_cast<std::size_t>(i)];
}
}  // namespace

bool FootholdAdjustment::PullInside(Footstep* q, const terrain::SteppableGeometry& g,
                                    double extra, bool square) const {
  Heading h = Heading::Of(q->yaw);
  return PullInside(q, &h, g, extra, square);
}

bool FootholdAdjustment::PullInside(Footstep* q, Heading* hq, const terrain::SteppableGeometry& g,
                                    double extra, bool square) const {
  const terrain::TerrainGrid& grid = g.grid;
  const GridLookup lookup(grid);
  const int i0 = lookup.Index(q->x, q->y);
  if (i0 < 0) return false;
  const int region = grid.region[static_cast<std::size_t>(i0)];
  if (region == terrain::TerrainGrid::kNoRegion) return false;
  const double hl = 0.5 * options_.foot.length, hw = 0.5 * options_.foot.width;
  double yaw = q->yaw;
  double c = hq->c, s = hq->s;
  bool turned = false;
  const double h = 1.5 * grid.resolution;  // difference step, about the cell size
  const double slack = 0.5 * grid.resolution + extra;
  double x = q->x, y = q->y, moved = 0.0;
  bool any = false;
  for (int it = 0; it < options_.adjust_iterations; ++it) {
    const double d = EdgeAt(grid, lookup, x, y, region);
    const double gx = EdgeAt(grid, lookup, x + h, y, region) - EdgeAt(grid, lookup, x - h, y, region);
    const double gy = EdgeAt(grid, lookup, x, y + h, region) - EdgeAt(grid, lookup, x, y - h, region);
    const double n = std::sqrt(gx * gx + gy * gy);
    if (n < 1e-9) break;
    const double ux = gx / n, uy = gy / n;
    if (it == 0 && square && options_.adjust_max_yaw > 0.0) {
      // Square the sole to the nearest edge (its normal is u): of the four headings
      // +-u, +-u_perp, the one nearest the sampled heading, if within adjust_max_yaw.
      const double cand[4][2] = {{ux, uy}, {-ux, -uy}, {-uy, ux}, {uy, -ux}};
      int best = 0;
      double best_dot = -2.0;
      for (int k = 0; k < 4; ++k) {
        const double d = cand[k][0] * c + cand[k][1] * s;
        if (d > best_dot) {
          best_dot = d;
          best = k;
        }
      }
      if (best_dot >= std::cos(options_.adjust_max_yaw)) {
        const double nc = cand[best][0], ns = cand[best][1];
        yaw += std::atan2(c * ns - s * nc, c * nc + s * ns);
        c = nc;
        s = ns;
        turned = true;
      }
    }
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
  if (turned) {
    q->yaw = std::remainder(yaw, 2.0 * M_PI);
    *hq = Heading{c, s};
  }
  return true;
}

}  // namespace footfall::planning
