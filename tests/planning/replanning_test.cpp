// FootstepPlanner::CheckPlan and Replan: on-the-fly replanning (paper Sec. VI-B) when a new
// map moves the stone under the landing step.
#include <gtest/gtest.h>

#include <cmath>

#include "footfall/planning/footstep_planner.hpp"
#include "footfall/planning/replan_policy.hpp"
#include "stepping_stone_maps.hpp"

namespace footfall::planning {
namespace {

using terrain::TerrainBox;
using testing::TestScene;

PlannerOptions TestOptions() {
  PlannerOptions o;
  o.time_budget_us = 1e9;
  o.max_samples = 3000;
  return o;
}

PlanRequest RequestFor(const TestScene& s) {
  PlanRequest r;
  r.stance = s.stance;
  r.time_s = s.map.stamp_s;
  return r;
}

// The scene with box `i` moved by (dx, dy), re-rasterized.
TestScene Moved(TestScene s, int i, double dx, double dy) {
  s.boxes[static_cast<std::size_t>(i)].center += Eigen::Vector3d(dx, dy, 0.0);
  testing::Rasterize(&s);
  return s;
}

TEST(Replanning, AnUnchangedMapKeepsThePlan) {
  FootstepPlanner planner(TestOptions());
  const TestScene s = testing::MakeSteppingStones(2);
  PlanResult first, again;
  ASSERT_EQ(planner.Plan(RequestFor(s), s.map, &first), PlanStatus::kOk) << first.Reason();
  EXPECT_TRUE(planner.CheckPlan(s.stance, first.steps.data(), first.num_steps, s.map).valid);
  ASSERT_EQ(planner.Replan(RequestFor(s), first.steps.data(), first.num_steps, s.map, &again),
            PlanStatus::kOk);
  EXPECT_FALSE(again.revised);
  ASSERT_EQ(again.num_steps, first.num_steps);
  for (int i = 0; i < first.num_steps; ++i) {
    EXPECT_EQ(again.steps[i].x, first.steps[i].x);
    EXPECT_EQ(again.steps[i].y, first.steps[i].y);
  }
}

TEST(Replanning, AMovedStoneInvalidatesTheLandingStepAndYieldsARevisedOne) {
  FootstepPlanner planner(TestOptions());
  int tested = 0, revised_ok = 0;
  for (std::uint64_t seed = 1; seed <= 20 && tested < 8; ++seed) {
    const TestScene s = testing::MakeSteppingStones(seed);
    PlanResult plan;
    if (planner.Plan(RequestFor(s), s.map, &plan) != PlanStatus::kOk) continue;
    const int stone = plan.steps[0].region;
    // The paper pulls the stone about 8 cm with a rope; here forward, away from the robot.
    const TestScene moved = Moved(s, stone, 0.08, 0.0);
    const PlanCheck check = planner.CheckPlan(s.stance, plan.steps.data(), plan.num_steps, moved.map);
    if (check.valid) continue;  // the sole still fits on the moved stone: nothing to revise
    ++tested;
    EXPECT_EQ(check.first_invalid, 0) << "seed " << seed;
    PlanResult revised;
    if (planner.Replan(RequestFor(moved), plan.steps.data(), plan.num_steps, moved.map,
                       &revised) != PlanStatus::kOk) {
      // Only acceptable when the moved stone leaves no way on at all: a 30x budget agrees.
      PlannerOptions big = TestOptions();
      big.max_samples *= 30;
      big.max_nodes = big.max_samples + 1;
      FootstepPlanner reference(big);
      PlanResult r;
      EXPECT_NE(reference.Plan(RequestFor(moved), moved.map, &r), PlanStatus::kOk)
          << "seed " << seed << ": " << revised.Reason();
      continue;
    }
    ++revised_ok;
    EXPECT_TRUE(revised.revised);
    EXPECT_EQ(revised.kept_steps, 0);
    EXPECT_EQ(revised.first_invalid, 0);
    // A new landing step, valid on the new map, starting again from the same stance foot.
    EXPECT_TRUE(planner.CheckPlan(s.stance, revised.steps.data(), revised.num_steps, moved.map).valid);
    EXPECT_EQ(revised.steps[0].side, plan.steps[0].side);
    EXPECT_GT(std::hypot(revised.steps[0].x - plan.steps[0].x, revised.steps[0].y - plan.steps[0].y), 0.01);
    const terrain::TerrainBox& b = moved.boxes[static_cast<std::size_t>(revised.steps[0].region)];
    EXPECT_TRUE(testing::SoleInsideBox(revised.steps[0], b, 0.22, 0.12));
  }
  EXPECT_GE(tested, 5);
  EXPECT_GE(revised_ok, 4);
}

TEST(Replanning, ALaterInvalidStepKeepsTheLandingStep) {
  FootstepPlanner planner(TestOptions());
  int tested = 0, kept = 0;
  for (std::uint64_t seed = 1; seed <= 30 && tested < 5; ++seed) {
    const TestScene s = testing::MakeSteppingStones(seed);
    PlanResult plan;
    if (planner.Plan(RequestFor(s), s.map, &plan) != PlanStatus::kOk || plan.num_steps < 4) continue;
    if (plan.steps[2].region == plan.steps[0].region || plan.steps[2].region == plan.steps[1].region) continue;
    const TestScene moved = Moved(s, plan.steps[2].region, 0.10, 0.05);
    const PlanCheck check = planner.CheckPlan(s.stance, plan.steps.data(), plan.num_steps, moved.map);
    if (check.valid || check.first_invalid != 2) continue;
    PlanResult revised;
    if (planner.Replan(RequestFor(moved), plan.steps.data(), plan.num_steps, moved.map, &revised) !=
        PlanStatus::kOk) {
      continue;  // no way on from the kept steps nor from the stance: nothing to compare
    }
    ++tested;
    EXPECT_TRUE(revised.revised);
    EXPECT_EQ(revised.first_invalid, 2);
    EXPECT_TRUE(planner.CheckPlan(s.stance, revised.steps.data(), revised.num_steps, moved.map).valid);
    if (revised.kept_steps > 0) {
      EXPECT_EQ(revised.kept_steps, 2);  // the steps before the invalid one, whole
      EXPECT_EQ(revised.steps[0].x, plan.steps[0].x);
      EXPECT_EQ(revised.steps[1].x, plan.steps[1].x);
      EXPECT_NE(revised.steps[2].x, plan.steps[2].x);
      ++kept;
    }
  }
  EXPECT_GE(tested, 2);
  EXPECT_GE(kept, 1);
}

TEST(Replanning, CheckPlanNamesWhatBroke) {
  FootstepPlanner planner(TestOptions());
  const TestScene s = testing::MakeSteppingStones(2);
  PlanResult plan;
  ASSERT_EQ(planner.Plan(RequestFor(s), s.map, &plan), PlanStatus::kOk);
  // Raise the landing stone by 5 cm: the sole fits, but the surface moved.
  TestScene raised = s;
  auto& b = raised.boxes[static_cast<std::size_t>(plan.steps[0].region)];
  b.center.z() += 0.025;
  b.size.z() += 0.05;
  testing::Rasterize(&raised);
  PlanCheck c = planner.CheckPlan(s.stance, plan.steps.data(), plan.num_steps, raised.map);
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.first_invalid, 0);
  EXPECT_EQ(c.why, Validity::kSurfaceMoved);
  // A step out of reach of the one before it.
  Footstep steps[kMaxPlanSteps];
  std::copy(plan.steps.begin(), plan.steps.end(), steps);
  steps[1].x += 1.0;
  c = planner.CheckPlan(s.stance, steps, plan.num_steps, s.map);
  EXPECT_EQ(c.first_invalid, 1);
  EXPECT_EQ(c.why, Validity::kOutOfReach);
}

TEST(Replanning, HalfACellOfEdgeJitterDoesNotInvalidateAPlan) {
  // A landing step 12 mm from its stone's edge (planning wants 10 mm); the next map has the
  // edge 5 mm nearer (one half cell of mapper jitter): CheckPlan keeps the step (hysteresis
  // of replan_edge_slack), a 10 mm move does not.
  FootstepPlanner planner(TestOptions());
  TestScene s;
  s.boxes.push_back(testing::Box("stance", -0.1, -0.15, 0.1, 0.4, 0.3));
  s.boxes.push_back(testing::Box("landing", 0.25, 0.15, 0.1, 0.4, 0.3));
  testing::Rasterize(&s);
  s.stance.side = Side::kRight;
  s.stance.y = -0.1;
  s.stance.z = 0.1;
  Footstep step;
  step.side = Side::kLeft;
  step.x = 0.25;
  step.y = 0.15 - 0.15 + 0.06 + 0.0125;  // right side of the sole 12.5 mm inside
  step.z = 0.1;
  ASSERT_TRUE(planner.CheckPlan(s.stance, &step, 1, s.map).valid);
  TestScene jitter = Moved(s, 1, 0.0, 0.005);
  Footstep copy = step;
  EXPECT_NE(planner.validity_test().Test(&copy, s.stance, jitter.map), Validity::kValid);
  EXPECT_TRUE(planner.CheckPlan(s.stance, &step, 1, jitter.map).valid);
  const TestScene moved = Moved(s, 1, 0.0, 0.011);
  const PlanCheck c = planner.CheckPlan(s.stance, &step, 1, moved.map);
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.why, Validity::kNearEdge);
}

// AssessPlan: what the ReplanPolicy reads, per step. The overhang tells a stone pulled away
// (the sole hangs over nothing) from the mapper cutting one stone in two (CheckPlan's
// "across two regions", but every cell under the sole still carries it).
TEST(Replanning, AssessPlanOnAnUnchangedMapIsAllValidCarriedAndScoredAsPlanned) {
  FootstepPlanner planner(TestOptions());
  const TestScene s = testing::MakeSteppingStones(2);
  PlanResult plan;
  ASSERT_EQ(planner.Plan(RequestFor(s), s.map, &plan), PlanStatus::kOk) << plan.Reason();
  PlanAssessment a;
  planner.AssessPlan(s.stance, plan.steps.data(), plan.num_steps, s.map, &a);
  ASSERT_EQ(a.n, plan.num_steps);
  EXPECT_EQ(a.first_invalid, -1);
  for (int i = 0; i < a.n; ++i) {
    EXPECT_TRUE(a.steps[i].valid()) << "step " << i << ": " << ToString(a.steps[i].why);
    EXPECT_EQ(a.steps[i].overhang_m, 0.0) << "step " << i;
    EXPECT_NEAR(a.steps[i].safety, plan.steps[i].safety, 1e-9) << "step " << i;
  }
}

TEST(Replanning, AssessPlanMeasuresTheOverhangOfAMovedOrRemovedStone) {
  FootstepPlanner planner(TestOptions());
  int tested = 0;
  for (std::uint64_t seed = 1; seed <= 20 && tested < 6; ++seed) {
    const TestScene s = testing::MakeSteppingStones(seed);
    PlanResult plan;
    if (planner.Plan(RequestFor(s), s.map, &plan) != PlanStatus::kOk) continue;
    const int stone = plan.steps[0].region;
    const TerrainBox& b = s.boxes[static_cast<std::size_t>(stone)];
    // Pulled along the sole's heel-to-toe axis by 8 cm, away from the robot (the paper's rope).
    const TestScene moved = Moved(s, stone, 0.08 * std::cos(b.yaw), 0.08 * std::sin(b.yaw));
    PlanAssessment a;
    planner.AssessPlan(s.stance, plan.steps.data(), plan.num_steps, moved.map, &a);
    if (a.steps[0].valid()) continue;  // the sole still fits on the moved stone
    ++tested;
    EXPECT_EQ(a.first_invalid, 0) << "seed " << seed;
    // The sole's heel hangs over the gap: by the move less the clearance it had, in 5 mm steps.
    const double clearance = testing::SoleClearanceInBox(plan.steps[0], moved.boxes[static_cast<std::size_t>(stone)], 0.22, 0.12);
    EXPECT_LT(clearance, 0.0) << "seed " << seed;
    EXPECT_GE(a.steps[0].overhang_m, std::min(-clearance, 0.06) - 0.011) << "seed " << seed << " clearance " << clearance;
    EXPECT_LE(a.steps[0].overhang_m, -clearance + 0.011) << "seed " << seed;
    EXPECT_LT(a.steps[0].safety, plan.steps[0].safety) << "seed " << seed;
    // The stone removed altogether: not even the sole centre is carried.
    TestScene gone = s;
    gone.boxes.erase(gone.boxes.begin() + stone);  // the floor is forbidden: nothing there
    testing::Rasterize(&gone);
    planner.AssessPlan(s.stance, plan.steps.data(), plan.num_steps, gone.map, &a);
    EXPECT_FALSE(a.steps[0].valid());
    EXPECT_EQ(a.steps[0].overhang_m, 0.06) << "seed " << seed;
    EXPECT_EQ(a.steps[0].safety, 0.0);
  }
  EXPECT_GE(tested, 4);
}

TEST(Replanning, AStoneCutInTwoRegionsIsInvalidButCarried) {
  // The landing stone as two touching boxes of the same height (the mapper's split of one
  // stone): CheckPlan refuses the step (two regions, or the cut as an edge), the overhang is 0.
  FootstepPlanner planner(TestOptions());
  TestScene s;
  s.boxes.push_back(testing::Box("stance", -0.1, -0.15, 0.1, 0.4, 0.3));
  s.boxes.push_back(testing::Box("landing_back", 0.175, 0.15, 0.1, 0.15, 0.3));
  s.boxes.push_back(testing::Box("landing_front", 0.325, 0.15, 0.1, 0.15, 0.3));
  testing::Rasterize(&s);
  s.stance.side = Side::kRight;
  s.stance.y = -0.1;
  s.stance.z = 0.1;
  Footstep step;
  step.side = Side::kLeft;
  step.x = 0.25;
  step.y = 0.15;
  step.z = 0.1;
  PlanAssessment a;
  planner.AssessPlan(s.stance, &step, 1, s.map, &a);
  EXPECT_FALSE(a.steps[0].valid());
  EXPECT_EQ(a.steps[0].overhang_m, 0.0);
  // The same step 3 cm lower than the stones: the surface does not carry it at its height.
  Footstep low = step;
  low.z = 0.07;
  planner.AssessPlan(s.stance, &low, 1, s.map, &a);
  EXPECT_EQ(a.steps[0].overhang_m, 0.06);
}

// A stance stone, a landing stone 0.30 x 0.28 m centred at (0.30 + landing_dx, 0.16) and a
// 0.36 m stone at (0.62, -0.17) for the second step, tops at 0.1 m, 1 cm apart sideways; the stance
// foot is the right one at (stance_x, -0.1).
TestScene PulledStoneCourse(double landing_dx, double stance_x = 0.0) {
  TestScene s;
  s.boxes.push_back(testing::Box("stance", -0.05, -0.1, 0.1, 0.40, 0.30));
  s.boxes.push_back(testing::Box("landing", 0.30 + landing_dx, 0.16, 0.1, 0.30, 0.28));
  s.boxes.push_back(testing::Box("next", 0.62, -0.17, 0.1, 0.36, 0.36));
  testing::Rasterize(&s);
  s.stance.side = Side::kRight;
  s.stance.x = stance_x;
  s.stance.y = -0.1;
  s.stance.z = 0.1;
  return s;
}

TEST(Replanning, AssessPlanReachesShowAStoneMovedUnderAStillValidSole) {
  // The landing stone pulled 3 cm toward the toe (the paper's rope, Sec. VII-B), the sole
  // centred on it still valid: the heel side's reach shrinks by 3 cm and the toe side's
  // grows by 3 cm (within a cell), the sides' do not change; SupportShift reads a 3 cm move
  // along the sole's x. One edge a cell nearer (the mapper's flicker) is no move.
  FootstepPlanner planner(TestOptions());
  const TestScene s = PulledStoneCourse(0.0);
  Footstep step;
  step.side = Side::kLeft;
  step.x = 0.30;
  step.y = 0.16;
  step.z = 0.1;
  PlanAssessment before, after, flicker;
  planner.AssessPlan(s.stance, &step, 1, s.map, &before);
  const SupportReach& r0 = before.steps[0].reach;
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(r0.seen[k]) << k;
  EXPECT_NEAR(r0.m[0], 0.15, 0.011);  // toe side: half the stone's length
  EXPECT_NEAR(r0.m[1], 0.15, 0.011);  // heel side
  EXPECT_NEAR(r0.m[2], 0.14, 0.011);  // left: half its width
  EXPECT_NEAR(r0.m[3], 0.14, 0.011);
  const TestScene moved = PulledStoneCourse(0.03);
  planner.AssessPlan(s.stance, &step, 1, moved.map, &after);
  EXPECT_TRUE(after.steps[0].valid()) << ToString(after.steps[0].why);
  const SupportReach& r1 = after.steps[0].reach;
  EXPECT_NEAR(r1.m[0] - r0.m[0], 0.03, 0.011);
  EXPECT_NEAR(r1.m[1] - r0.m[1], -0.03, 0.011);
  EXPECT_NEAR(r1.m[2], r0.m[2], 1e-9);
  double sx = 0.0, sy = 0.0;
  ASSERT_TRUE(SupportShift(r0, r1, 0.02, &sx, &sy));
  EXPECT_NEAR(sx, 0.03, 0.011);
  EXPECT_EQ(sy, 0.0);
  // The back edge a cell nearer, the front where it was: one side only, no move.
  TestScene cut = s;
  cut.boxes[1].center.x() += 0.005;
  cut.boxes[1].size.x() -= 0.01;
  testing::Rasterize(&cut);
  planner.AssessPlan(s.stance, &step, 1, cut.map, &flicker);
  EXPECT_FALSE(SupportShift(r0, flicker.steps[0].reach, 0.0, &sx, &sy));
  // The stone gone: nothing under the centre, no evidence either way.
  TestScene gone = s;
  gone.boxes.erase(gone.boxes.begin() + 1);
  testing::Rasterize(&gone);
  planner.AssessPlan(s.stance, &step, 1, gone.map, &flicker);
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(flicker.steps[0].reach.seen[k]) << k;
  EXPECT_FALSE(SupportShift(r0, flicker.steps[0].reach, 0.0, &sx, &sy));
}

TEST(Replanning, ALandingHintGivesARevisionTheSamplesMiss) {
  // The landing stone pulled 8 cm: from the stance foot at x = 0.008 the sole fits on it only
  // at the far end of the reachable region (sole centre x in about [0.35, 0.358] against
  // max_step_x 0.35 + 0.008), a sliver 12 samples miss. The old landing carried 5.6 cm with
  // the stone (the hint) lies in it: with it Replan answers with the hint as its landing;
  // without it, it finds nothing.
  PlannerOptions o = TestOptions();
  o.max_samples = 12;  // a budget that rarely hits the sliver
  o.stall_samples = 0;
  o.refine_iterations = 0;
  o.adjust_iterations = 0;
  o.min_steps = 1;  // the landing alone is an answer: the test is about finding it
  o.max_steps = 2;
  FootstepPlanner planner(o);
  const TestScene moved = PulledStoneCourse(0.08, 0.008);
  std::array<Footstep, 2> old{};
  old[0] = {Side::kLeft, 0.30, 0.16, 0.1, 0.0, -1, 0.0};
  old[1] = {Side::kRight, 0.62, -0.17, 0.1, 0.0, -1, 0.0};
  PlanRequest req = RequestFor(moved);
  PlanResult without, with;
  EXPECT_NE(planner.Replan(req, old.data(), 2, moved.map, &without), PlanStatus::kOk) << "the samples found the sliver";
  Footstep hint = old[0];
  hint.x += 0.056;
  ASSERT_EQ(planner.Replan(req, old.data(), 2, moved.map, &with, -1, &hint), PlanStatus::kOk) << with.Reason();
  EXPECT_TRUE(with.revised);
  EXPECT_EQ(with.kept_steps, 0);
  EXPECT_EQ(with.steps[0].x, hint.x);
  EXPECT_EQ(with.steps[0].y, hint.y);
  EXPECT_EQ(with.steps[0].side, Side::kLeft);
  EXPECT_GT(with.steps[0].safety, 0.0);
  EXPECT_TRUE(planner.CheckPlan(moved.stance, with.steps.data(), with.num_steps, moved.map).valid);
  // A hint out of reach or off the stone is not taken: the answer is as without one.
  Footstep far = hint;
  far.x += 0.10;
  PlanResult with_far;
  EXPECT_EQ(planner.Replan(req, old.data(), 2, moved.map, &with_far, -1, &far), without.status);
  Footstep nan = hint;
  nan.x = std::nan("");
  EXPECT_EQ(planner.Replan(req, old.data(), 2, moved.map, &with_far, -1, &nan), without.status);
}

TEST(Replanning, ReplanFromAValidStepReplansIt) {
  FootstepPlanner planner(TestOptions());
  const TestScene s = testing::MakeSteppingStones(2);
  PlanResult plan, again;
  ASSERT_EQ(planner.Plan(RequestFor(s), s.map, &plan), PlanStatus::kOk);
  ASSERT_GE(plan.num_steps, 3);
  ASSERT_EQ(planner.Replan(RequestFor(s), plan.steps.data(), plan.num_steps, s.map, &again, 1), PlanStatus::kOk);
  EXPECT_TRUE(again.revised);
  EXPECT_EQ(again.first_invalid, 1);
  EXPECT_EQ(again.kept_steps, 1);
  EXPECT_EQ(again.steps[0].x, plan.steps[0].x);
  EXPECT_TRUE(planner.CheckPlan(s.stance, again.steps.data(), again.num_steps, s.map).valid);
}

TEST(Replanning, NoWayOnIsAnExplicitFailure) {
  FootstepPlanner planner(TestOptions());
  const TestScene s = testing::MakeSteppingStones(2);
  PlanResult plan, revised;
  ASSERT_EQ(planner.Plan(RequestFor(s), s.map, &plan), PlanStatus::kOk);
  TestScene gone = s;
  gone.boxes.resize(1);  // only the stance stone is left
  testing::Rasterize(&gone);
  EXPECT_EQ(planner.Replan(RequestFor(gone), plan.steps.data(), plan.num_steps, gone.map, &revised),
            PlanStatus::kNoFeasiblePlan);
  EXPECT_EQ(revised.num_steps, 0);
  EXPECT_TRUE(revised.revised);
  EXPECT_NE(std::string(revised.Reason()).find("no feasible plan on the new map"), std::string::npos)
      << revised.Reason();
}

}  // namespace
}  // namespace footfall::planning
