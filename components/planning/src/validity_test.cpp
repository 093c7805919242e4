#include "footfall/planning/validity_test.hpp"

#include <algorithm>
#include <cmath>

#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/grid_lookup.hpp"

namespace footfall::planning {

const char* ToString(Validity v) {
  switch (v) {
    case Validity::kValid: return "valid";
    case Validity::kOffTerrain: return "off steppable terrain";
    case Validity::kMixedRegions: return "across two regions";
    case Validity::kNearEdge: return "too near a region edge";
    case Validity::kNotPlanar: return "not on the region's plane";
    case Validity::kTooSteep: return "region too steep";
    case Validity::kStepTooHigh: return "step too high";
    case Validity::kStepTooLow: return "step too low";
    case Validity::kSolesOverlap: return "soles overlap (legs cross)";
    case Validity::kOutOfReach: return "outside the reachable region";
    case Validity::kSurfaceMoved: return "surface moved";
    case Validity::kCount: break;
  }
  return "unknown";
}

ValidityTest::ValidityTest(const PlannerOptions& options, const TestPoints& points)
    : options_(options), points_(points) {}

Validity ValidityTest::Test(Footstep* q, const Footstep& support,
                            const terrain::SteppableGeometry& g) const {
  return Test(q, Heading::Of(q->yaw), support, Heading::Of(support.yaw), g);
}

Validity ValidityTest::Test(Footstep* q, const Heading& hq, const Footstep& support,
                            const Heading& hs, const terrain::SteppableGeometry& g,
                            double min_edge) const {
  const double edge_margin = min_edge >= 0.0 ? min_edge : options_.min_edge_distance;
  const KinematicLimits& k = options_.limits;
  // Cheapest first: the sole gap needs no map lookup ("no crossing of the legs").
  if (SolesOverlap(support, hs, *q, hq, options_.foot.length, options_.foot.width,
                   k.foot_clearance)) {
    return Validity::kSolesOverlap;
  }
  const terrain::TerrainGrid& grid = g.grid;
  const GridLookup lookup(grid);
  const double c = hq.c, s = hq.s;
  int region = terrain::TerrainGrid::kNoRegion;
  const terrain::PlanarRegion* plane = nullptr;
  float z_min = 1e30f, z_max = -1e30f;
  for (const TestPoints::Point& p : points_.validity()) {
    const double wx = q->x + c * p.x - s * p.y;
    const double wy = q->y + s * p.x + c * p.y;
    const int i = lookup.Index(wx, wy);
    if (i < 0) return Validity::kOffTerrain;
    const std::size_t idx = static_cast<std::size_t>(i);
    const int r = grid.region[idx];
    if (r == terrain::TerrainGrid::kNoRegion) return Validity::kOffTerrain;
    if (region == terrain::TerrainGrid::kNoRegion) {
      region = r;
      if (r < static_cast<int>(g.regions.size()) && g.regions[static_cast<std::size_t>(r)].id == r) {
        plane = &g.regions[static_cast<std::size_t>(r)];
      }
    } else if (r != region) {
      return Validity::kMixedRegions;
    }
    if (grid.edge_distance[idx] < edge_margin) return Validity::kNearEdge;
    const float zs = grid.surface_z[idx];
    if (!std::isfinite(zs)) return Validity::kNotPlanar;
    if (plane != nullptr && std::abs(zs - plane->HeightAt(wx, wy)) > options_.plane_tolerance) {
      return Validity::kNotPlanar;
    }
    z_min = std::min(z_min, zs);
    z_max = std::max(z_max, zs);
  }
  double z;
  if (plane != nullptr) {
    if (plane->SlopeRad() > k.max_slope) return Validity::kTooSteep;
    z = plane->HeightAt(q->x, q->y);
  } else {
    // No plane for this region id: fall back to the raster's heights.
    if (z_max - z_min > 2.0 * options_.plane_tolerance) return Validity::kNotPlanar;
    z = 0.5 * (static_cast<double>(z_min) + static_cast<double>(z_max));
  }
  const double dz = z - support.z;
  if (dz > k.max_step_up) return Validity::kStepTooHigh;
  if (dz < -k.max_step_down) return Validity::kStepTooLow;
  q->z = z;
  q->region = region;
  return Validity::kValid;
}

}  // namespace footfall::planning
