// When to revise the plan being walked (paper Sec. V: footsteps are planned on the
// continuously updated terrain map "while preserving a real-time performance for
// re-planning"; Sec. VI-A: the Step Data Buffer takes a new landing mid-swing; Sec. VII-B:
// a stone pulled about 8 cm during the swing onto it is answered within 0.12 s).
//
// The paper revises when the terrain changes. A mapper built fresh from every depth frame
// also changes when nothing moved: an edge shifts by a cell, a stone is cut in two regions
// for one frame, a far step is occluded. Revising on every such frame sends revisions the
// controller cannot use (too late in the swing) and makes the robot change its mind. The
// policy therefore asks for evidence before revising, in proportion to how bad a step
// looks and how soon it is needed:
//
//  - the next landing (the first planned step not yet touched down) is revised on the
//    first map on which it is *clearly* invalid: invalid with the sole overhanging the
//    ground that could carry it by more than clear_overhang_m (the stone moved away, is
//    gone, or lowered; PlanAssessment::overhang_m), or on the `invalid_maps`-th
//    consecutive map on which it is invalid at all (a one-frame flicker is absorbed);
//  - the next landing is revised on the first map on which the ground under it has moved
//    by more than landing_moved_m while it may still be valid: the reach of its ground
//    from the sole's centre (SupportReach) shrinks on one side of the sole by what it grows
//    on the opposite side, against the map the landing was planned on. A stone being pulled
//    is seen a frame or two before the sole hangs off it (Sec. VII-B: the swing is
//    regenerated within 0.12 s of the change), and the revision can follow the stone
//    (ReplanDecision::shift_x, shift_y) while it is still within reach;
//  - the next landing is also revised when its Eq. 2 term has been more than `score_drop`
//    below its value at planning time on `score_drop_maps` consecutive maps (the stone is
//    moving, the foot will be near an edge);
//  - a later step is revised after `later_invalid_maps` consecutive maps on which it is
//    clearly invalid (0: never; they are seen at the far end of the view, where the mapper
//    flickers most, and the next request replans them anyway);
//  - never a revision of the next landing within min_revision_lead_s of its touchdown (the
//    controller refuses landing changes that late, Sec. VI-A's mid-swing limits), but a
//    later step may still be revised behind it; never a check later than replan_window_s
//    after the request.
//
// The plan is held in the world (VIO) frame, so it stays put while the robot and the map's
// frame move; the adapter converts it into each map's frame to assess it
// (FootstepPlanner::AssessPlan) and hands the assessment here. No middleware, no clock:
// times are arguments, so every decision is deterministic and tested without the runtime.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include "footfall/planning/footstep.hpp"
#include "footfall/planning/plan_assessment.hpp"
#include "footfall/planning/planner_options.hpp"

namespace footfall::planning {

/// Every threshold of the policy, with its default; the ranges are in
/// VisitReplanPolicyOptions, which both the validation and the footstep_planner
/// component's parameters (same names) read.
struct ReplanPolicyOptions {
  /// Consecutive maps on which the next landing is invalid (not clearly) before it is
  /// revised. 1 = revise on the first invalid map (no hysteresis).
  int invalid_maps = 5;
  /// m, an invalid next landing whose sole overhangs its ground by more than this is
  /// revised on the first such map (overhangs come in 5 mm steps; 0: any overhang; 0.06,
  /// half the default sole width: only a sole with nothing at all under its centre).
  double clear_overhang_m = 0.0;
  /// m, the ground under the next landing moved by more than this on one map (the reach
  /// shrinking on one side of the sole and growing on the other, each by more than this):
  /// revised on that map. 0 = never (only invalidity and score drops revise).
  double landing_moved_m = 0.02;
  /// Drop of the next landing's Eq. 2 term below its value at planning time that counts
  /// (the term is in [0, 1]; 1 = never).
  double score_drop = 0.25;
  /// Consecutive maps with the drop before the landing is revised.
  int score_drop_maps = 3;
  /// Consecutive maps on which a later step (after the next landing) is clearly invalid
  /// (overhang > clear_overhang_m) before it is revised; 0 = later steps are never revised
  /// (the next request replans them).
  int later_invalid_maps = 5;
  /// s, no revision of the next landing this close to its touchdown.
  double min_revision_lead_s = 0.2;
  /// s, a plan is checked against new maps this long after its request.
  double replan_window_s = 1.5;
};

/// Calls f(name, field, lo, hi, description) for every option, with its valid range
/// [lo, hi] (field is an int& or a double&).
template <typename F>
void VisitReplanPolicyOptions(ReplanPolicyOptions* o, F&& f) {
  f("invalid_maps", o->invalid_maps, 1, 10, "consecutive maps with the next landing invalid before a revision");
  f("clear_overhang_m", o->clear_overhang_m, 0.0, 0.06,
    "an invalid landing overhanging its ground by more than this is revised on the first map, m");
  f("landing_moved_m", o->landing_moved_m, 0.0, 0.2,
    "the ground under the landing moved by more than this (reach shrinking on one side, growing on the other): revised, m (0 = never)");
  f("score_drop", o->score_drop, 0.01, 1.0, "drop of the landing's Eq. 2 term below its planned value that counts");
  f("score_drop_maps", o->score_drop_maps, 1, 10, "consecutive maps with the score drop before a revision");
  f("later_invalid_maps", o->later_invalid_maps, 0, 10,
    "consecutive maps with a later step clearly invalid before a revision (0 = never)");
  f("min_revision_lead_s", o->min_revision_lead_s, 0.0, 2.0,
    "no revision of the landing step this close to its touchdown, s (the controller refuses them)");
  f("replan_window_s", o->replan_window_s, 0.0, 10.0, "a plan is checked against new maps this long, s");
}

/// @throws std::invalid_argument naming the first field out of range and its value.
void ValidateReplanPolicyOptions(const ReplanPolicyOptions& options);

/// The plan being walked, in the world frame.
struct WalkedPlan {
  Footstep stance;                          ///< the stance foot the plan starts from
  std::array<Footstep, kMaxPlanSteps> steps{};  ///< steps[i].safety: Eq. 2 term at planning
  int n = 0;
  double planned_at_s = 0.0;       ///< the request's stamp, s (the window starts here)
  double first_touchdown_s = 0.0;  ///< when steps[0] touches down, s
  double step_period_s = 0.7;      ///< s from one touchdown to the next (single + double support)
};

enum class ReplanReason : std::uint8_t {
  kNone = 0,
  kLandingClearlyInvalid,  ///< next landing invalid and overhanging by > clear_overhang_m
  kLandingInvalid,         ///< next landing invalid on invalid_maps consecutive maps
  kScoreDrop,              ///< next landing's score down by > score_drop, score_drop_maps maps
  kLaterStepInvalid,       ///< a later step clearly invalid on later_invalid_maps maps
  kLandingMoved,           ///< the ground under the next landing moved by > landing_moved_m
};
const char* ToString(ReplanReason r);

enum class ReplanAction : std::uint8_t {
  kNone = 0,  ///< no plan is being walked
  kKeep,      ///< keep walking the plan
  kRevise,    ///< replan from `replan_from`, keeping the steps before it
  kExpired,   ///< the window is over or every step has landed: the plan is no longer checked
};
const char* ToString(ReplanAction a);

struct ReplanDecision {
  ReplanAction action = ReplanAction::kNone;
  ReplanReason reason = ReplanReason::kNone;
  int next_landing = 0;   ///< first step not touched down at the map's time
  int replan_from = -1;   ///< kRevise: the first step to change (>= next_landing)
  Validity why = Validity::kValid;  ///< kRevise: the triggering step's CheckPlan verdict
  /// The next landing would have been revised (reason below) but its touchdown is within
  /// min_revision_lead_s: it is kept. A later step may still be revised (action kRevise).
  bool held_by_lead = false;
  ReplanReason held_reason = ReplanReason::kNone;
  /// kRevise: how far the ground under step replan_from moved since it was planned, in that
  /// sole's own frame (x toward the toe, y to its left), m, when the reaches show it
  /// (shift_known); the old step carried by it is a candidate for the revision.
  bool shift_known = false;
  double shift_x = 0.0, shift_y = 0.0;
};

/// The ground's shift under a sole between two maps' reaches (`before`, `now`), in the
/// sole's frame: along each axis whose two opposite rays are seen on both maps and change by
/// more than `min_m` in opposite senses (one side shrinks, the other grows), the mean of the
/// two changes; 0 along an axis without such evidence. Returns whether any axis has it.
bool SupportShift(const SupportReach& before, const SupportReach& now, double min_m, double* shift_x,
                  double* shift_y);

class ReplanPolicy {
 public:
  /// @throws std::invalid_argument if an option is out of range.
  explicit ReplanPolicy(const ReplanPolicyOptions& options = {});

  /// A new plan is walked (the answer to a request): forget the old one and its counts.
  /// `reference`: the plan's assessment on the map it was planned on, whose reaches the
  /// later maps' are compared with (landing_moved_m); null: the first map Decide sees.
  void Start(const WalkedPlan& plan, const PlanAssessment* reference = nullptr);
  /// No plan is walked any more (a failed revision, a refused request).
  void Stop() { active_ = false; }
  bool active() const { return active_; }
  const WalkedPlan& plan() const { return plan_; }

  /// One new map's assessment of plan().steps (in that map's frame), made at time `t_s`
  /// (the map's stamp). Counts the evidence and decides. After kRevise the caller replans
  /// and calls Revised (or Stop when the replan failed, or Rebaseline when it found nothing
  /// better for a score drop); until then plan() is unchanged.
  ReplanDecision Decide(double t_s, const PlanAssessment& a);

  /// The revision sent: `steps_world[0..n)` replace the plan's steps (the kept ones
  /// included, their safety re-scored on the map), the evidence counts restart.
  /// `reference`: the revised plan's assessment on the map of the revision (as for Start).
  void Revised(const Footstep* steps_world, int n, const PlanAssessment* reference = nullptr);
  /// A score-drop revision found no better landing on this map: the steps from `from` on
  /// take their current scores as the new reference, so the same drop does not ask again.
  void Rebaseline(int from, const PlanAssessment& a);

  /// When step i touches down, s.
  double TouchdownTime(int i) const { return plan_.first_touchdown_s + i * plan_.step_period_s; }
  const ReplanPolicyOptions& options() const { return options_; }
  /// The reaches step i's later maps are compared with (empty before the first map when
  /// Start had no reference).
  const SupportReach& reference(int i) const { return reference_[static_cast<std::size_t>(std::clamp(i, 0, kMaxPlanSteps - 1))]; }

 private:
  ReplanPolicyOptions options_;
  WalkedPlan plan_;
  bool active_ = false;
  std::array<int, kMaxPlanSteps> invalid_count_{};     ///< consecutive invalid maps, per step
  std::array<int, kMaxPlanSteps> low_score_count_{};   ///< consecutive maps with the drop
  std::array<int, kMaxPlanSteps> clear_count_{};       ///< consecutive clearly invalid maps
  std::array<SupportReach, kMaxPlanSteps> reference_{};  ///< reaches on the planning map
  bool has_reference_ = false;
  void SetReference(const PlanAssessment* reference);
};

}  // namespace footfall::planning
