#include "footfall/planning/replan_policy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace footfall::planning {

const char* ToString(ReplanReason r) {
  switch (r) {
    case ReplanReason::kNone: return "none";
    case ReplanReason::kLandingClearlyInvalid: return "landing clearly invalid";
    case ReplanReason::kLandingInvalid: return "landing invalid on consecutive maps";
    case ReplanReason::kScoreDrop: return "landing safety score dropped";
    case ReplanReason::kLaterStepInvalid: return "later step clearly invalid on consecutive maps";
    case ReplanReason::kLandingMoved: return "ground under the landing moved";
  }
  return "unknown";
}

const char* ToString(ReplanAction a) {
  switch (a) {
    case ReplanAction::kNone: return "none";
    case ReplanAction::kKeep: return "keep";
    case ReplanAction::kRevise: return "revise";
    case ReplanAction::kExpired: return "expired";
  }
  return "unknown";
}

void ValidateReplanPolicyOptions(const ReplanPolicyOptions& options) {
  ReplanPolicyOptions o = options;  // the visitor takes mutable fields; nothing is changed
  VisitReplanPolicyOptions(&o, [](const char* name, const auto& v, auto lo, auto hi, const char*) {
    if (std::isfinite(static_cast<double>(v)) && v >= lo && v <= hi) return;
    char buf[256];
    std::snprintf(buf, sizeof(buf), "ReplanPolicyOptions.%s = %g is invalid: must be in [%g, %g]", name,
                  static_cast<double>(v), static_cast<double>(lo), static_cast<double>(hi));
    throw std::invalid_argument(buf);
  });
}

namespace {
const ReplanPolicyOptions& Validated(const ReplanPolicyOptions& o) {
  ValidateReplanPolicyOptions(o);
  return o;
}
}  // namespace

ReplanPolicy::ReplanPolicy(const ReplanPolicyOptions& options) : options_(Validated(options)) {}

bool SupportShift(const SupportReach& before, const SupportReach& now, double min_m, double* shift_x,
                  double* shift_y) {
  double shift[2] = {0.0, 0.0};
  bool any = false;
  for (int axis = 0; axis < 2; ++axis) {
    const std::size_t plus = static_cast<std::size_t>(2 * axis), minus = plus + 1;
    if (!before.seen[plus] || !before.seen[minus] || !now.seen[plus] || !now.seen[minus]) continue;
    const double grow_plus = now.m[plus] - before.m[plus];     // > 0: the ground moved toward +
    const double grow_minus = now.m[minus] - before.m[minus];  // < 0: ... and left the - side
    // A move along +axis by d: the + ray grows by d, the - ray shrinks by d. One edge a cell
    // nearer (flicker), a stone cut or merged, or a far edge occluded changes one side only.
    if (std::min(std::abs(grow_plus), std::abs(grow_minus)) <= min_m || grow_plus * grow_minus >= 0.0) continue;
    shift[axis] = 0.5 * (grow_plus - grow_minus);
    any = true;
  }
  if (shift_x != nullptr) *shift_x = shift[0];
  if (shift_y != nullptr) *shift_y = shift[1];
  return any;
}

void ReplanPolicy::SetReference(const PlanAssessment* reference) {
  has_reference_ = reference != nullptr;
  reference_.fill(SupportReach{});
  if (reference == nullptr) return;
  for (int i = 0; i < std::min(plan_.n, reference->n); ++i)
    reference_[static_cast<std::size_t>(i)] = reference->steps[static_cast<std::size_t>(i)].reach;
}

void ReplanPolicy::Start(const WalkedPlan& plan, const PlanAssessment* reference) {
  plan_ = plan;
  plan_.n = std::clamp(plan_.n, 0, kMaxPlanSteps);
  active_ = plan_.n > 0;
  invalid_count_.fill(0);
  low_score_count_.fill(0);
  clear_count_.fill(0);
  SetReference(reference);
}

void ReplanPolicy::Revised(const Footstep* steps_world, int n, const PlanAssessment* reference) {
  plan_.n = std::clamp(n, 0, kMaxPlanSteps);
  std::copy(steps_world, steps_world + plan_.n, plan_.steps.begin());
  active_ = plan_.n > 0;
  invalid_count_.fill(0);
  low_score_count_.fill(0);
  clear_count_.fill(0);
  SetReference(reference);
}

void ReplanPolicy::Rebaseline(int from, const PlanAssessment& a) {
  for (int i = std::max(0, from); i < std::min(plan_.n, a.n); ++i) {
    plan_.steps[static_cast<std::size_t>(i)].safety = a.steps[static_cast<std::size_t>(i)].safety;
    low_score_count_[static_cast<std::size_t>(i)] = 0;
  }
}

ReplanDecision ReplanPolicy::Decide(double t, const PlanAssessment& a) {
  ReplanDecision d;
  if (!active_) return d;
  const int n = std::min(plan_.n, a.n);
  // Steps touched down by now are history (the controller drops them from a revision).
  int k = 0;
  while (k < n && TouchdownTime(k) <= t) ++k;
  d.next_landing = k;
  if (t - plan_.planned_at_s > options_.replan_window_s || k >= n) {
    active_ = false;
    d.action = ReplanAction::kExpired;
    return d;
  }
  // Evidence, counted on every map for every step still ahead.
  for (int i = k; i < n; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    const StepAssessment& s = a.steps[u];
    invalid_count_[u] = s.valid() ? 0 : invalid_count_[u] + 1;
    clear_count_[u] = !s.valid() && s.overhang_m > options_.clear_overhang_m ? clear_count_[u] + 1 : 0;
    low_score_count_[u] = s.safety < plan_.steps[u].safety - options_.score_drop ? low_score_count_[u] + 1 : 0;
  }
  if (!has_reference_) {
    // No planning map given: this first map is the reference of the reaches.
    for (int i = 0; i < n; ++i) reference_[static_cast<std::size_t>(i)] = a.steps[static_cast<std::size_t>(i)].reach;
    has_reference_ = true;
  }
  d.action = ReplanAction::kKeep;
  const std::size_t uk = static_cast<std::size_t>(k);
  const StepAssessment& landing = a.steps[uk];
  double sx = 0.0, sy = 0.0;
  const bool moved = SupportShift(reference_[uk], landing.reach, options_.landing_moved_m, &sx, &sy);
  ReplanReason landing_reason = ReplanReason::kNone;
  if (clear_count_[uk] > 0) {
    landing_reason = ReplanReason::kLandingClearlyInvalid;
  } else if (options_.landing_moved_m > 0.0 && moved) {
    landing_reason = ReplanReason::kLandingMoved;
  } else if (invalid_count_[uk] >= options_.invalid_maps) {
    landing_reason = ReplanReason::kLandingInvalid;
  } else if (landing.valid() && low_score_count_[uk] >= options_.score_drop_maps) {
    landing_reason = ReplanReason::kScoreDrop;
  }
  if (landing_reason != ReplanReason::kNone) {
    if (t <= TouchdownTime(k) - options_.min_revision_lead_s) {
      d.action = ReplanAction::kRevise;
      d.reason = landing_reason;
      d.replan_from = k;
      d.why = landing.why;
      // The shift is evidence of its own whatever triggered the revision: a candidate.
      d.shift_known = SupportShift(reference_[uk], landing.reach, std::max(options_.landing_moved_m, 0.005), &sx, &sy);
      d.shift_x = sx;
      d.shift_y = sy;
      return d;
    }
    // Too near touchdown: the controller could not take it (and the landing slides out of
    // the camera's view, so it looks worse than it is). Later steps may still be revised.
    d.held_by_lead = true;
    d.held_reason = landing_reason;
  }
  if (options_.later_invalid_maps > 0) {
    for (int i = k + 1; i < n; ++i) {
      if (clear_count_[static_cast<std::size_t>(i)] >= options_.later_invalid_maps) {
        d.action = ReplanAction::kRevise;
        d.reason = ReplanReason::kLaterStepInvalid;
        d.replan_from = i;
        d.why = a.steps[static_cast<std::size_t>(i)].why;
        return d;
      }
    }
  }
  return d;
}

}  // namespace footfall::planning
