// ValidityTest of Algorithm 1 (line 5): is a sampled footstep geometrically feasible on the
// steppable geometry G, from its support footstep?
#pragma once

#include <cstdint>

#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/footstep.hpp"
#include "footfall/planning/planner_options.hpp"
#include "footfall/planning/test_points.hpp"
#include "footfall/terrain/steppable_geometry.hpp"

namespace footfall::planning {

/// Why a footstep failed (kValid when it did not). Counted per plan, for diagnostics.
enum class Validity : std::uint8_t {
  kValid = 0,
  kOffTerrain,      ///< a validity point is off the grid or on no region
  kMixedRegions,    ///< the validity points lie on more than one region
  kNearEdge,        ///< a validity point is closer than min_edge_distance to its edge
  kNotPlanar,       ///< a validity point's surface is off the region's plane
  kTooSteep,        ///< the region's slope exceeds max_slope
  kStepTooHigh,     ///< landing more than max_step_up above the support sole
  kStepTooLow,      ///< landing more than max_step_down below
  kSolesOverlap,    ///< swing and support soles closer than foot_clearance (legs cross)
  kOutOfReach,      ///< outside the reachable region (only CheckPlan tests this)
  kSurfaceMoved,    ///< surface now more than replan_height_tolerance off the planned z
                    ///< (only CheckPlan tests this)
  kCount
};
const char* ToString(Validity v);

class ValidityTest {
 public:
  ValidityTest(const PlannerOptions& options, const TestPoints& points);

  /// Tests `candidate` (x, y, yaw, side set) landing from `support`. On kValid, sets
  /// candidate->z (the region's plane at the sole centre) and candidate->region.
  /// Checks, in order: every validity test point on steppable terrain, all on one region,
  /// each at least min_edge_distance inside it and within plane_tolerance of its plane;
  /// the region's slope; the step height against the support sole; the sole gap.
  Validity Test(Footstep* candidate, const Footstep& support,
                const terrain::SteppableGeometry& g) const;
  /// The same with both headings given (the sampling loop's form). `min_edge` < 0 means
  /// options.min_edge_distance; CheckPlan passes a slightly smaller one (hysteresis).
  Validity Test(Footstep* candidate, const Heading& hq, const Footstep& support,
                const Heading& hs, const terrain::SteppableGeometry& g,
                double min_edge = -1.0) const;

 private:
  const PlannerOptions& options_;
  const TestPoints& points_;
};

}  // namespace footfall::planning
