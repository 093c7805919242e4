// The safety score of the paper (Sec. V, Eq. 2): per footstep, sum over its K test points
// of w_k * 1(x_k onto G), here normalised to [0, 1] per foot; a path's score is the sum over
// its footsteps. "Onto G" is taken as "on the region the foot stands on": a test point over
// a neighbouring stone at another height does not support the sole.
#pragma once

#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/footstep.hpp"
#include "footfall/planning/planner_options.hpp"
#include "footfall/planning/test_points.hpp"
#include "footfall/terrain/steppable_geometry.hpp"

namespace footfall::planning {

class SafetyScore {
 public:
  SafetyScore(const SafetyOptions& options, const TestPoints& points);

  /// One footstep's term of Eq. 2 (inner sum over k), in [0, 1]. `step.region` must be set
  /// (ValidityTest does). kIndicator: the paper's indicator; kEdgeDistance: the indicator
  /// graded by the grid's edge distance, min(1, d_edge(x_k) / edge_saturation).
  double Score(const Footstep& step, const terrain::SteppableGeometry& g) const;
  /// The same with the step's heading given.
  double Score(const Footstep& step, const Heading& h, const terrain::SteppableGeometry& g) const;

 private:
  SafetyOptions options_;
  const TestPoints& points_;
};

}  // namespace footfall::planning
