// What a new terrain map says about a plan being walked, step by step: the input of the
// ReplanPolicy (paper Sec. V: the planner runs on every map of the continuously updated
// terrain for on-the-fly replanning). FootstepPlanner::AssessPlan fills it; the policy only
// reads it, so the policy is tested on hand-made assessments and the assessment on maps.
#pragma once

#include <array>

#include "footfall/planning/planner_options.hpp"
#include "footfall/planning/validity_test.hpp"

namespace footfall::planning {

/// How far the ground carrying a planned sole reaches from the sole's centre along the
/// sole's own axes, m: index 0 toward the toe (+x), 1 the heel (-x), 2 the left (+y), 3 the
/// right (-y). A ray is marched in 5 mm steps; a point is carried as for the overhang (any
/// steppable cell within replan_height_tolerance of the planned z, region ids ignored). The
/// reach is the distance to the first point not carried. `seen` is false when the ray left
/// the map's grid or went kMaxReach without an edge, or the centre itself is not carried:
/// no evidence. Comparing two maps' reaches tells a stone that moved under a planned sole
/// (the heel side shrinks by what the toe side grows) from the mapper's flicker (one edge a
/// cell nearer) while the sole is still valid on it (paper Sec. VII-B: the stone is pulled
/// during the swing; detecting the change early leaves the swing time to follow it).
struct SupportReach {
  static constexpr double kMaxReach = 0.4;  ///< m, longest ray (beyond a 0.3 m stone)
  std::array<double, 4> m{};
  std::array<bool, 4> seen{};
};

/// One planned step on the new map.
struct StepAssessment {
  /// CheckPlan's test of this step from its planned predecessor (the stance foot for step
  /// 0): reachable, ValidityTest with replan_edge_slack, surface within
  /// replan_height_tolerance of the planned z. kValid when it passes.
  Validity why = Validity::kValid;
  /// How far the sole overhangs the ground that could carry it, m: the smallest inset
  /// (in 5 mm steps) at which the sole shrunk by it on every side has every validity point
  /// on a steppable cell whose surface is within replan_height_tolerance of the planned z.
  /// Region ids are ignored (they change from map to map, and the mapper may cut one stone
  /// in two); points outside the map's grid (not seen) count as carried. 0 when the whole
  /// sole is carried, half the sole width (the most) when not even the centre is, e.g. the
  /// stone is gone or moved away.
  double overhang_m = 0.0;
  /// This step's Eq. 2 term on the new map (on the region under its centre), in [0, 1].
  double safety = 0.0;
  /// The ground's reach from the sole's centre on this map (SupportReach).
  SupportReach reach{};
  bool valid() const { return why == Validity::kValid; }
};

/// Every step of a plan on one new map. Steps are independent: a step after an invalid one
/// is still assessed from its planned predecessor.
struct PlanAssessment {
  int n = 0;
  std::array<StepAssessment, kMaxPlanSteps> steps{};
  int first_invalid = -1;  ///< first invalid step (as CheckPlan), -1 when all are valid
};

}  // namespace footfall::planning
