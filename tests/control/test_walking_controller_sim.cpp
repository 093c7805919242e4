// The walking controller on the MuJoCo biped (footfall_sim, docs/robot_model.md), flat
// ground: the standing, walking, stopping and mid-swing change scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim_loop.hpp"
#include "walk_plans.hpp"

namespace footfall::control {
namespace {

using testing::SimLoop;
using testing::StraightWalk;

const std::string kFlat = std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/scenarios/flat.yaml";

TEST(WalkingControllerSim, Stands30Seconds) {
  SimLoop loop(kFlat);
  loop.RunUntil(30.0);
  EXPECT_FALSE(loop.fallen()) << loop.controller().state_reason();
  EXPECT_EQ(loop.controller().state(), WalkingState::kStanding);
  EXPECT_EQ(loop.robot().physics_warning(), nullptr);
  const auto& truth = loop.robot().truth();
  EXPECT_NEAR(truth.com.x(), 0.0, 0.01);
  EXPECT_NEAR(truth.com.y(), 0.0, 0.01);
  EXPECT_NEAR(truth.com.z(), 0.70, 0.01);
  EXPECT_LT(loop.controller().signals().tilt.norm(), 0.02);
  EXPECT_EQ(loop.bad_ticks(), 0);
}

TEST(WalkingControllerSim, Walks3mOnFlatGroundAt0p3mps) {
  SimLoop loop(kFlat);
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(16, 0.21);  // 0.21 m per 0.7 s step = 0.3 m/s
  ASSERT_TRUE(loop.controller().SetPlan(plan, loop.t()));
  double zmp_x2 = 0.0, zmp_y2 = 0.0;
  int n = 0;
  loop.RunUntil(16.0, [&](double) {
    const ControllerSignals& s = loop.controller().signals();
    if (s.state == WalkingState::kWalking && s.completed_steps >= 1) {
      zmp_x2 += std::pow(s.zmp.x() - s.zmp_ref.x(), 2);
      zmp_y2 += std::pow(s.zmp.y() - s.zmp_ref.y(), 2);
      ++n;
    }
  });
  ASSERT_FALSE(loop.fallen()) << loop.controller().state_reason() << " at t = " << loop.t();
  EXPECT_EQ(loop.controller().buffer().completed_steps(), 16);
  EXPECT_EQ(loop.controller().state(), WalkingState::kStanding);
  EXPECT_GT(loop.pelvis_x(), 3.0);
  EXPECT_EQ(loop.robot().physics_warning(), nullptr);
  EXPECT_EQ(loop.bad_ticks(), 0);
  // Both feet end where the plan put them (the world frames agree at the start).
  EXPECT_NEAR(loop.robot().truth().left_sole.translation().x(), 15 * 0.21, 0.03);
  EXPECT_NEAR(loop.robot().truth().right_sole.translation().x(), 15 * 0.21, 0.03);
  const double rms_x = std::sqrt(zmp_x2 / n), rms_y = std::sqrt(zmp_y2 / n);
  std::printf("ZMP tracking RMS while walking: x %.1f mm, y %.1f mm\n", 1e3 * rms_x, 1e3 * rms_y);
  EXPECT_LT(rms_x, 0.06);
  EXPECT_LT(rms_y, 0.04);
}

TEST(WalkingControllerSim, StopsOnRequestInDoubleSupport) {
  SimLoop loop(kFlat);
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(16, 0.21);
  ASSERT_TRUE(loop.controller().SetPlan(plan, loop.t()));
  bool asked = false;
  loop.RunUntil(9.0, [&](double t) {
    const ControllerSignals& s = loop.controller().signals();
    if (!asked && s.completed_steps == 4 && s.swinging) {
      loop.controller().RequestStop(t);
      asked = true;
    }
  });
  ASSERT_FALSE(loop.fallen()) << loop.controller().state_reason();
  EXPECT_TRUE(asked);
  EXPECT_EQ(loop.controller().state(), WalkingState::kStanding);
  EXPECT_EQ(loop.controller().buffer().completed_steps(), 5);  // finished the swinging step
  const auto& truth = loop.robot().truth();
  EXPECT_LT(truth.pelvis_velocity.norm(), 0.05);  // at rest
  // The CoM is between the feet.
  const double mid_x = 0.5 * (truth.left_sole.translation().x() + truth.right_sole.translation().x());
  EXPECT_NEAR(truth.com.x(), mid_x, 0.03);
}

// A landing moved mid-swing (8 cm forward, then 8 cm outward on a later step) and the walk
// goes on; the foot lands on the new target.
TEST(WalkingControllerSim, WalksOnWithLandingChangedMidSwing) {
  SimLoop loop(kFlat);
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(12, 0.21);
  ASSERT_TRUE(loop.controller().SetPlan(plan, loop.t()));
  int changes = 0;
  Eigen::Vector3d target1 = Eigen::Vector3d::Zero();
  double landed1_x = 0.0;
  loop.RunUntil(13.0, [&](double t) {
    const ControllerSignals& s = loop.controller().signals();
    const StepDataBuffer& b = loop.controller().buffer();
    const bool at40 = s.swinging && t - b.step_start_time(0) >= 0.4 * b.step(0).single_support_s;
    if (changes == 0 && s.completed_steps == 3 && at40) {
      Footstep step = b.step(0);
      step.pose.position.x() += 0.08;
      target1 = step.pose.position;
      const ChangeResult r = loop.controller().ModifyStep(0, step, t);
      EXPECT_TRUE(r) << r.reason;
      ++changes;
    } else if (changes == 1 && s.completed_steps == 4 && landed1_x == 0.0) {
      landed1_x = b.step(0).side == Side::kLeft ? loop.robot().truth().right_sole.translation().x()
                                                 : loop.robot().truth().left_sole.translation().x();
    } else if (changes == 1 && s.completed_steps == 6 && at40) {
      Footstep step = b.step(0);
      step.pose.position.y() += step.side == Side::kLeft ? 0.08 : -0.08;
      const ChangeResult r = loop.controller().ModifyStep(0, step, t);
      EXPECT_TRUE(r) << r.reason;
      ++changes;
    }
  });
  ASSERT_FALSE(loop.fallen()) << loop.controller().state_reason() << " at t = " << loop.t();
  EXPECT_EQ(changes, 2);
  EXPECT_EQ(loop.controller().buffer().completed_steps(), 12);
  EXPECT_NEAR(landed1_x, target1.x(), 0.03);  // landed on the moved target
  EXPECT_EQ(loop.controller().state(), WalkingState::kStanding);
  EXPECT_EQ(loop.robot().physics_warning(), nullptr);
}

TEST(WalkingControllerSim, OutOfBoundsChangeRefusedWhileWalking) {
  SimLoop loop(kFlat);
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(10, 0.21);
  ASSERT_TRUE(loop.controller().SetPlan(plan, loop.t()));
  std::string too_far, too_late;
  loop.RunUntil(11.0, [&](double t) {
    const ControllerSignals& s = loop.controller().signals();
    const StepDataBuffer& b = loop.controller().buffer();
    if (too_far.empty() && s.completed_steps == 2 && s.swinging) {
      Footstep step = b.step(0);
      step.pose.position.x() += 0.55;  // beyond the 0.5 m bound
      const ChangeResult r = loop.controller().ModifyStep(0, step, t);
      EXPECT_FALSE(r);
      too_far = r.reason;
    }
    if (too_late.empty() && s.completed_steps == 4 && s.swinging && b.step_landing_time(0) - t < 0.1) {
      Footstep step = b.step(0);
      step.pose.position.x() += 0.05;  // fine in size, but 0.1 s before touchdown
      const ChangeResult r = loop.controller().ModifyStep(0, step, t);
      EXPECT_FALSE(r);
      too_late = r.reason;
    }
  });
  ASSERT_FALSE(loop.fallen()) << loop.controller().state_reason();
  EXPECT_NE(too_far.find("max_landing_change_m"), std::string::npos) << too_far;
  EXPECT_NE(too_late.find("min_swing_time_left_s"), std::string::npos) << too_late;
  EXPECT_EQ(loop.controller().plans_rejected(), 2u);
  EXPECT_EQ(loop.controller().buffer().completed_steps(), 10);  // kept walking the old plan
  EXPECT_NEAR(loop.robot().truth().left_sole.translation().x(), 9 * 0.21, 0.03);
}

// The DESIGN.md footstep protocol end to end with a stand-in planner: requests once per
// single support, answers relative to the request's stance foot.
TEST(WalkingControllerSim, WalksOnStanceRelativePlansAnsweringRequests) {
  WalkingControllerOptions o = SimLoop::Options();
  o.planner_timeout_s = 1.0;
  SimLoop loop(kFlat, o);
  loop.controller().SetWalkCommand(Eigen::Vector3d(0.3, 0.0, 0.0));
  int requests = 0;
  loop.RunUntil(12.0, [&](double t) {
    WalkingController& c = loop.controller();
    if (!c.FootstepRequestNeeded(t)) return;
    const FootstepRequestInfo req = c.MakeFootstepRequest(t);
    ++requests;
    if (c.buffer().completed_steps() >= 12) return;  // goal reached: stop answering
    Footstep steps[3];
    Side side = req.swinging ? req.swing_target.side : Other(req.stance.side);
    const double out = req.stance.side == Side::kLeft ? -0.2 : 0.2;
    for (int i = 0; i < 3; ++i) {
      steps[i].side = side;
      steps[i].pose.position = Eigen::Vector3d(0.21 * (i + 1), i % 2 == 0 ? out : 0.0, 0.0);
      side = Other(side);
    }
    const ChangeResult r = c.SetPlanFromRequest(req.seq, steps, 3, t);
    EXPECT_TRUE(r) << r.reason;
  });
  ASSERT_FALSE(loop.fallen()) << loop.controller().state_reason();
  EXPECT_GE(loop.controller().buffer().completed_steps(), 12);
  EXPECT_GT(loop.pelvis_x(), 2.3);
  EXPECT_GE(requests, 12);
  // Unanswered requests past the timeout brought it to a stop in double support.
  EXPECT_EQ(loop.controller().state(), WalkingState::kStanding);
}

// One step per stone, stone centres and yaws straight from the scenario (a stand-in for the
// planner), then two steps onto the goal platform.
std::vector<Footstep> StonePlan(const sim::Scenario& sc, int stones, double ss, double ds) {
  const double z0 = sc.StartSupportZ();
  std::vector<Footstep> plan;
  Side side = Side::kLeft;
  auto add = [&](const Eigen::Vector3d& p, double yaw) {
    Footstep f;
    f.side = side;
    f.pose.position = p;
    f.pose.yaw = yaw;
    f.single_support_s = ss;
    f.double_support_s = ds;
    plan.push_back(f);
    side = Other(side);
  };
  for (int i = 1; i <= stones; ++i) {
    const sim::TerrainBoxSpec& b = sc.terrain[sc.FindBox("s" + std::to_string(i))];
    add(Eigen::Vector3d(b.center.x(), b.center.y(), b.TopZ() - z0), b.yaw);
  }
  const sim::TerrainBoxSpec& g = sc.terrain[sc.FindBox("goal")];
  for (int i = 0; i < 2; ++i)
    add(Eigen::Vector3d(g.center.x() - 0.15, side == Side::kLeft ? 0.1 : -0.1, g.TopZ() - z0), 0.0);
  return plan;
}

TEST(WalkingControllerSim, CrossesSteppingStonesOnAGivenPlan) {
  SimLoop loop(std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/scenarios/stepping_stones.yaml");
  loop.RunUntil(1.0);
  const auto plan = StonePlan(loop.robot().scenario(), 11, 0.6, 0.25);
  const ChangeResult r = loop.controller().SetPlan(plan, loop.t());
  ASSERT_TRUE(r) << r.reason;
  loop.RunUntil(1.0 + 2.5 + 13 * 0.85 + 1.5);
  ASSERT_FALSE(loop.fallen()) << loop.controller().state_reason() << " at t = " << loop.t();
  EXPECT_FALSE(loop.misstep()) << loop.misstep_what();
  EXPECT_EQ(loop.controller().buffer().completed_steps(), 13);
  EXPECT_GT(loop.pelvis_x(), 3.3);
  EXPECT_EQ(loop.robot().physics_warning(), nullptr);
}

// The paper's second experiment: s4 is pulled 8 cm forward early in the swing onto it; a
// stand-in planner that sees the stone (the simulator's box pose) moves the landing, and the
// controller retargets the swing.
TEST(WalkingControllerSim, RetargetsOntoAStoneMovedDuringTheSwing) {
  SimLoop loop(std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/scenarios/moving_stone.yaml");
  const sim::Scenario& sc = loop.robot().scenario();
  const int s4 = sc.FindBox("s4") + 1;  // boxes()[0] is the floor
  loop.RunUntil(1.0);
  const auto plan = StonePlan(sc, 10, 0.6, 0.25);
  ASSERT_TRUE(loop.controller().SetPlan(plan, loop.t()));
  const Eigen::Vector3d s4_start = loop.robot().boxes()[s4].pose.translation();
  bool retargeted = false;
  double landed_x = 0.0;
  loop.RunUntil(1.0 + 2.5 + 12 * 0.85 + 1.5, [&](double t) {
    WalkingController& c = loop.controller();
    const Eigen::Vector3d moved = loop.robot().boxes()[s4].pose.translation() - s4_start;
    if (!retargeted && moved.norm() > 0.079 && c.buffer().completed_steps() == 3 && c.buffer().swinging(t)) {
      Footstep step = c.buffer().step(0);
      step.pose.position.head<2>() += moved.head<2>();
      const ChangeResult r = c.ModifyStep(0, step, t);
      EXPECT_TRUE(r) << r.reason;
      retargeted = true;
    }
    if (landed_x == 0.0 && c.buffer().completed_steps() == 4)
      landed_x = loop.robot().truth().right_sole.translation().x();
  });
  EXPECT_EQ(loop.robot().events_fired(), 1);
  EXPECT_TRUE(retargeted);
  ASSERT_FALSE(loop.fallen()) << loop.controller().state_reason() << " at t = " << loop.t();
  EXPECT_FALSE(loop.misstep()) << loop.misstep_what();
  EXPECT_NEAR(landed_x, s4_start.x() + 0.08, 0.03);  // on the stone where it went
  EXPECT_EQ(loop.controller().buffer().completed_steps(), 12);
}

}  // namespace
}  // namespace footfall::control
