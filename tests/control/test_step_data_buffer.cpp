#include "footfall/control/step_data_buffer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "walk_plans.hpp"

namespace footfall::control {
namespace {

using testing::StraightWalk;

FootPose Foot(double x, double y) {
  FootPose p;
  p.position = Eigen::Vector3d(x, y, 0.0);
  return p;
}

// Most tests start the shift at once (start_delay_s = 0) to keep the times simple.
StepDataBufferOptions NoDelay() {
  StepDataBufferOptions o;
  o.start_delay_s = 0.0;
  return o;
}

class StepDataBufferTest : public ::testing::Test {
 protected:
  void SetUp() override { buffer.Reset(Foot(0, 0.1), Foot(0, -0.1), 0.0); }
  StepDataBuffer buffer{NoDelay()};
};

TEST(StepDataBuffer, StartShiftWaitsForThePreview) {
  StepDataBuffer b;  // start_delay_s = 1 s by default
  b.Reset(Foot(0, 0.1), Foot(0, -0.1), 0.0);
  const auto plan = StraightWalk(2, 0.2);
  ASSERT_TRUE(b.SetPlan(plan.data(), 2, 2.0));
  double y;
  b.FillZmpReference(2.9, 0.0, 1, nullptr, &y, nullptr);
  EXPECT_NEAR(y, 0.0, 1e-12);  // still mid-feet
  b.FillZmpReference(3.25, 0.0, 1, nullptr, &y, nullptr);
  EXPECT_NEAR(y, -0.05, 1e-12);
  EXPECT_DOUBLE_EQ(b.step_start_time(0), 3.5);
}

TEST_F(StepDataBufferTest, TimelineFollowsDurations) {
  const auto plan = StraightWalk(4, 0.2);
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 4, 1.0));
  // Start shift 0.5 s, then 0.5 s swings and 0.2 s double supports.
  EXPECT_DOUBLE_EQ(buffer.step_start_time(0), 1.5);
  EXPECT_DOUBLE_EQ(buffer.step_landing_time(0), 2.0);
  EXPECT_DOUBLE_EQ(buffer.step_start_time(1), 2.2);
  EXPECT_EQ(buffer.PhaseAt(1.2), GaitPhase::kDoubleSupport);
  EXPECT_EQ(buffer.PhaseAt(1.7), GaitPhase::kSingleSupport);
  EXPECT_EQ(buffer.stance_side(1.7), Side::kRight);
  // A duration change moves every later step.
  Footstep s = buffer.step(1);
  s.double_support_s = 0.3;
  ASSERT_TRUE(buffer.ModifyStep(1, s, 1.1));
  EXPECT_DOUBLE_EQ(buffer.step_start_time(2), 2.2 + 0.8);
}

TEST_F(StepDataBufferTest, ZmpReferenceShiftsToStanceThenFollowsSteps) {
  const auto plan = StraightWalk(3, 0.2);
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 3, 0.0));
  double x, y;
  buffer.FillZmpReference(0.0, 0.0, 1, &x, &y, nullptr);
  EXPECT_NEAR(y, 0.0, 1e-12);  // mid-feet at the start
  buffer.FillZmpReference(0.25, 0.0, 1, &x, &y, nullptr);
  EXPECT_NEAR(y, -0.05, 1e-12);  // half-way to the right (stance) foot
  buffer.FillZmpReference(0.7, 0.0, 1, &x, &y, nullptr);
  EXPECT_NEAR(y, -0.1, 1e-12);  // single support on the right foot
  EXPECT_NEAR(x, 0.0, 1e-12);
  buffer.FillZmpReference(1.2, 0.0, 1, &x, &y, nullptr);
  EXPECT_NEAR(x, 0.2, 1e-12);  // on the left foot's landing, x = 0.2
  EXPECT_NEAR(y, 0.1, 1e-12);
  // After the plan: back to mid-feet between the final footholds (x = 0.4 and 0.4).
  buffer.FillZmpReference(10.0, 0.0, 1, &x, &y, nullptr);
  EXPECT_NEAR(x, 0.4, 1e-12);
  EXPECT_NEAR(y, 0.0, 1e-12);
}

// The support height (which the CoM height follows) steps up with the footholds, smoothly
// (smoothstep: zero slope at both ends of the double support).
TEST_F(StepDataBufferTest, SupportHeightFollowsTheFootholdsSmoothly) {
  auto plan = StraightWalk(3, 0.25);
  for (auto& s : plan) s.pose.position.z() = 0.1;  // onto a 10 cm platform
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 3, 0.0));
  // Step 0 (left) lands at 1.0 s; double support 1.0-1.2 s moves onto it.
  double z[3];
  buffer.FillZmpReference(0.9, 0.0, 1, nullptr, nullptr, z);
  EXPECT_NEAR(z[0], 0.0, 1e-12);  // still on the right foot at the floor
  buffer.FillZmpReference(1.1, 0.0, 1, nullptr, nullptr, z);
  EXPECT_NEAR(z[0], 0.05, 1e-12);  // half-way
  buffer.FillZmpReference(1.0, 0.001, 3, nullptr, nullptr, z);
  EXPECT_LT(z[2] - z[0], 1e-4);  // flat start: ~ 3 (t/T)^2 h
  buffer.FillZmpReference(1.5, 0.0, 1, nullptr, nullptr, z);
  EXPECT_NEAR(z[0], 0.1, 1e-12);
}

TEST_F(StepDataBufferTest, AdvancePopsLandedStepsAndStopsAtTheEnd) {
  const auto plan = StraightWalk(2, 0.2);
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 2, 0.0));
  EXPECT_FALSE(buffer.Advance(0.9).landed);
  const BufferEvent ev = buffer.Advance(1.0);
  EXPECT_TRUE(ev.landed);
  EXPECT_EQ(ev.side, Side::kLeft);
  EXPECT_EQ(buffer.size(), 1);
  EXPECT_NEAR(buffer.foot(Side::kLeft).position.x(), 0.2, 1e-12);
  buffer.Advance(1.7);
  EXPECT_TRUE(buffer.empty());
  EXPECT_EQ(buffer.completed_steps(), 2);
  EXPECT_EQ(buffer.PhaseAt(1.8), GaitPhase::kDoubleSupport);  // ZMP going back to mid-feet
  EXPECT_EQ(buffer.PhaseAt(2.3), GaitPhase::kStanding);
}

TEST_F(StepDataBufferTest, LandingChangeMidSwingWithinBoundsAccepted) {
  const auto plan = StraightWalk(4, 0.2);
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 4, 0.0));
  ASSERT_TRUE(buffer.swinging(0.7));
  Footstep s = buffer.step(0);
  s.pose.position.x() += 0.08;
  s.single_support_s = 1.5;  // the swinging step keeps its timing
  const ChangeResult r = buffer.ModifyStep(0, s, 0.7);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_NEAR(buffer.step(0).pose.position.x(), 0.28, 1e-12);
  EXPECT_DOUBLE_EQ(buffer.step(0).single_support_s, 0.5);
}

TEST_F(StepDataBufferTest, LandingChangeTooFarRefusedWithReason) {
  StepDataBufferOptions o = NoDelay();
  o.max_step_reach_m = 1.5;  // so only the mid-swing bound can refuse
  StepDataBuffer b(o);
  b.Reset(Foot(0, 0.1), Foot(0, -0.1), 0.0);
  const auto plan = StraightWalk(4, 0.2);
  ASSERT_TRUE(b.SetPlan(plan.data(), 4, 0.0));
  Footstep s = b.step(0);
  s.pose.position.x() += 0.6;
  const ChangeResult r = b.ModifyStep(0, s, 0.7);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("max_landing_change_m"), std::string::npos) << r.reason;
  EXPECT_NEAR(b.step(0).pose.position.x(), 0.2, 1e-12);  // unchanged
}

TEST_F(StepDataBufferTest, LandingChangeTooLateRefused) {
  const auto plan = StraightWalk(4, 0.2);
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 4, 0.0));
  Footstep s = buffer.step(0);
  s.pose.position.x() += 0.05;
  const ChangeResult r = buffer.ModifyStep(0, s, 0.9);  // 0.1 s of swing left
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("min_swing_time_left_s"), std::string::npos) << r.reason;
  // Re-sending the same landing late is not a change, and is accepted.
  EXPECT_TRUE(buffer.ModifyStep(0, buffer.step(0), 0.9));
}

TEST_F(StepDataBufferTest, PlanMustAlternateAndStayInReach) {
  auto plan = StraightWalk(3, 0.2);
  plan[1].side = Side::kLeft;
  ChangeResult r = buffer.SetPlan(plan.data(), 3, 0.0);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("alternate"), std::string::npos) << r.reason;
  plan = StraightWalk(3, 0.2);
  plan[1].pose.position.x() = 1.5;
  r = buffer.SetPlan(plan.data(), 3, 0.0);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("max_step_reach_m"), std::string::npos) << r.reason;
  plan = StraightWalk(3, 0.2);
  plan[0].pose.position.y() = -0.15;  // the left foot crossing over the right
  r = buffer.SetPlan(plan.data(), 3, 0.0);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("min_step_width_m"), std::string::npos) << r.reason;
  plan = StraightWalk(3, 0.2);
  plan[2].single_support_s = 0.05;
  r = buffer.SetPlan(plan.data(), 3, 0.0);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("single_support_s"), std::string::npos) << r.reason;
  EXPECT_TRUE(buffer.empty());
}

TEST_F(StepDataBufferTest, SwingingStepCannotChangeFootOrBeDropped) {
  const auto plan = StraightWalk(4, 0.2);
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 4, 0.0));
  auto other = StraightWalk(3, 0.2, 0.0, Side::kRight);
  ChangeResult r = buffer.SetPlan(other.data(), 3, 0.7);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("swinging"), std::string::npos) << r.reason;
  r = buffer.SetPlan(nullptr, 0, 0.7);
  EXPECT_FALSE(r);
  buffer.Truncate(0, 0.7);  // a stop keeps the swinging step
  EXPECT_EQ(buffer.size(), 1);
}

TEST_F(StepDataBufferTest, NextSwingMustBeTheOtherFoot) {
  const auto plan = StraightWalk(2, 0.2);
  ASSERT_TRUE(buffer.SetPlan(plan.data(), 2, 0.0));
  buffer.Advance(1.0);  // the left foot landed
  Footstep s = buffer.step(0);
  s.side = Side::kLeft;
  s.pose.position.y() = 0.1;
  const ChangeResult r = buffer.SetPlan(&s, 1, 1.05);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("just landed"), std::string::npos) << r.reason;
}

TEST(StepDataBufferOptions, ValidateNamesTheField) {
  StepDataBufferOptions o;
  o.max_single_support_s = 0.1;
  EXPECT_NE(o.Validate().find("max_single_support_s"), std::string::npos);
  EXPECT_THROW(StepDataBuffer b(o), std::invalid_argument);
}

}  // namespace
}  // namespace footfall::control
