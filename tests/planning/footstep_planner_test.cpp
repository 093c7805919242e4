// FootstepPlanner (paper Sec. V, Algorithm 1): plans on generated stepping stones and
// narrow beams, checked against the ground-truth boxes.
#include "footfall/planning/footstep_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <limits>

#include "stepping_stone_maps.hpp"

// Counts heap allocations in this test binary, to check that planning does not allocate.
namespace {
std::size_t g_allocations = 0;
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace footfall::planning {
namespace {

using testing::MakeNarrowPath;
using testing::MakeSteppingStones;
using testing::SoleInsideBox;
using testing::TestScene;

PlannerOptions TestOptions() {
  PlannerOptions o;
  o.time_budget_us = 1e9;  // sample budget only: deterministic
  o.max_samples = 3000;
  return o;
}

PlanRequest RequestFor(const TestScene& s) {
  PlanRequest r;
  r.stance = s.stance;
  r.time_s = s.map.stamp_s;
  return r;
}

// Mean ground-truth edge distance of the sole centres (the paper's blue vs red paths).
double MeanEdgeDistance(const TestScene& s, const Footstep* steps, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += s.map.grid.At(steps[i].x, steps[i].y).edge_distance;
  return n > 0 ? sum / n : 0.0;
}

TEST(FootstepPlanner, EveryStepLiesOnAStoneWithEveryTestPointInside) {
  FootstepPlanner planner(TestOptions());
  const PlannerOptions& o = planner.options();
  int ok = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const TestScene s = MakeSteppingStones(seed);
    PlanResult r;
    if (planner.Plan(RequestFor(s), s.map, &r) != PlanStatus::kOk) continue;
    ++ok;
    ASSERT_GE(r.num_steps, o.min_steps);
    ASSERT_LE(r.num_steps, o.max_steps);
    for (int i = 0; i < r.num_steps; ++i) {
      const Footstep& q = r.steps[static_cast<std::size_t>(i)];
      ASSERT_GE(q.region, 0) << "seed " << seed << " step " << i;
      ASSERT_LT(q.region, static_cast<int>(s.boxes.size()));
      const terrain::TerrainBox& b = s.boxes[static_cast<std::size_t>(q.region)];
      EXPECT_TRUE(SoleInsideBox(q, b, o.foot.length, o.foot.width))
          << "seed " << seed << " step " << i << " off stone " << b.name;
      EXPECT_NEAR(q.z, b.TopZ(), 1e-6);
      const double c = std::cos(q.yaw), sn = std::sin(q.yaw);
      for (const TestPoints::Point& p : planner.test_points().validity()) {
        const double wx = q.x + c * p.x - sn * p.y, wy = q.y + sn * p.x + c * p.y;
        EXPECT_TRUE(b.ContainsXY(wx, wy)) << "seed " << seed << " step " << i;
        // And no higher box covers the point: it is on the stone's visible top.
        EXPECT_EQ(s.map.grid.At(wx, wy).region, q.region);
      }
    }
  }
  EXPECT_GE(ok, 30) << "too few stepping-stone maps planned to test anything";
}

TEST(FootstepPlanner, PlansAlternateFeetAndRespectEveryKinematicLimit) {
  FootstepPlanner planner(TestOptions());
  const KinematicLimits& k = planner.options().limits;
  const FootGeometry& f = planner.options().foot;
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const TestScene s = MakeSteppingStones(seed);
    PlanResult r;
    if (planner.Plan(RequestFor(s), s.map, &r) != PlanStatus::kOk) continue;
    Footstep prev = s.stance;
    for (int i = 0; i < r.num_steps; ++i) {
      const Footstep& q = r.steps[static_cast<std::size_t>(i)];
      ASSERT_NE(q.side, prev.side) << "seed " << seed << " step " << i;
      const RelativePose rel = Relative(prev, q);
      const double sign = q.side == Side::kLeft ? 1.0 : -1.0;
      EXPECT_GE(rel.x, k.min_step_x - 1e-9);
      EXPECT_LE(rel.x, k.max_step_x + 1e-9);
      EXPECT_GE(sign * rel.y, k.min_step_width - 1e-9);
      EXPECT_LE(sign * rel.y, k.max_step_width + 1e-9);
      EXPECT_GE(sign * rel.yaw, -k.max_yaw_in - 1e-9);
      EXPECT_LE(sign * rel.yaw, k.max_yaw_out + 1e-9);
      EXPECT_LE(q.z - prev.z, k.max_step_up + 1e-9);
      EXPECT_GE(q.z - prev.z, -k.max_step_down - 1e-9);
      EXPECT_FALSE(SolesOverlap(prev, q, f.length, f.width, k.foot_clearance));
      prev = q;
      ++checked;
    }
  }
  EXPECT_GE(checked, 100);
}

// Smallest ground-truth edge distance under the sole's corners, averaged over the steps.
double MeanCornerClearance(const TestScene& s, const Footstep* steps, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = std::cos(steps[i].yaw), sn = std::sin(steps[i].yaw);
    double m = 1.0;
    for (double px : {-0.11, 0.11}) {
      for (double py : {-0.06, 0.06}) {
        m = std::min(m, static_cast<double>(
                            s.map.grid.At(steps[i].x + c * px - sn * py, steps[i].y + sn * px + c * py)
                                .edge_distance));
      }
    }
    sum += m;
  }
  return n > 0 ? sum / n : 0.0;
}

TEST(FootstepPlanner, ChosenPathSitsNearerStoneCentresThanARandomValidPath) {
  // The paper's Fig. 3b: the blue path (best safety score) against the red one (any valid
  // path of the same length from the same tree). Measured by the ground truth's edge
  // distance at the sole centres (the measure) and under the sole corners.
  for (double forward_weight : {1.0, 0.0}) {
    PlannerOptions o = TestOptions();
    o.objective.forward_weight = forward_weight;
    FootstepPlanner planner(o);
    Rng pick(99);
    double chosen_sum = 0.0, random_sum = 0.0, chosen_corner = 0.0, random_corner = 0.0;
    int maps = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
      const TestScene s = MakeSteppingStones(seed);
      PlanResult r;
      if (planner.Plan(RequestFor(s), s.map, &r) != PlanStatus::kOk) continue;
      std::vector<int> candidates;
      planner.tree().FootstepPathCandidates(&candidates);
      ASSERT_FALSE(candidates.empty());
      Footstep path[kMaxPlanSteps];
      const int n = planner.tree().ExtractPath(
          candidates[static_cast<std::size_t>(pick.Index(static_cast<int>(candidates.size())))],
          path, kMaxPlanSteps);
      chosen_sum += MeanEdgeDistance(s, r.steps.data(), r.num_steps);
      random_sum += MeanEdgeDistance(s, path, n);
      chosen_corner += MeanCornerClearance(s, r.steps.data(), r.num_steps);
      random_corner += MeanCornerClearance(s, path, n);
      ++maps;
    }
    ASSERT_GE(maps, 50);
    const double chosen = chosen_sum / maps, random = random_sum / maps;
    const double cc = chosen_corner / maps, rc = random_corner / maps;
    std::printf("forward_weight %.1f: centre edge distance chosen %.4f random %.4f m; corner "
                "clearance chosen %.4f random %.4f m\n", forward_weight, chosen, random, cc, rc);
    EXPECT_GT(chosen, random + 0.008) << "forward_weight " << forward_weight;
    EXPECT_GT(cc, rc + 0.006) << "forward_weight " << forward_weight;
  }
}

TEST(FootstepPlanner, OnANarrowBeamPlacesOneFootAheadOfTheOtherInsideIt) {
  FootstepPlanner planner(TestOptions());
  const FootGeometry& f = planner.options().foot;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const TestScene s = MakeNarrowPath(seed);
    const terrain::TerrainBox& beam = s.boxes[0];
    PlanRequest req = RequestFor(s);
    req.command_vx = std::cos(beam.yaw);
    req.command_vy = std::sin(beam.yaw);
    PlanResult r;
    ASSERT_EQ(planner.Plan(req, s.map, &r), PlanStatus::kOk) << "seed " << seed << ": " << r.Reason();
    EXPECT_EQ(r.num_steps, planner.options().max_steps);
    Footstep prev = s.stance;
    double advance_sum = 0.0;
    for (int i = 0; i < r.num_steps; ++i) {
      const Footstep& q = r.steps[static_cast<std::size_t>(i)];
      EXPECT_TRUE(SoleInsideBox(q, beam, f.length, f.width)) << "seed " << seed << " step " << i;
      // Along the beam each new foot lands in front of the stance foot (more than half a
      // sole ahead, and a whole sole on average): there is no room side by side.
      const Eigen::Vector2d a = beam.ToLocal(prev.x, prev.y), b = beam.ToLocal(q.x, q.y);
      EXPECT_GT(b.x() - a.x(), 0.5 * f.length) << "seed " << seed << " step " << i;
      EXPECT_LT(std::abs(b.y() - a.y()), beam.size.y() - f.width);
      advance_sum += b.x() - a.x();
      prev = q;
    }
    EXPECT_GT(advance_sum / r.num_steps, f.length) << "seed " << seed;
  }
}

TEST(FootstepPlanner, RefinementOnlyRaisesTheObjectiveOfTheChosenPath) {
  // Same seed, same tree, same p*: the local refinement can only improve J (and keeps
  // every step valid, which CheckPlan confirms).
  PlannerOptions off = TestOptions();
  off.refine_iterations = 0;
  FootstepPlanner with(TestOptions()), without(off);
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TestScene s = MakeSteppingStones(seed);
    PlanResult a, b;
    if (without.Plan(RequestFor(s), s.map, &b) != PlanStatus::kOk) continue;
    ASSERT_EQ(with.Plan(RequestFor(s), s.map, &a), PlanStatus::kOk);
    ASSERT_EQ(a.num_steps, b.num_steps);
    EXPECT_GE(a.objective, b.objective - 1e-12) << "seed " << seed;
    EXPECT_TRUE(with.CheckPlan(s.stance, a.steps.data(), a.num_steps, s.map).valid);
    improved += a.objective > b.objective + 1e-6;
  }
  EXPECT_GE(improved, 10);
}

TEST(FootstepPlanner, NoSolutionMapGivesAnExplicitFailure) {
  FootstepPlanner planner(TestOptions());
  TestScene s;
  s.boxes.push_back(testing::Box("island", 0.0, -0.1, 0.1, 0.3, 0.3));
  s.boxes.push_back(testing::Box("far", 1.2, 0.1, 0.1, 0.3, 0.3));
  testing::Rasterize(&s);
  s.stance.side = Side::kRight;
  s.stance.x = 0.0;
  s.stance.y = -0.1;
  s.stance.z = 0.1;
  PlanResult r;
  EXPECT_EQ(planner.Plan(RequestFor(s), s.map, &r), PlanStatus::kNoFeasiblePlan);
  EXPECT_EQ(r.num_steps, 0);
  EXPECT_NE(std::strstr(r.Reason(), "no feasible plan"), nullptr) << r.Reason();
  EXPECT_EQ(r.samples, planner.options().max_samples);

  // One reachable stone, so one step but not the two preview control needs.
  s.boxes[1] = testing::Box("one", 0.2, 0.12, 0.1, 0.3, 0.25);
  testing::Rasterize(&s);
  EXPECT_EQ(planner.Plan(RequestFor(s), s.map, &r), PlanStatus::kNoFeasiblePlan);
  EXPECT_NE(std::strstr(r.Reason(), "1 step(s), at least 2"), nullptr) << r.Reason();

  // Nothing steppable at all.
  terrain::SteppableGeometry empty = s.map;
  std::fill(empty.grid.region.begin(), empty.grid.region.end(), terrain::TerrainGrid::kNoRegion);
  empty.empty = true;
  EXPECT_EQ(planner.Plan(RequestFor(s), empty, &r), PlanStatus::kNoFeasiblePlan);
  EXPECT_NE(std::strstr(r.Reason(), "nothing steppable"), nullptr) << r.Reason();
}

TEST(FootstepPlanner, MalformedRequestsAreRejectedWithAReason) {
  FootstepPlanner planner(TestOptions());
  const TestScene s = MakeSteppingStones(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* what;
    PlanRequest request;
    terrain::SteppableGeometry map;
    const char* expect;
  };
  std::vector<Case> cases;
  auto add = [&](const char* what, const char* expect, auto edit) {
    Case c{what, RequestFor(s), s.map, expect};
    edit(c.request, c.map);
    cases.push_back(c);
  };
  add("NaN x", "request.stance pose is not finite", [&](PlanRequest& r, auto&) { r.stance.x = nan; });
  add("inf yaw", "request.stance pose is not finite",
      [&](PlanRequest& r, auto&) { r.stance.yaw = std::numeric_limits<double>::infinity(); });
  add("NaN command", "request.command is not finite", [&](PlanRequest& r, auto&) { r.command_vx = nan; });
  add("bad side", "request.stance.side = 7", [&](PlanRequest& r, auto&) { r.stance.side = static_cast<Side>(7); });
  add("max steps", "request.max_steps = 9", [&](PlanRequest& r, auto&) { r.max_steps = 9; });
  add("max steps 1", "request.max_steps = 1", [&](PlanRequest& r, auto&) { r.max_steps = 1; });
  add("off grid", "outside the map grid", [&](PlanRequest& r, auto&) { r.stance.x = -2.0; });
  add("old map", "terrain map is 0.800 s old", [&](PlanRequest& r, auto&) { r.time_s = s.map.stamp_s + 0.8; });
  add("future map", "after the request", [&](PlanRequest& r, auto&) { r.time_s = s.map.stamp_s - 1.0; });
  add("no cells", "no grid cells", [&](PlanRequest&, terrain::SteppableGeometry& m) { m.grid = {}; });
  add("torn layers", "grid is inconsistent",
      [&](PlanRequest&, terrain::SteppableGeometry& m) { m.grid.edge_distance.pop_back(); });
  for (const Case& c : cases) {
    PlanResult r;
    EXPECT_EQ(planner.Plan(c.request, c.map, &r), PlanStatus::kRejected) << c.what;
    EXPECT_EQ(r.num_steps, 0) << c.what;
    EXPECT_NE(std::strstr(r.Reason(), c.expect), nullptr) << c.what << ": " << r.Reason();
  }
  // Off the grid by less than the bound is fine (the camera looks ahead of the feet).
  PlanRequest near = RequestFor(s);
  near.stance.x = s.map.grid.origin_x - 0.2;
  PlanResult r;
  EXPECT_NE(planner.Plan(near, s.map, &r), PlanStatus::kRejected) << r.Reason();
}

TEST(FootstepPlanner, SameSeedSamePlanAndOtherSeedsDiffer) {
  FootstepPlanner a(TestOptions()), b(TestOptions());
  const TestScene s = MakeSteppingStones(5);
  PlanRequest req = RequestFor(s);
  PlanResult ra, rb, rc;
  ASSERT_EQ(a.Plan(req, s.map, &ra), PlanStatus::kOk) << ra.Reason();
  // An unrelated plan in between must not change the next one (no state carried over).
  const TestScene other = MakeSteppingStones(6);
  b.Plan(RequestFor(other), other.map, &rc);
  ASSERT_EQ(b.Plan(req, s.map, &rb), PlanStatus::kOk);
  ASSERT_EQ(ra.num_steps, rb.num_steps);
  for (int i = 0; i < ra.num_steps; ++i) {
    EXPECT_EQ(ra.steps[i].x, rb.steps[i].x);
    EXPECT_EQ(ra.steps[i].y, rb.steps[i].y);
    EXPECT_EQ(ra.steps[i].yaw, rb.steps[i].yaw);
  }
  EXPECT_EQ(ra.samples, rb.samples);
  EXPECT_FALSE(ra.time_budget_hit);
  req.seed = 12345;
  a.Plan(req, s.map, &rc);
  EXPECT_NE(rc.steps[0].x, ra.steps[0].x);
}

TEST(FootstepPlanner, TimeBudgetStopsSamplingWithAnAnytimeAnswer) {
  // A budget far below what the sample budget would take (1e6 samples are tens of ms):
  // sampling must stop on the clock, and whatever comes back is a valid answer.
  PlannerOptions o;
  o.time_budget_us = 200;
  o.max_samples = 1000000;
  o.max_nodes = 200000;
  o.stall_samples = 0;
  FootstepPlanner planner(o);
  const TestScene s = MakeSteppingStones(8);
  PlanResult r;
  const PlanStatus st = planner.Plan(RequestFor(s), s.map, &r);
  EXPECT_TRUE(r.time_budget_hit);
  EXPECT_LT(r.samples, o.max_samples);
  if (st == PlanStatus::kOk) {
    EXPECT_TRUE(planner.CheckPlan(s.stance, r.steps.data(), r.num_steps, s.map).valid);
  } else {
    EXPECT_EQ(st, PlanStatus::kNoFeasiblePlan);
  }
}

TEST(FootstepPlanner, ForwardBiasAdvancesAlongTheCommand) {
  // On an open floor the only reason to move is the command.
  FootstepPlanner planner(TestOptions());
  TestScene s;
  s.boxes.push_back(testing::Box("floor", 0.0, 0.0, 0.05, 3.0, 3.0));
  testing::Rasterize(&s, 0.02);
  s.stance.side = Side::kLeft;
  s.stance.y = 0.1;
  s.stance.z = 0.05;
  PlanRequest req = RequestFor(s);
  PlanResult r;
  ASSERT_EQ(planner.Plan(req, s.map, &r), PlanStatus::kOk);
  EXPECT_GT(r.steps[static_cast<std::size_t>(r.num_steps - 1)].x, 0.7);  // 4 x 0.25 m asked
  req.command_vx = -0.3;
  ASSERT_EQ(planner.Plan(req, s.map, &r), PlanStatus::kOk);
  EXPECT_LT(r.steps[static_cast<std::size_t>(r.num_steps - 1)].x, -0.1);  // short steps back
  req.command_vx = 0.0;
  req.command_vy = 0.3;
  ASSERT_EQ(planner.Plan(req, s.map, &r), PlanStatus::kOk);
  EXPECT_GT(r.steps[static_cast<std::size_t>(r.num_steps - 1)].y, 0.25);  // from 0.1
}

TEST(FootstepPlanner, InvalidOptionsThrowNamingTheField) {
  PlannerOptions o;
  o.max_steps = 9;
  EXPECT_THROW({
    try {
      FootstepPlanner p(o);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::strstr(e.what(), "PlannerOptions.max_steps = 9"), nullptr) << e.what();
      throw;
    }
  }, std::invalid_argument);
  o = PlannerOptions{};
  o.limits.min_step_width = 0.0;
  EXPECT_THROW(FootstepPlanner p(o), std::invalid_argument);
  o = PlannerOptions{};
  o.test_points.rbf_sigma = -1;
  EXPECT_THROW(FootstepPlanner p(o), std::invalid_argument);
  o = PlannerOptions{};
  o.forward_sampling_bias = 1.5;
  EXPECT_THROW(FootstepPlanner p(o), std::invalid_argument);
}

TEST(FootstepPlanner, PlanningAllocatesNothingAfterConstruction) {
  FootstepPlanner planner(TestOptions());
  const TestScene ok = MakeSteppingStones(4), beam = MakeNarrowPath(4);
  PlanResult r, revised;
  PlanRequest bad = RequestFor(ok);
  bad.stance.x = std::numeric_limits<double>::quiet_NaN();
  PlanRequest beam_req = RequestFor(beam);
  const std::size_t before = g_allocations;
  planner.Plan(RequestFor(ok), ok.map, &r);
  planner.Plan(beam_req, beam.map, &r);
  planner.Plan(bad, ok.map, &r);
  planner.Plan(RequestFor(ok), ok.map, &r);
  planner.CheckPlan(ok.stance, r.steps.data(), r.num_steps, beam.map);
  planner.Replan(RequestFor(ok), r.steps.data(), r.num_steps, beam.map, &revised);
  EXPECT_EQ(g_allocations - before, 0u);
  EXPECT_GT(g_allocations, 0u);  // the counter works (the scenes above allocated)
}

TEST(FootstepPlanner, RequestCanAskForMoreSteps) {
  FootstepPlanner planner(TestOptions());
  const TestScene s = MakeNarrowPath(2);
  PlanRequest req = RequestFor(s);
  req.command_vx = std::cos(s.boxes[0].yaw);
  req.command_vy = std::sin(s.boxes[0].yaw);
  req.max_steps = 6;
  PlanResult r;
  ASSERT_EQ(planner.Plan(req, s.map, &r), PlanStatus::kOk) << r.Reason();
  EXPECT_EQ(r.num_steps, 6);
}

}  // namespace
}  // namespace footfall::planning
