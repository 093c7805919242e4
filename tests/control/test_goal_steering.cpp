#include "footfall/control/goal_steering.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace footfall::control {
namespace {

GoalSteeringOptions Options() {
  GoalSteeringOptions o;  // the numbers below are worked for these
  o.max_heading_error_rad = 0.4;
  o.min_turn_radius_m = 1.0;
  o.resume_margin = 1.3;
  return o;
}

Eigen::Vector2d At(double angle, double d) { return d * Eigen::Vector2d(std::cos(angle), std::sin(angle)); }

TEST(GoalSteering, AGoalAheadIsWalkedStraightAt) {
  const SteeringCommand c = SteerTowardGoal(0.3, At(0.3, 3.0), Options());
  EXPECT_EQ(c.mode, SteeringMode::kArc);
  EXPECT_NEAR(c.heading, 0.3, 1e-12);
  EXPECT_NEAR(c.bearing_error, 0.0, 1e-12);
}

TEST(GoalSteering, AFarGoalToTheSideIsTurnedOntoAtMostTheHeadingError) {
  // 3 m to the left: the arc tangent to the heading through it has radius 1.5 m >= 1 m.
  const SteeringCommand left = SteerTowardGoal(0.0, Eigen::Vector2d(0.0, 3.0), Options());
  EXPECT_EQ(left.mode, SteeringMode::kArc);
  EXPECT_NEAR(left.heading, 0.4, 1e-12);
  EXPECT_NEAR(left.bearing_error, 0.5 * M_PI, 1e-12);
  EXPECT_NEAR(SteerTowardGoal(0.0, Eigen::Vector2d(0.0, -3.0), Options()).heading, -0.4, 1e-12);
}

TEST(GoalSteering, AGoalInsideTheTurningCircleIsNotTurnedToward) {
  // The orbit seen on turn_flat: the goal 1.1 m to the left of a robot circling it. The arc
  // would need radius 0.55 m, tighter than 1 m: turning harder only circles it again.
  const SteeringCommand left = SteerTowardGoal(1.0, At(1.0 + M_PI / 2, 1.1), Options());
  EXPECT_EQ(left.mode, SteeringMode::kWalkOn);
  EXPECT_NEAR(left.heading, 1.0, 1e-12);
  EXPECT_EQ(SteerTowardGoal(1.0, At(1.0 - M_PI / 2, 1.1), Options()).mode, SteeringMode::kWalkOn);
}

TEST(GoalSteering, TheSwitchIsWhereTheArcReachesTheMinimumRadius) {
  // Bearing 0.6 rad: an arc of radius d / (2 sin 0.6); 1 m at d = 2 sin 0.6 = 1.129 m.
  const double e = 0.6, d_edge = 2.0 * std::sin(e);
  EXPECT_EQ(SteerTowardGoal(0.0, At(e, d_edge + 0.01), Options()).mode, SteeringMode::kArc);
  EXPECT_EQ(SteerTowardGoal(0.0, At(e, d_edge - 0.01), Options()).mode, SteeringMode::kWalkOn);
  // Within the heading error the command points at the goal, however near: no switch.
  EXPECT_EQ(SteerTowardGoal(0.0, At(0.3, 0.2), Options()).mode, SteeringMode::kArc);
}

TEST(GoalSteering, WalkingOnEndsOnlyWhereAWiderArcReachesTheGoal) {
  // After walking on, the turn starts again at radius 1.3 m: d = 2 * 1.3 * sin 0.6 = 1.468 m.
  const double e = 0.6, d_resume = 2.0 * 1.3 * std::sin(e);
  EXPECT_EQ(SteerTowardGoal(0.0, At(e, 1.2), Options(), SteeringMode::kArc).mode, SteeringMode::kArc);
  EXPECT_EQ(SteerTowardGoal(0.0, At(e, 1.2), Options(), SteeringMode::kWalkOn).mode, SteeringMode::kWalkOn);
  EXPECT_EQ(SteerTowardGoal(0.0, At(e, d_resume - 0.01), Options(), SteeringMode::kWalkOn).mode, SteeringMode::kWalkOn);
  const SteeringCommand resumed = SteerTowardGoal(0.0, At(e, d_resume + 0.01), Options(), SteeringMode::kWalkOn);
  EXPECT_EQ(resumed.mode, SteeringMode::kArc);
  EXPECT_NEAR(resumed.heading, 0.4, 1e-12);
}

TEST(GoalSteering, AGoalBehindIsTurnedRoundToUnlessInsideATurningCircle) {
  // Behind and a little left, 1.02 m: outside both circles (2 * 1 m * sin e = 0.39 m), so
  // a U-turn to the left reaches it.
  const SteeringCommand u_turn = SteerTowardGoal(0.0, Eigen::Vector2d(-1.0, 0.2), Options());
  EXPECT_EQ(u_turn.mode, SteeringMode::kArc);
  EXPECT_NEAR(u_turn.heading, 0.4, 1e-12);
  // Behind on the left, 0.94 m: inside the left circle (2 sin e = 1.70 m).
  EXPECT_EQ(SteerTowardGoal(0.0, Eigen::Vector2d(-0.5, 0.8), Options()).mode, SteeringMode::kWalkOn);
}

TEST(GoalSteering, TheBearingIsWrappedAcrossPi) {
  // Heading 3.0 rad, goal at world angle -3.0 rad: 0.283 rad to the left, not 6 rad right.
  const SteeringCommand c = SteerTowardGoal(3.0, At(-3.0, 5.0), Options());
  EXPECT_NEAR(c.bearing_error, 2 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(c.heading, 3.0 + (2 * M_PI - 6.0), 1e-12);
}

}  // namespace
}  // namespace footfall::control
