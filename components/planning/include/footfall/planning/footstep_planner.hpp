// The footstep planner of the paper (Sec. V, Algorithm 1, Eq. 1-2): a local, best-effort
// sampling tree over the steppable geometry G of one terrain map, returning 2..4 footsteps
// (by default) with the most steps first, then the best safety score plus a forward bias
// toward the commanded direction (there is no global goal, Sec. VI).
//
// Frames: the map, the request's stance foot and the returned steps are all in the map's
// levelled base frame (the component adapter converts to stance-relative).
// Real time: the constructor allocates everything; Plan, CheckPlan and Replan never
// allocate and never throw.
// Determinism: for a given request (seed included) and map the plan is identical whenever
// the sample budget or the tree capacity, not the time budget, ends the sampling.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "footfall/planning/foothold_adjustment.hpp"
#include "footfall/planning/plan_assessment.hpp"
#include "footfall/planning/footstep.hpp"
#include "footfall/planning/footstep_tree.hpp"
#include "footfall/planning/planner_options.hpp"
#include "footfall/planning/reachable_region.hpp"
#include "footfall/planning/safety_score.hpp"
#include "footfall/planning/test_points.hpp"
#include "footfall/planning/validity_test.hpp"
#include "footfall/terrain/steppable_geometry.hpp"

namespace footfall::planning {

struct PlanRequest {
  Footstep stance;               ///< the stance foot (side, x, y, z, yaw) in the map frame
  double command_vx = 0.3;       ///< commanded velocity in the map frame, m/s: its direction
  double command_vy = 0.0;       ///< is the forward bias (zero: no bias, safest steps)
  double time_s = 0.0;           ///< request time, same clock as SteppableGeometry::stamp_s
  int max_steps = 0;             ///< 0 = options.max_steps; else min_steps..kMaxPlanSteps
  double desired_step_advance = 0.0;  ///< m per step, 0 = options.objective's
  std::uint64_t seed = 0;        ///< 0 = options.seed
};

/// Values match footfall/msg/FootstepPlan.idl `status`.
enum class PlanStatus : std::uint8_t { kOk = 0, kNoFeasiblePlan = 1, kRejected = 2 };
const char* ToString(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoFeasiblePlan;
  std::array<Footstep, kMaxPlanSteps> steps{};  ///< steps[0] = the landing step
  int num_steps = 0;              ///< > 0 only when status == kOk (then >= min_steps)
  std::array<char, 200> reason{}; ///< NUL-terminated; why, when status != kOk
  double objective = 0.0;         ///< J of the chosen path
  double safety = 0.0;            ///< f_safety (Eq. 2) of the chosen path, sum of steps' terms
  int samples = 0;                ///< RandomFootstep draws (Algorithm 1 iterations)
  int valid_samples = 0;          ///< draws that passed ValidityTest
  int tree_nodes = 0;             ///< nodes in T at the end, root included
  double planning_time_us = 0.0;
  bool time_budget_hit = false;   ///< true: the time budget ended sampling (not deterministic)
  bool revised = false;           ///< Replan: true when the steps differ from the previous plan
  int first_invalid = -1;         ///< Replan: first previous step found invalid, -1 none
  int kept_steps = 0;             ///< Replan: leading steps taken over from the previous plan
  std::array<int, static_cast<int>(Validity::kCount)> rejections{};  ///< per Validity reason

  const char* Reason() const { return reason.data(); }
};

/// CheckPlan's answer.
struct PlanCheck {
  bool valid = true;
  int first_invalid = -1;              ///< index into the steps, -1 when valid
  Validity why = Validity::kValid;
};

class FootstepPlanner {
 public:
  /// @throws std::invalid_argument if an option is out of range (ValidateOptions).
  explicit FootstepPlanner(const PlannerOptions& options = {});
  FootstepPlanner(const FootstepPlanner&) = delete;
  FootstepPlanner& operator=(const FootstepPlanner&) = delete;

  /// Algorithm 1 from request.stance on `map`. Writes `*out` and returns out->status:
  /// kOk with min_steps..max_steps steps; kNoFeasiblePlan with a reason (fewer than
  /// min_steps steps found); kRejected with a reason for a malformed request (non-finite
  /// field, bad side, max_steps out of range, map empty of cells or inconsistent, stance
  /// foot more than max_stance_distance_from_grid outside the grid, map older than
  /// max_map_age_s or stamped more than max_map_future_s after the request).
  PlanStatus Plan(const PlanRequest& request, const terrain::SteppableGeometry& map,
                  PlanResult* out);

  /// Whether `steps[0..n)` is still walkable from `stance` on `map`: every step in the
  /// reachable region of the one before it, passing ValidityTest, on a surface within
  /// replan_height_tolerance of its planned z. Does not modify anything.
  PlanCheck CheckPlan(const Footstep& stance, const Footstep* steps, int n,
                      const terrain::SteppableGeometry& map) const;

  /// Every step of `steps[0..n)` on `map`, each from its planned predecessor (`stance` for
  /// step 0): CheckPlan's verdict, the sole's overhang (PlanAssessment) and its Eq. 2 term,
  /// for the ReplanPolicy. Does not modify anything, never allocates.
  void AssessPlan(const Footstep& stance, const Footstep* steps, int n,
                  const terrain::SteppableGeometry& map, PlanAssessment* out) const;

  /// On-the-fly replanning (Sec. VI-B) for a new map: if `previous[0..n)` is still valid
  /// (CheckPlan), `*out` gets it back unchanged (revised = false). Otherwise, keeping the
  /// stance foot request.stance, the valid steps before the first invalid one are kept and
  /// the rest replanned from the last kept step; if that fails, everything is replanned
  /// from the stance foot (a revised landing step). out->revised = true, out->first_invalid
  /// says which step failed. Request validation as in Plan.
  /// `replan_from` >= 0 replans from that step even if it is still valid (the ReplanPolicy's
  /// score drop): the steps before min(replan_from, first invalid) are kept.
  /// `landing_hint`, when given, is a candidate for the first replanned step (the old
  /// landing carried along with its stone, ReplanDecision::shift): it is put into the tree
  /// before the sampling when it is reachable and valid, so a revision exists on the first
  /// map that shows the moved stone even when the samples miss the sliver of the stone
  /// within reach (paper Sec. V, Algorithm 1 line 1 with a second known node; Sec. VII-B).
  PlanStatus Replan(const PlanRequest& request, const Footstep* previous, int n,
                    const terrain::SteppableGeometry& map, PlanResult* out, int replan_from = -1,
                    const Footstep* landing_hint = nullptr);

  /// Validates a request against a map (the checks listed at Plan). Returns true when it is
  /// acceptable; otherwise writes the reason into `reason` (NUL-terminated, truncated).
  bool ValidateRequest(const PlanRequest& request, const terrain::SteppableGeometry& map,
                       char* reason, std::size_t reason_size) const;

  const PlannerOptions& options() const { return options_; }
  const FootstepTree& tree() const { return tree_; }  ///< T of the last plan (for tests/plots)
  const TestPoints& test_points() const { return points_; }
  const ReachableRegion& reachable_region() const { return region_; }
  const ValidityTest& validity_test() const { return validity_; }
  const SafetyScore& safety_score() const { return safety_; }
  int adjusted_samples() const { return adjusted_; }  ///< last plan: samples saved by PullInside

 private:
  struct Direction {
    double fx = 0.0, fy = 0.0;  ///< unit commanded direction (zero: none)
    double heading = 0.0;       ///< rad, commanded heading for the yaw cost
    double advance = 0.25;      ///< m per step, saturation of the forward progress
  };
  Direction CommandDirection(const PlanRequest& request) const;
  /// Grows T from `root` and writes the best path into out (steps appended after
  /// `out->num_steps` existing ones). Returns the number of steps added.
  /// `hint`, when not null, is inserted as a child of the root before sampling if it is
  /// reachable from the root and passes ValidityTest.
  int GrowAndSelect(const Footstep& root, int steps_wanted, const Direction& dir,
                    std::uint64_t seed, const terrain::SteppableGeometry& map, PlanResult* out,
                    const Footstep* hint = nullptr);
  double Objective(const FootstepTree::Node& n) const;
  /// J's terms of one step landing from `support` (safety, forward, yaw), as in the tree.
  double StepTerm(const Footstep& support, const Footstep& step, const Direction& d) const;
  /// Footfall's local refinement of steps[first, first + n) (predecessor of the first: root).
  void RefinePath(const Footstep& root, Footstep* steps, int n, const Direction& d,
                  const terrain::SteppableGeometry& map);
  double ForwardTerm(const Footstep& support, const Footstep& step, const Direction& d) const;
  /// CheckPlan's test of one step from its predecessor; `tested` gets the step with the new
  /// map's z and region.
  Validity CheckStep(const Footstep& prev, const Footstep& step,
                     const terrain::SteppableGeometry& map, Footstep* tested) const;
  /// PlanAssessment::overhang_m of one step.
  double Overhang(const Footstep& step, const terrain::SteppableGeometry& map) const;
  /// PlanAssessment's SupportReach of one step.
  SupportReach Reach(const Footstep& step, const terrain::SteppableGeometry& map) const;

  PlannerOptions options_;
  TestPoints points_;
  ReachableRegion region_;
  ValidityTest validity_;
  FootholdAdjustment adjustment_;
  SafetyScore safety_;
  FootstepTree tree_;
  std::vector<int> candidates_;
  Rng rng_;
  int adjusted_ = 0;
};

}  // namespace footfall::planning
