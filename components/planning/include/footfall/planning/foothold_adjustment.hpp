// Footfall's addition to Algorithm 1 (not in the paper): a sample that just misses the
// interior of a stone is pulled inside before it is discarded, using the grid's
// edge-distance layer. Sampling uniformly (the paper) hits the small set of sole centres
// where a 0.22 x 0.12 m sole fits on a 0.3 m stone rarely; this turns every sample whose
// centre lands on the stone into a candidate.
//
// One iteration: at the sole centre c (on region r, edge distance d), the gradient g of the
// edge distance (central differences) points away from the nearest edge. The sole reaches
// h(g) = L/2 |g . x_foot| + W/2 |g . y_foot| toward that edge (the rectangle's support
// function), so it clears the edge by min_edge_distance when d >= h(g) + min_edge_distance
// + slack. The centre moves along g by the missing distance. A second iteration handles the
// second edge at a stone corner. On the first iteration the sole may also turn by up to
// adjust_max_yaw to square itself to that edge (a sole parallel to a stone's sides fits
// where a skewed one does not).
#pragma once

#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/footstep.hpp"
#include "footfall/planning/planner_options.hpp"
#include "footfall/terrain/steppable_geometry.hpp"

namespace footfall::planning {

class FootholdAdjustment {
 public:
  explicit FootholdAdjustment(const PlannerOptions& options);

  /// Moves `q` (x, y) toward the interior of the region under its centre. Returns false
  /// (q unchanged) when the centre is on no region, the layer is flat there, or the move
  /// would exceed max_adjustment.
  /// `extra`: clearance to aim for beyond min_edge_distance, m (the planner draws it in
  /// [0, adjust_depth] so pulled samples spread over the stone instead of all landing on
  /// the just-fits contour).
  /// `square`: also turn the sole (up to adjust_max_yaw) to square it to the nearest edge.
  bool PullInside(Footstep* q, const terrain::SteppableGeometry& g, double extra = 0.0,
                  bool square = false) const;
  /// The same with q's heading given (updated when the sole turns).
  bool PullInside(Footstep* q, Heading* hq, const terrain::SteppableGeometry& g,
                  double extra = 0.0, bool square = false) const;

 private:
  const PlannerOptions& options_;
};

}  // namespace footfall::planning
