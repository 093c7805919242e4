// ReplanPolicy: when the plan being walked is revised (paper Sec. V on-the-fly replanning).
// Hand-made assessments, one per map, on a fixed time line: the plan is requested at 1.0 s,
// step 0 touches down at 1.5 s, then one step every 0.7 s; maps come every 1/30 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/planning/replan_policy.hpp"

namespace footfall::planning {
namespace {

constexpr double kFrame = 1.0 / 30.0;

WalkedPlan FourSteps(double first_touchdown_s = 1.5) {
  WalkedPlan w;
  w.stance = {Side::kRight, 0.0, -0.1, 0.0, 0.0, -1, 0.0};
  for (int i = 0; i < 4; ++i) {
    w.steps[i] = {i % 2 == 0 ? Side::kLeft : Side::kRight, 0.3 * (i + 1), i % 2 == 0 ? 0.1 : -0.1, 0.0, 0.0, i, 0.8};
  }
  w.n = 4;
  w.planned_at_s = 1.0;
  w.first_touchdown_s = first_touchdown_s;
  w.step_period_s = 0.7;
  return w;
}

// Every step valid, carried, and scored as planned.
PlanAssessment AllGood() {
  PlanAssessment a;
  a.n = 4;
  for (int i = 0; i < 4; ++i) a.steps[i] = {Validity::kValid, 0.0, 0.8};
  return a;
}

// Step i invalid; with `overhang_m` > 0 the sole overhangs its ground (clearly invalid).
PlanAssessment Invalid(int i, double overhang_m, Validity why = Validity::kNearEdge) {
  PlanAssessment a = AllGood();
  a.steps[i].why = why;
  a.steps[i].overhang_m = overhang_m;
  a.steps[i].safety = 0.5;
  if (a.first_invalid < 0 || i < a.first_invalid) a.first_invalid = i;
  return a;
}

PlanAssessment Scored(int i, double safety) {
  PlanAssessment a = AllGood();
  a.steps[i].safety = safety;
  return a;
}

ReplanPolicy Started(const ReplanPolicyOptions& o = {}, double first_touchdown_s = 1.5) {
  ReplanPolicy p(o);
  p.Start(FourSteps(first_touchdown_s));
  return p;
}

TEST(ReplanPolicy, DefaultsAreTheDocumentedOnes) {
  const ReplanPolicyOptions o;
  EXPECT_EQ(o.invalid_maps, 5);
  EXPECT_EQ(o.clear_overhang_m, 0.0);
  EXPECT_EQ(o.score_drop, 0.25);
  EXPECT_EQ(o.score_drop_maps, 3);
  EXPECT_EQ(o.later_invalid_maps, 5);
  EXPECT_EQ(o.min_revision_lead_s, 0.2);
  EXPECT_EQ(o.replan_window_s, 1.5);
  EXPECT_EQ(o.landing_moved_m, 0.02);
}

// Every step valid, with the ground's reach from the sole centre (toe, heel, left, right).
PlanAssessment Reaching(double toe, double heel, double left = 0.14, double right = 0.14) {
  PlanAssessment a = AllGood();
  for (int i = 0; i < 4; ++i) {
    a.steps[i].reach.m = {toe, heel, left, right};
    a.steps[i].reach.seen = {true, true, true, true};
  }
  return a;
}

ReplanPolicy StartedWithReference(const ReplanPolicyOptions& o = {}) {
  ReplanPolicy p(o);
  const PlanAssessment planned = Reaching(0.15, 0.15);
  p.Start(FourSteps(), &planned);
  return p;
}

TEST(ReplanPolicy, ALandingWhoseGroundMovedIsRevisedWhileStillValid) {
  // The stone under the landing pulled toward the toe (Sec. VII-B): 1.5 cm on one map (below
  // landing_moved_m), then 3 cm, the sole still valid on it: revised on that map, the shift
  // given in the sole's frame for the revision to follow the stone.
  ReplanPolicy p = StartedWithReference();
  EXPECT_EQ(p.Decide(1.0, Reaching(0.15, 0.15)).action, ReplanAction::kKeep);
  EXPECT_EQ(p.Decide(1.0 + kFrame, Reaching(0.165, 0.135)).action, ReplanAction::kKeep);
  const ReplanDecision d = p.Decide(1.0 + 2 * kFrame, Reaching(0.18, 0.12));
  EXPECT_EQ(d.action, ReplanAction::kRevise);
  EXPECT_EQ(d.reason, ReplanReason::kLandingMoved);
  EXPECT_EQ(d.replan_from, 0);
  EXPECT_EQ(d.why, Validity::kValid);
  ASSERT_TRUE(d.shift_known);
  EXPECT_NEAR(d.shift_x, 0.03, 1e-12);
  EXPECT_EQ(d.shift_y, 0.0);
  // Sideways (toward the sole's right): the same along y.
  ReplanPolicy q = StartedWithReference();
  const ReplanDecision e = q.Decide(1.0, Reaching(0.15, 0.15, 0.115, 0.165));
  EXPECT_EQ(e.reason, ReplanReason::kLandingMoved);
  EXPECT_EQ(e.shift_x, 0.0);
  EXPECT_NEAR(e.shift_y, -0.025, 1e-12);
  // Within min_revision_lead_s of the touchdown (1.5 s) the landing is held.
  ReplanPolicy r = StartedWithReference();
  const ReplanDecision late = r.Decide(1.5 - 0.1, Reaching(0.18, 0.12));
  EXPECT_EQ(late.action, ReplanAction::kKeep);
  EXPECT_TRUE(late.held_by_lead);
  EXPECT_EQ(late.held_reason, ReplanReason::kLandingMoved);
}

TEST(ReplanPolicy, OneSidedOrUnseenReachChangesAreNoMove) {
  // The mapper's flicker moves one edge (a cell or a few), cuts the stone (both sides
  // shrink), merges it with a neighbour (one side grows) or loses an edge from view: none is
  // a stone moving, on any number of maps.
  ReplanPolicy p = StartedWithReference();
  PlanAssessment unseen = Reaching(0.20, 0.10);
  unseen.steps[0].reach.seen[0] = false;
  const std::vector<PlanAssessment> maps = {Reaching(0.20, 0.15), Reaching(0.15, 0.10), Reaching(0.12, 0.12),
                                            Reaching(0.30, 0.15), Reaching(0.15, 0.15, 0.10, 0.14), unseen};
  double t = 1.0;
  for (int k = 0; k < 12; ++k, t += kFrame) {
    const ReplanDecision d = p.Decide(t, maps[static_cast<std::size_t>(k) % maps.size()]);
    EXPECT_EQ(d.action, ReplanAction::kKeep) << "map " << k << ": " << ToString(d.reason);
  }
  // landing_moved_m = 0: a real move is not a reason either.
  ReplanPolicyOptions off;
  off.landing_moved_m = 0.0;
  ReplanPolicy q = StartedWithReference(off);
  EXPECT_EQ(q.Decide(1.0, Reaching(0.20, 0.10)).action, ReplanAction::kKeep);
}

TEST(ReplanPolicy, ARevisionIsTheNewReferenceOfTheReaches) {
  ReplanPolicy p = StartedWithReference();
  ASSERT_EQ(p.Decide(1.0, Reaching(0.18, 0.12)).action, ReplanAction::kRevise);
  // The revision followed the stone; on the revision's map the new landing has its own
  // reaches: the same map again is no move, a further 3 cm is.
  const PlanAssessment at_revision = Reaching(0.16, 0.14);
  p.Revised(p.plan().steps.data(), p.plan().n, &at_revision);
  EXPECT_EQ(p.Decide(1.0 + kFrame, Reaching(0.16, 0.14)).action, ReplanAction::kKeep);
  const ReplanDecision d = p.Decide(1.0 + 2 * kFrame, Reaching(0.19, 0.11));
  EXPECT_EQ(d.reason, ReplanReason::kLandingMoved);
  EXPECT_NEAR(d.shift_x, 0.03, 1e-12);
  // Without a reference the first map Decide sees is it: its reaches are no move.
  ReplanPolicy q = Started();
  EXPECT_EQ(q.Decide(1.0, Reaching(0.18, 0.12)).action, ReplanAction::kKeep);
  EXPECT_EQ(q.Decide(1.0 + kFrame, Reaching(0.21, 0.09)).reason, ReplanReason::kLandingMoved);
}

TEST(ReplanPolicy, AClearlyInvalidLandingCarriesTheShiftItsReachesShow) {
  // The heel already over the gap: revised as clearly invalid, and the shift is known for
  // the revision's candidate (the old landing carried with the stone).
  ReplanPolicy p = StartedWithReference();
  PlanAssessment a = Reaching(0.20, 0.10);
  a.steps[0].why = Validity::kOffTerrain;
  a.steps[0].overhang_m = 0.01;
  const ReplanDecision d = p.Decide(1.0, a);
  EXPECT_EQ(d.reason, ReplanReason::kLandingClearlyInvalid);
  ASSERT_TRUE(d.shift_known);
  EXPECT_NEAR(d.shift_x, 0.05, 1e-12);
  // SupportShift itself: opposite changes give their mean, anything else nothing.
  SupportReach before, now;
  before.m = {0.15, 0.15, 0.14, 0.14};
  before.seen = {true, true, true, true};
  now = before;
  now.m = {0.19, 0.12, 0.14, 0.14};
  double sx = 1.0, sy = 1.0;
  EXPECT_TRUE(SupportShift(before, now, 0.02, &sx, &sy));
  EXPECT_NEAR(sx, 0.035, 1e-12);
  EXPECT_EQ(sy, 0.0);
  EXPECT_FALSE(SupportShift(before, now, 0.035, &sx, &sy));  // the heel moved 3 cm only
  EXPECT_EQ(sx, 0.0);
}

TEST(ReplanPolicy, AOneFrameFlickerIsAbsorbed) {
  ReplanPolicy p = Started();
  double t = 1.0;
  // valid, invalid, valid, ... on consecutive maps, the landing and a later step alike,
  // including the split of a stone into two regions (kMixedRegions): never a revision.
  for (int k = 0; k < 12; ++k, t += kFrame) {
    const PlanAssessment a = k % 2 == 0 ? AllGood() : Invalid(k % 4 == 1 ? 0 : 1, 0.0, Validity::kMixedRegions);
    const ReplanDecision d = p.Decide(t, a);
    EXPECT_EQ(d.action, ReplanAction::kKeep) << "map " << k << ": " << ToString(d.reason);
  }
}

TEST(ReplanPolicy, ALandingInvalidOnInvalidMapsConsecutiveMapsIsRevised) {
  ReplanPolicyOptions o;
  o.invalid_maps = 3;
  ReplanPolicy p = Started(o);
  double t = 1.0;
  // Two invalid maps, a valid one (the count restarts), then three invalid: revised on the third.
  for (int k = 0; k < 2; ++k, t += kFrame) EXPECT_EQ(p.Decide(t, Invalid(0, 0.0)).action, ReplanAction::kKeep);
  EXPECT_EQ(p.Decide(t, AllGood()).action, ReplanAction::kKeep);
  t += kFrame;
  for (int k = 0; k < 2; ++k, t += kFrame) EXPECT_EQ(p.Decide(t, Invalid(0, 0.0)).action, ReplanAction::kKeep);
  const ReplanDecision d = p.Decide(t, Invalid(0, 0.0));
  EXPECT_EQ(d.action, ReplanAction::kRevise);
  EXPECT_EQ(d.reason, ReplanReason::kLandingInvalid);
  EXPECT_EQ(d.replan_from, 0);
  EXPECT_EQ(d.why, Validity::kNearEdge);
}

TEST(ReplanPolicy, AClearlyInvalidLandingIsRevisedOnTheFirstMap) {
  for (const double overhang : {0.005, 0.03, 0.06}) {
    ReplanPolicy p = Started();
    EXPECT_EQ(p.Decide(1.1, AllGood()).action, ReplanAction::kKeep);
    const ReplanDecision d = p.Decide(1.1 + kFrame, Invalid(0, overhang, Validity::kOffTerrain));
    EXPECT_EQ(d.action, ReplanAction::kRevise) << "overhang " << overhang;
    EXPECT_EQ(d.reason, ReplanReason::kLandingClearlyInvalid);
    EXPECT_EQ(d.replan_from, 0);
    EXPECT_EQ(d.why, Validity::kOffTerrain);
  }
  // With a larger clear margin, the same small overhang waits for invalid_maps maps.
  ReplanPolicyOptions o;
  o.clear_overhang_m = 0.02;
  ReplanPolicy p = Started(o);
  EXPECT_EQ(p.Decide(1.1, Invalid(0, 0.015)).action, ReplanAction::kKeep);
  EXPECT_EQ(p.Decide(1.1 + kFrame, Invalid(0, 0.025)).action, ReplanAction::kRevise);
}

TEST(ReplanPolicy, AScoreDropIsRevisedOnlyWhenLargeAndLasting) {
  ReplanPolicyOptions o;  // drop 0.25 on 3 consecutive maps; planned score 0.8
  ReplanPolicy p = Started(o, 2.5);  // a long swing: every map below is before the lead time
  double t = 1.0;
  // A wobble of 0.2 (inside the margin) for many maps: kept.
  for (int k = 0; k < 10; ++k, t += kFrame) EXPECT_EQ(p.Decide(t, Scored(0, 0.6)).action, ReplanAction::kKeep);
  // A drop of 0.3 for two maps, then back: kept (the count restarts).
  for (int k = 0; k < 2; ++k, t += kFrame) EXPECT_EQ(p.Decide(t, Scored(0, 0.5)).action, ReplanAction::kKeep);
  EXPECT_EQ(p.Decide(t, Scored(0, 0.7)).action, ReplanAction::kKeep);
  t += kFrame;
  // Three maps of it: revised on the third.
  for (int k = 0; k < 2; ++k, t += kFrame) EXPECT_EQ(p.Decide(t, Scored(0, 0.5)).action, ReplanAction::kKeep);
  const ReplanDecision d = p.Decide(t, Scored(0, 0.5));
  EXPECT_EQ(d.action, ReplanAction::kRevise);
  EXPECT_EQ(d.reason, ReplanReason::kScoreDrop);
  EXPECT_EQ(d.replan_from, 0);
  // No safer landing found: Rebaseline makes 0.5 the reference, the same drop is not asked again.
  p.Rebaseline(0, Scored(0, 0.5));
  for (int k = 0; k < 5; ++k) EXPECT_EQ(p.Decide(t += kFrame, Scored(0, 0.5)).action, ReplanAction::kKeep);
}

TEST(ReplanPolicy, NoLandingRevisionWithinTheLeadTimeOfTouchdown) {
  ReplanPolicy p = Started();  // step 0 touches down at 1.5 s, lead 0.2 s
  const ReplanDecision held = p.Decide(1.31, Invalid(0, 0.05, Validity::kOffTerrain));
  EXPECT_EQ(held.action, ReplanAction::kKeep);
  EXPECT_TRUE(held.held_by_lead);
  EXPECT_EQ(held.held_reason, ReplanReason::kLandingClearlyInvalid);
  // Just before the lead time, the same map revises.
  ReplanPolicy q = Started();
  const ReplanDecision d = q.Decide(1.29, Invalid(0, 0.05, Validity::kOffTerrain));
  EXPECT_EQ(d.action, ReplanAction::kRevise);
  EXPECT_FALSE(d.held_by_lead);
  // Behind a held landing, a later step that stays clearly invalid is still revised.
  ReplanPolicyOptions o;
  o.later_invalid_maps = 2;
  ReplanPolicy r = Started(o);
  PlanAssessment both = Invalid(0, 0.05);
  both.steps[1] = {Validity::kOffTerrain, 0.06, 0.0};
  EXPECT_EQ(r.Decide(1.31, both).action, ReplanAction::kKeep);
  const ReplanDecision later = r.Decide(1.31 + kFrame, both);
  EXPECT_EQ(later.action, ReplanAction::kRevise);
  EXPECT_TRUE(later.held_by_lead);
  EXPECT_EQ(later.reason, ReplanReason::kLaterStepInvalid);
  EXPECT_EQ(later.replan_from, 1);
}

TEST(ReplanPolicy, AfterTouchdownTheNextStepIsTheLandingAndLandedStepsAreIgnored) {
  ReplanPolicy p = Started();
  // At 1.6 s step 0 has landed (1.5 s): its cells are under the robot and may look invalid.
  PlanAssessment a = Invalid(0, 0.06, Validity::kOffTerrain);
  ReplanDecision d = p.Decide(1.6, a);
  EXPECT_EQ(d.action, ReplanAction::kKeep);
  EXPECT_EQ(d.next_landing, 1);
  // Step 1 (touchdown 2.2 s) clearly invalid: revised from step 1, step 0 kept.
  a.steps[1] = {Validity::kOffTerrain, 0.03, 0.2};
  d = p.Decide(1.6 + kFrame, a);
  EXPECT_EQ(d.action, ReplanAction::kRevise);
  EXPECT_EQ(d.reason, ReplanReason::kLandingClearlyInvalid);
  EXPECT_EQ(d.replan_from, 1);
  EXPECT_EQ(p.TouchdownTime(1), 2.2);
}

TEST(ReplanPolicy, LaterStepsWaitForLaterInvalidMapsOrAreNeverRevised) {
  ReplanPolicyOptions o;
  o.later_invalid_maps = 3;
  ReplanPolicy p = Started(o);
  double t = 1.0;
  // A later step invalid but carried (no overhang): never counts.
  for (int k = 0; k < 10; ++k, t += kFrame) EXPECT_EQ(p.Decide(t, Invalid(2, 0.0)).action, ReplanAction::kKeep);
  for (int k = 0; k < 2; ++k, t += kFrame) EXPECT_EQ(p.Decide(t, Invalid(2, 0.02)).action, ReplanAction::kKeep);
  const ReplanDecision d = p.Decide(t, Invalid(2, 0.02));
  EXPECT_EQ(d.action, ReplanAction::kRevise);
  EXPECT_EQ(d.reason, ReplanReason::kLaterStepInvalid);
  EXPECT_EQ(d.replan_from, 2);
  o.later_invalid_maps = 0;
  ReplanPolicy never = Started(o);
  t = 1.0;
  for (int k = 0; k < 20; ++k, t += kFrame) EXPECT_EQ(never.Decide(t, Invalid(2, 0.06)).action, ReplanAction::kKeep);
}

TEST(ReplanPolicy, NoCheckAfterTheReplanWindow) {
  ReplanPolicy p = Started();  // planned at 1.0 s, window 1.5 s
  EXPECT_EQ(p.Decide(2.49, AllGood()).action, ReplanAction::kKeep);
  const ReplanDecision d = p.Decide(2.51, Invalid(2, 0.06));
  EXPECT_EQ(d.action, ReplanAction::kExpired);
  EXPECT_FALSE(p.active());
  EXPECT_EQ(p.Decide(2.55, Invalid(2, 0.06)).action, ReplanAction::kNone);
  // Every step landed: expired as well.
  ReplanPolicyOptions o;
  o.replan_window_s = 10.0;
  ReplanPolicy q = Started(o);
  EXPECT_EQ(q.Decide(1.5 + 3 * 0.7 + 0.01, AllGood()).action, ReplanAction::kExpired);
}

TEST(ReplanPolicy, RevisedRestartsTheEvidence) {
  ReplanPolicyOptions o;
  o.invalid_maps = 2;
  ReplanPolicy p = Started(o);
  EXPECT_EQ(p.Decide(1.0, Invalid(0, 0.0)).action, ReplanAction::kKeep);
  ASSERT_EQ(p.Decide(1.0 + kFrame, Invalid(0, 0.0)).action, ReplanAction::kRevise);
  WalkedPlan w = FourSteps();
  w.steps[0].x += 0.05;
  p.Revised(w.steps.data(), 3);
  EXPECT_EQ(p.plan().n, 3);
  EXPECT_EQ(p.plan().steps[0].x, w.steps[0].x);
  // One more invalid map is the first of a new count.
  EXPECT_EQ(p.Decide(1.0 + 2 * kFrame, Invalid(0, 0.0)).action, ReplanAction::kKeep);
}

TEST(ReplanPolicy, TheSameMapsGiveTheSameDecisions) {
  std::vector<PlanAssessment> maps;
  for (int k = 0; k < 40; ++k) {
    // A fixed pseudo-random sequence of flickers, drops and overhangs.
    const int r = (k * 7919 + 13) % 11;
    maps.push_back(r < 5 ? AllGood() : r < 8 ? Invalid(r % 4, 0.0) : r < 10 ? Scored(0, 0.4) : Invalid(1, 0.02));
  }
  auto run = [&maps] {
    ReplanPolicy p = Started();
    std::vector<int> out;
    double t = 1.0;
    for (const PlanAssessment& a : maps) {
      const ReplanDecision d = p.Decide(t, a);
      out.push_back(static_cast<int>(d.action) * 100 + static_cast<int>(d.reason) * 10 + d.replan_from + 1);
      if (d.action == ReplanAction::kRevise) p.Revised(p.plan().steps.data(), p.plan().n);
      t += kFrame;
    }
    return out;
  };
  const std::vector<int> a = run(), b = run();
  EXPECT_EQ(a, b);
  EXPECT_NE(std::count(a.begin(), a.end(), a.front()), static_cast<long>(a.size())) << "the sequence should decide something";
}

TEST(ReplanPolicy, OptionsOutOfRangeThrowNamingTheField) {
  auto expect_throw = [](ReplanPolicyOptions o, const std::string& field) {
    try {
      ReplanPolicy p(o);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("ReplanPolicyOptions." + field), std::string::npos) << e.what();
    }
  };
  ReplanPolicyOptions o;
  o.invalid_maps = 0;
  expect_throw(o, "invalid_maps");
  o = {};
  o.clear_overhang_m = 0.1;
  expect_throw(o, "clear_overhang_m");
  o = {};
  o.score_drop = 0.0;
  expect_throw(o, "score_drop");
  o = {};
  o.later_invalid_maps = 11;
  expect_throw(o, "later_invalid_maps");
  o = {};
  o.landing_moved_m = 0.3;
  expect_throw(o, "landing_moved_m");
  o = {};
  o.min_revision_lead_s = -0.1;
  expect_throw(o, "min_revision_lead_s");
  o = {};
  o.replan_window_s = std::numeric_limits<double>::quiet_NaN();
  expect_throw(o, "replan_window_s");
}

}  // namespace
}  // namespace footfall::planning
