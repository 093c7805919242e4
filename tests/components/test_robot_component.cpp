// robot adapter: a JointCommand is applied only when it answers a recent RobotState, names
// a known mode and is finite; everything else is counted and the previous command stays.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "component_harness.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "robot_component.hpp"

namespace footfall::components_test {
namespace {

namespace mc = footfall::msg_conversion;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class RobotComponentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = dynamic_cast<sim::RobotComponent*>(&g_.Add("footfall::sim::RobotComponent", "robot"));
    ASSERT_NE(robot_, nullptr);
    log_ = std::make_unique<LogCapture>(robot_->logger());
    command_pub_ = &g_.Pub<footfall::msg::JointCommand>("/robot/command", QosProfile::BestEffort(1));
    states_ = &g_.Capture<footfall::msg::RobotState>("/robot/state", QosProfile::BestEffort(64));
    clock_ = &g_.Capture<rosgraph_msgs::msg::Clock>("/clock", QosProfile::BestEffort(64));
    g_.Start();
    for (int i = 0; i < 20; ++i) {
      robot_->StepOnce();
      g_.Spin();
    }
    ASSERT_FALSE(states_->empty());
  }

  // Holds the current joint positions: a command the robot may apply.
  footfall::msg::JointCommand Good() const {
    const auto& s = states_->back();
    footfall::msg::JointCommand c;
    c.header().stamp(s.header().stamp());
    c.tick(s.tick());
    c.mode(1);
    for (std::size_t i = 0; i < c.position().size(); ++i) {
      c.position()[i] = s.joint_position()[i];
      c.velocity()[i] = 0.0;
      c.torque()[i] = 0.0;
    }
    return c;
  }

  void Send(const footfall::msg::JointCommand& c) {
    g_.Publish(*command_pub_, c);
    g_.Spin();
  }

  struct Counts {
    std::uint64_t rejected, stale, applied;
  };
  Counts Now() const { return {robot_->commands_rejected(), robot_->commands_stale(), robot_->commands_applied()}; }

  Graph g_;
  sim::RobotComponent* robot_ = nullptr;
  std::unique_ptr<LogCapture> log_;
  runtime::Publisher<footfall::msg::JointCommand>* command_pub_ = nullptr;
  Inbox<footfall::msg::RobotState>* states_ = nullptr;
  Inbox<rosgraph_msgs::msg::Clock>* clock_ = nullptr;
};

TEST_F(RobotComponentTest, StepsTheSimulatedClockAndPublishesState) {
  EXPECT_EQ(robot_->robot().tick(), 20u);
  EXPECT_EQ(states_->back().tick(), 20u);
  EXPECT_NEAR(g_.ctx().clock().Now().seconds(), robot_->robot().time(), 1e-9);
  EXPECT_NEAR(g_.ctx().clock().Now().seconds(), 0.040, 1e-9);
  ASSERT_FALSE(clock_->empty());
  EXPECT_NEAR(mc::FromTimeMsg(clock_->back().clock()), 0.040, 1e-9);
}

TEST_F(RobotComponentTest, GoodCommandIsApplied) {
  Send(Good());
  EXPECT_EQ(robot_->commands_applied(), 1u);
  EXPECT_EQ(robot_->commands_rejected(), 0u);
  EXPECT_EQ(robot_->commands_stale(), 0u);
  auto damp = Good();
  damp.mode(2);
  Send(damp);
  auto hold = Good();
  hold.mode(0);
  Send(hold);
  EXPECT_EQ(robot_->commands_applied(), 3u);
}

TEST_F(RobotComponentTest, NonFiniteCommandIsRejected) {
  const Counts before = Now();
  for (int field = 0; field < 3; ++field) {
    auto c = Good();
    if (field == 0) c.position()[4] = kNaN;
    if (field == 1) c.velocity()[0] = std::numeric_limits<double>::infinity();
    if (field == 2) c.torque()[11] = kNaN;
    Send(c);
  }
  // NaN is garbage whatever the mode: a hold or damp command with NaN is not applied either.
  auto hold = Good();
  hold.mode(0);
  hold.position()[2] = kNaN;
  Send(hold);
  EXPECT_EQ(robot_->commands_rejected(), before.rejected + 4);
  EXPECT_EQ(robot_->commands_applied(), before.applied);
  EXPECT_TRUE(log_->Contains("non-finite JointCommand refused")) << log_->All();
}

TEST_F(RobotComponentTest, StaleCommandIsNotApplied) {
  const Counts before = Now();
  auto c = Good();
  c.tick(robot_->robot().tick() - 6);  // max_command_age_ticks is 5
  Send(c);
  EXPECT_EQ(robot_->commands_stale(), before.stale + 1);
  EXPECT_EQ(robot_->commands_applied(), before.applied);
  EXPECT_TRUE(log_->Contains("stale JointCommand")) << log_->All();
  auto fresh = Good();
  fresh.tick(robot_->robot().tick() - 5);  // still recent enough
  Send(fresh);
  EXPECT_EQ(robot_->commands_applied(), before.applied + 1);
}

// A command for a tick the robot has not reached answers no state it published (another
// run's controller, a corrupt tick, a tick that wraps the age arithmetic).
TEST_F(RobotComponentTest, CommandForAFutureTickIsNotApplied) {
  const Counts before = Now();
  for (std::uint64_t tick : {robot_->robot().tick() + 1, robot_->robot().tick() + 1000,
                             std::numeric_limits<std::uint64_t>::max(), std::numeric_limits<std::uint64_t>::max() - 3}) {
    auto c = Good();
    c.tick(tick);
    Send(c);
  }
  EXPECT_EQ(robot_->commands_applied(), before.applied);
  EXPECT_EQ(robot_->commands_rejected() + robot_->commands_stale(), before.rejected + before.stale + 4);
}

TEST_F(RobotComponentTest, UnknownModeIsRefused) {
  const Counts before = Now();
  for (std::uint8_t mode : {3, 4, 255}) {
    auto c = Good();
    c.mode(mode);
    Send(c);
  }
  EXPECT_EQ(robot_->commands_rejected(), before.rejected + 3);
  EXPECT_EQ(robot_->commands_applied(), before.applied);
  EXPECT_TRUE(log_->Contains("mode 3 is not 0, 1 or 2")) << log_->All();
}

TEST_F(RobotComponentTest, RefusedCommandLeavesThePreviousOneInForce) {
  // Hold the standing pose, then send garbage every period: the robot keeps holding and
  // does not fall (the pelvis stays up), because no garbage is ever applied.
  auto c = Good();
  Send(c);
  const double z0 = robot_->robot().truth().pelvis.translation().z();
  for (int i = 0; i < 100; ++i) {
    robot_->StepOnce();
    g_.Spin();
    auto bad = Good();
    bad.position()[i % 12] = kNaN;
    Send(bad);
  }
  EXPECT_EQ(robot_->commands_rejected(), 100u);
  EXPECT_EQ(robot_->commands_applied(), 1u);
  EXPECT_NEAR(robot_->robot().truth().pelvis.translation().z(), z0, 0.05);
}

TEST_F(RobotComponentTest, LockStepRobotNeedsTheSimulatedClock) {
  runtime::ContextOptions o = LockStepOptions();
  o.clock = runtime::ClockType::kWall;
  runtime::Context wall(o);
  runtime::ComponentOptions co;
  co.context = &wall;
  co.name = "robot";
  EXPECT_THROW(runtime::ComponentRegistry::Instance().Create("footfall::sim::RobotComponent", co), std::invalid_argument);
}

}  // namespace
}  // namespace footfall::components_test
