#include "footfall/planning/safety_score.hpp"

#include <algorithm>
#include <cmath>

#include "footfall/planning/grid_lookup.hpp"

namespace footfall::planning {

SafetyScore::SafetyScore(const SafetyOptions& options, const TestPoints& points)
    : options_(options), points_(points) {}

double SafetyScore::Score(const Footstep& step, const terrain::SteppableGeometry& g) const {
  return Score(step, Heading::Of(step.yaw), g);
}

double SafetyScore::Score(const Footstep& step, const Heading& h,
                          const terrain::SteppableGeometry& g) const {
  const terrain::TerrainGrid& grid = g.grid;
  const GridLookup lookup(grid);
  const double c = h.c, s = h.s;
  const bool graded = options_.mode == SafetyMode::kEdgeDistance;
  const double inv_sat = 1.0 / options_.edge_saturation;
  double score = 0.0;
  for (const TestPoints::Point& p : points_.score()) {
    const int i = lookup.Index(step.x + c * p.x - s * p.y, step.y + s * p.x + c * p.y);
    if (i < 0) continue;
    const std::size_t idx = static_cast<std::size_t>(i);
    if (grid.region[idx] != step.region || step.region < 0) continue;  // 1(x_k onto G) = 0
    score += graded ? p.weight * std::min(1.0, grid.edge_distance[idx] * inv_sat) : p.weight;
  }
  return score;
}

}  // namespace footfall::planning
