// walking_controller adapter, on the simulated robot (flat floor, lock step): a plan it
// cannot use is refused and said so, the controller keeps standing and keeps commanding
// positions; a RobotState with NaN is answered with JointCommand mode 0 (hold), finite.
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

bool AllFinite(const footfall::msg::JointCommand& c) {
  for (std::size_t i = 0; i < c.position().size(); ++i)
    if (!std::isfinite(c.position()[i]) || !std::isfinite(c.velocity()[i]) || !std::isfinite(c.torque()[i])) return false;
  return true;
}

footfall::msg::Footstep Step(std::uint8_t side, double x, double y) {
  footfall::msg::Footstep s;
  s.side(side);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  s.pose(mc::ToPoseMsg(T));
  s.single_support_s(0.5);
  s.double_support_s(0.2);
  s.swing_height(0.05);
  s.region_id(-1);
  return s;
}

class WalkingControllerComponentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = dynamic_cast<sim::RobotComponent*>(&g_.Add("footfall::sim::RobotComponent", "robot"));
    ASSERT_NE(robot_, nullptr);
    // Asks for steps from 0.3 s on (walk_speed), so plans can answer a real request.
    controller_ = &g_.Add("footfall::control::WalkingControllerComponent", "walking_controller",
                          {{"walk_speed", 0.3}, {"start_after_s", 0.3}, {"planner_timeout_s", 0.0}});
    log_ = std::make_unique<LogCapture>(controller_->logger());
    plan_pub_ = &g_.Pub<footfall::msg::FootstepPlan>("/planning/footsteps", QosProfile::Reliable(4));
    state_pub_ = &g_.Pub<footfall::msg::RobotState>("/robot/state", QosProfile::BestEffort(1));
    commands_ = &g_.Capture<footfall::msg::JointCommand>("/robot/command", QosProfile::BestEffort(64));
    states_ = &g_.Capture<footfall::msg::RobotState>("/robot/state", QosProfile::BestEffort(64));
    status_ = &g_.Capture<footfall::msg::ControllerStatus>("/controller/status", QosProfile::Reliable(64));
    requests_ = &g_.Capture<footfall::msg::FootstepRequest>("/planning/request", QosProfile::Reliable(64));
    g_.Start();
  }

  // `n` control periods of lock step; every command is checked: finite, answering the tick.
  void Run(int n) {
    for (int i = 0; i < n; ++i) {
      robot_->StepOnce();
      g_.Spin();
      ASSERT_FALSE(commands_->empty());
      const auto& c = commands_->back();
      EXPECT_TRUE(AllFinite(c)) << "tick " << c.tick();
      EXPECT_EQ(c.tick(), robot_->robot().tick());
      modes_.push_back(c.mode());
      commands_->clear();
    }
  }

  const footfall::msg::FootstepRequest& WaitForRequest() {
    for (int i = 0; i < 500 && requests_->empty(); ++i) Run(1);
    EXPECT_FALSE(requests_->empty()) << "the controller never asked for steps";
    return requests_->back();
  }

  footfall::msg::FootstepPlan PlanFor(const footfall::msg::FootstepRequest& r) {
    footfall::msg::FootstepPlan p;
    p.header().stamp(r.header().stamp());
    p.header().frame_id("stance_foot");
    p.request_seq(r.seq());
    p.map_stamp(r.header().stamp());
    p.status(0);
    const std::uint8_t swing = r.stance().side() == 0 ? 1 : 0;
    const double w = swing == 0 ? 0.2 : -0.2;  // the swing foot lands beside the stance foot
    p.steps().push_back(Step(swing, 0.05, w));
    p.steps().push_back(Step(r.stance().side(), 0.10, 0.0));
    return p;
  }

  void SendPlan(const footfall::msg::FootstepPlan& p) {
    g_.Publish(*plan_pub_, p);
    g_.Spin();
    Run(10);  // the mailbox is read by the next ticks
  }

  void ExpectStillStanding() {
    ASSERT_FALSE(status_->empty());
    EXPECT_EQ(status_->back().state_name(), "standing");
    EXPECT_EQ(status_->back().plans_accepted(), 0u);
    for (std::size_t i = 0; i < modes_.size(); ++i) ASSERT_EQ(modes_[i], 1) << "command " << i << " changed mode";
  }

  Graph g_;
  sim::RobotComponent* robot_ = nullptr;
  runtime::Component* controller_ = nullptr;
  std::unique_ptr<LogCapture> log_;
  runtime::Publisher<footfall::msg::FootstepPlan>* plan_pub_ = nullptr;
  runtime::Publisher<footfall::msg::RobotState>* state_pub_ = nullptr;
  Inbox<footfall::msg::JointCommand>* commands_ = nullptr;
  Inbox<footfall::msg::RobotState>* states_ = nullptr;
  Inbox<footfall::msg::ControllerStatus>* status_ = nullptr;
  Inbox<footfall::msg::FootstepRequest>* requests_ = nullptr;
  std::vector<int> modes_;
};

TEST_F(WalkingControllerComponentTest, StandsAndCommandsPositionsOnGoodStates) {
  Run(100);
  ExpectStillStanding();
  EXPECT_EQ(robot_->commands_rejected(), 0u);
  EXPECT_EQ(robot_->commands_stale(), 0u);
  EXPECT_EQ(robot_->commands_applied(), 100u);
}

// The positive control: a well-formed plan for the controller's own request is taken.
TEST_F(WalkingControllerComponentTest, GoodPlanForItsRequestIsAccepted) {
  const auto r = WaitForRequest();
  SendPlan(PlanFor(r));
  ASSERT_FALSE(status_->empty());
  Run(50);
  EXPECT_EQ(status_->back().plans_accepted(), 1u) << log_->All();
  EXPECT_EQ(status_->back().state_name(), "walking");
}

TEST_F(WalkingControllerComponentTest, PlanWithNanStepIsRefused) {
  const auto r = WaitForRequest();
  auto p = PlanFor(r);
  p.steps()[1].pose().position().y(kNaN);
  SendPlan(p);
  EXPECT_TRUE(log_->Contains("step 1 has a non-finite pose")) << log_->All();
  auto q = PlanFor(r);
  q.steps()[0].pose().orientation().x(0.9);  // not a unit quaternion
  SendPlan(q);
  EXPECT_TRUE(log_->Contains("step 0 quaternion has norm")) << log_->All();
  auto s = PlanFor(r);
  s.steps()[0].side(5);
  SendPlan(s);
  ExpectStillStanding();
}

TEST_F(WalkingControllerComponentTest, PlanWithNanTimingIsRefused) {
  const auto r = WaitForRequest();
  for (int field = 0; field < 3; ++field) {
    auto p = PlanFor(r);
    auto& s = p.steps()[0];
    if (field == 0) s.single_support_s(kNaN);
    if (field == 1) s.double_support_s(kNaN);
    if (field == 2) s.swing_height(kNaN);
    SendPlan(p);
  }
  ExpectStillStanding();
  EXPECT_FALSE(log_->Contains("unknown request_seq")) << log_->All();
}

TEST_F(WalkingControllerComponentTest, PlanInWrongFrameIsRefused) {
  const auto r = WaitForRequest();
  auto p = PlanFor(r);
  p.header().frame_id("world");
  SendPlan(p);
  EXPECT_TRUE(log_->Contains("frame 'world'")) << log_->All();
  ExpectStillStanding();
}

TEST_F(WalkingControllerComponentTest, EmptyOrRejectedPlanIsNotWalked) {
  const auto r = WaitForRequest();
  auto empty = PlanFor(r);
  empty.steps().clear();  // "OK" with nothing in it
  SendPlan(empty);
  EXPECT_TRUE(log_->Contains("status OK with no steps")) << log_->All();
  auto rejected = PlanFor(r);
  rejected.status(2);
  rejected.reason("no terrain map yet");
  SendPlan(rejected);
  EXPECT_TRUE(log_->Contains("no terrain map yet")) << log_->All();
  ExpectStillStanding();
}

// Finite but absurd: a landing step 5 m away, or one 2 m up, is no step a biped can take.
TEST_F(WalkingControllerComponentTest, UnreachableStepIsRefused) {
  const auto r = WaitForRequest();
  auto far = PlanFor(r);
  far.steps()[0].pose().position().x(5.0);
  SendPlan(far);
  auto up = PlanFor(r);
  up.steps()[0].pose().position().z(2.0);
  SendPlan(up);
  ExpectStillStanding();
}

TEST_F(WalkingControllerComponentTest, PlanForUnknownRequestIsRefused) {
  const auto r = WaitForRequest();
  auto p = PlanFor(r);
  p.request_seq(r.seq() + 100);
  SendPlan(p);
  EXPECT_TRUE(log_->Contains("which was never made")) << log_->All();
  ExpectStillStanding();
}

// --- Plans only from the planner that was asked, in order, fresh (issue 9) ---------------

// A second writer on the plan topic replays the live request with a higher revision and a
// landing 15 cm off: refused, counted, said; the robot keeps the first planner's plan.
TEST_F(WalkingControllerComponentTest, SecondPlanWriterReplayingTheLiveRequestIsRefused) {
  const auto r = WaitForRequest();
  SendPlan(PlanFor(r));
  auto& intruder = g_.Pub<footfall::msg::FootstepPlan>("/planning/footsteps", QosProfile::Reliable(4));
  auto forged = PlanFor(r);
  forged.revision(1);
  forged.steps()[0].pose().position().x(forged.steps()[0].pose().position().x() + 0.15);
  g_.Publish(intruder, forged);
  g_.Spin();
  Run(50);
  ASSERT_FALSE(status_->empty());
  const auto& st = status_->back();
  EXPECT_EQ(st.plans_accepted(), 1u) << log_->All();
  EXPECT_EQ(st.foreign_plans(), 1u);
  EXPECT_GE(st.plans_rejected(), 1u);
  EXPECT_NE(st.last_rejection().find("second planner"), std::string::npos) << st.last_rejection();
  EXPECT_TRUE(log_->Contains("a second writer publishes plans")) << log_->All();
  EXPECT_FALSE(st.planner_writer().empty());
}

// Every refusal is on /diagnostics too, with its reason and count, for a ROS user's tools.
TEST_F(WalkingControllerComponentTest, RefusedPlansAreCountedOnDiagnostics) {
  auto& diag = g_.Capture<diagnostic_msgs::msg::DiagnosticArray>("/diagnostics", QosProfile::Reliable(10));
  const auto r = WaitForRequest();
  auto p = PlanFor(r);
  p.header().frame_id("world");
  SendPlan(p);
  Run(600);  // past one diagnostics period (1 s of simulated time)
  bool found = false, reason = false;
  for (const auto& a : diag.messages)
    for (const auto& st : a->status()) {
      if (st.name() != "walking_controller") continue;
      for (const auto& kv : st.values()) {
        if (kv.key() == "rejected.plan" && kv.value() == "1") found = true;
        if (kv.key() == "rejected.plan.last_reason" && kv.value().find("frame 'world'") != std::string::npos) reason = true;
      }
    }
  EXPECT_TRUE(reason) << "the reason did not name the frame";
  EXPECT_TRUE(found) << "no rejected.plan = 1 from walking_controller on /diagnostics (" << diag.messages.size() << " arrays)";
}

TEST_F(WalkingControllerComponentTest, DuplicateAndOlderRevisionsAreIgnored) {
  const auto r = WaitForRequest();
  SendPlan(PlanFor(r));  // the first answer binds the planner (plan_gate.hpp)
  auto p = PlanFor(r);
  p.revision(2);
  SendPlan(p);
  SendPlan(p);  // duplicate
  auto older = PlanFor(r);
  older.revision(1);  // out of order
  SendPlan(older);
  Run(20);
  ASSERT_FALSE(status_->empty());
  EXPECT_EQ(status_->back().plans_accepted(), 2u) << log_->All();
  EXPECT_EQ(status_->back().plans_ignored(), 2u);
  EXPECT_EQ(status_->back().plans_rejected(), 0u);
}

// An invalid plan sent right after each valid one must not push the valid one out of the
// mailbox: both are taken in order, the valid one walked, the invalid one refused.
TEST_F(WalkingControllerComponentTest, InvalidPlanRightAfterAValidOneDoesNotPushItOut) {
  const auto r = WaitForRequest();
  auto bad = PlanFor(r);
  bad.revision(1);
  bad.steps()[0].pose().position().x(5.0);  // out of reach
  g_.Publish(*plan_pub_, PlanFor(r));
  g_.Publish(*plan_pub_, bad);
  g_.Spin();  // both are in the mailbox before a tick reads it
  Run(50);
  ASSERT_FALSE(status_->empty());
  EXPECT_EQ(status_->back().plans_accepted(), 1u) << log_->All();
  EXPECT_EQ(status_->back().plans_rejected(), 1u) << log_->All();
  EXPECT_EQ(status_->back().state_name(), "walking");
}

TEST_F(WalkingControllerComponentTest, StaleStampIsRefused) {
  const auto r = WaitForRequest();
  Run(5000);  // 10 s later
  const auto r2 = requests_->back();
  auto p = PlanFor(r2);
  p.header().stamp(r.header().stamp());  // stamped 10 s ago
  SendPlan(p);
  EXPECT_TRUE(log_->Contains("stale plan")) << log_->All();
  ASSERT_FALSE(status_->empty());
  EXPECT_EQ(status_->back().plans_accepted(), 0u);
  EXPECT_GE(status_->back().plans_rejected(), 1u);
}

// A 180 degree roll (x = 1, w = 0) is a unit quaternion, so it passed; roll and pitch
// were dropped without a word. A foot may only turn about the stance sole's normal.
TEST_F(WalkingControllerComponentTest, StepRotationThatIsNotAYawIsRefused) {
  const auto r = WaitForRequest();
  auto p = PlanFor(r);
  p.steps()[0].pose().orientation().x(1.0);
  p.steps()[0].pose().orientation().w(0.0);
  SendPlan(p);
  EXPECT_TRUE(log_->Contains("step 0 is tilted 3.142 rad")) << log_->All();
  ExpectStillStanding();
}

TEST_F(WalkingControllerComponentTest, TooManyStepsAreRefusedWithTheirCount) {
  const auto r = WaitForRequest();
  auto p = PlanFor(r);
  while (p.steps().size() < 9) p.steps().push_back(p.steps().back());
  SendPlan(p);
  EXPECT_TRUE(log_->Contains("9 steps (at most 8)")) << log_->All();
  ExpectStillStanding();
}

TEST_F(WalkingControllerComponentTest, NanRobotStateIsAnsweredWithHold) {
  Run(50);
  ASSERT_FALSE(states_->empty());
  const std::uint64_t applied = robot_->commands_applied();
  for (int field = 0; field < 4; ++field) {
    footfall::msg::RobotState s = states_->back();
    if (field == 0) s.joint_position()[3] = kNaN;
    if (field == 1) s.joint_velocity()[7] = kNaN;
    if (field == 2) s.imu_orientation().w(kNaN);
    if (field == 3) s.left_ankle_wrench().force().z(kNaN);
    commands_->clear();
    g_.Publish(*state_pub_, s);
    g_.Spin();
    ASSERT_EQ(commands_->size(), 1u) << "field " << field;
    const auto& c = commands_->back();
    EXPECT_EQ(c.mode(), 0) << "field " << field << ": a NaN state must be answered with hold";
    EXPECT_EQ(c.tick(), s.tick());
    EXPECT_TRUE(AllFinite(c)) << "field " << field;
  }
  // The robot takes the hold commands (finite, mode 0), and good states bring mode 1 back.
  EXPECT_EQ(robot_->commands_applied(), applied + 4);
  EXPECT_EQ(robot_->commands_rejected(), 0u);
  modes_.clear();
  Run(5);
  for (int m : modes_) EXPECT_EQ(m, 1);
}

// A bad state while walking is held for that tick and leaves nothing behind: the walk
// command, the requests and the commands after it are finite.
TEST_F(WalkingControllerComponentTest, NanImuWhileWalkingLeavesNoNanBehind) {
  WaitForRequest();  // walking is commanded: standing, it asks for steps periodically
  for (int field = 0; field < 2; ++field) {
    footfall::msg::RobotState s = states_->back();
    if (field == 0) s.imu_orientation().w(kNaN);
    if (field == 1) {
      s.imu_orientation().x(0.0);
      s.imu_orientation().y(0.0);
      s.imu_orientation().z(0.0);
      s.imu_orientation().w(0.0);  // a zero quaternion: no orientation at all
    }
    commands_->clear();
    g_.Publish(*state_pub_, s);
    g_.Spin();
    ASSERT_EQ(commands_->size(), 1u);
    EXPECT_EQ(commands_->back().mode(), 0) << "field " << field;
    EXPECT_TRUE(AllFinite(commands_->back()));
    commands_->clear();
  }
  requests_->clear();
  modes_.clear();
  Run(400);  // 0.8 s: more steps are asked for
  ASSERT_FALSE(requests_->empty()) << log_->All();
  for (const auto& q : requests_->messages) {
    EXPECT_TRUE(std::isfinite(q->command().x()) && std::isfinite(q->command().y()) && std::isfinite(q->command().z()))
        << "request " << q->seq() << " carries a NaN walk command";
    EXPECT_TRUE(mc::IsValid(q->stance().pose())) << "request " << q->seq();
  }
  for (int m : modes_) ASSERT_EQ(m, 1);
  ASSERT_FALSE(status_->empty());
  EXPECT_NE(status_->back().state_name(), "fault");
}

// The tick that starts walking (start_after_s = 0.3 s) is a bad one: whatever the
// controller takes from it (heading, time) must not keep it from walking afterwards.
TEST_F(WalkingControllerComponentTest, NanImuOnTheTickThatStartsWalkingIsHarmless) {
  Run(149);  // t = 0.298 s
  footfall::msg::RobotState s = states_->back();
  s.tick(s.tick() + 1);
  s.header().stamp(mc::ToTimeMsg(0.300));
  s.imu_orientation().w(kNaN);
  g_.Publish(*state_pub_, s);
  g_.Spin();
  commands_->clear();
  Run(400);
  ASSERT_FALSE(requests_->empty()) << "the controller never asked for steps\n" << log_->All();
  for (const auto& q : requests_->messages)
    EXPECT_TRUE(std::isfinite(q->command().x()) && std::isfinite(q->command().y()) && std::isfinite(q->command().z()))
        << "request " << q->seq() << " carries a NaN walk command";
}

TEST_F(WalkingControllerComponentTest, WalkCommandWithNanIsRefused) {
  auto& walk_pub = g_.Pub<footfall::msg::WalkCommand>("/controller/walk", QosProfile::Reliable(1));
  footfall::msg::WalkCommand w;
  w.velocity(mc::ToVector3Msg({kNaN, 0.0, 0.0}));
  w.stop(false);
  g_.Publish(walk_pub, w);
  g_.Spin();
  EXPECT_TRUE(log_->Contains("WalkCommand with NaN refused")) << log_->All();
  requests_->clear();
  Run(400);  // past start_after_s: the parameter's walk_speed still stands
  ASSERT_FALSE(requests_->empty());
  for (const auto& q : requests_->messages) EXPECT_TRUE(std::isfinite(q->command().x())) << "request " << q->seq();
}

// A goal pose must be in the start frame and finite; a refused one is said, and walking
// goes on in the held heading. A good one turns the commanded direction toward it.
TEST_F(WalkingControllerComponentTest, GoalPoseIsCheckedThenSteersTheCommand) {
  auto& goal_pub = g_.Pub<geometry_msgs::msg::PoseStamped>("/goal_pose", QosProfile::Latched());
  geometry_msgs::msg::PoseStamped g;
  g.header().frame_id("map");
  g.pose().orientation().w(1.0);
  g.pose().position().x(0.0);
  g.pose().position().y(2.0);
  g_.Publish(goal_pub, g);
  g_.Spin();
  EXPECT_TRUE(log_->Contains("goal pose refused: frame 'map' ('start' expected)")) << log_->All();
  g.header().frame_id("start");
  g.pose().position().y(kNaN);
  g_.Publish(goal_pub, g);
  g_.Spin();
  EXPECT_TRUE(log_->Contains("goal pose refused: position is not finite")) << log_->All();
  requests_->clear();
  Run(400);
  ASSERT_FALSE(requests_->empty());
  EXPECT_NEAR(requests_->back().command().y(), 0.0, 1e-6) << "a refused goal steered the robot";
  // 3 m to the left (outside the 1 m turning circle): the command turns left, by at most
  // max_heading_error_rad (0.7).
  g.pose().position().y(3.0);
  g_.Publish(goal_pub, g);
  g_.Spin();
  EXPECT_TRUE(log_->Contains("goal (0.00, 3.00) m from the start: steering toward it")) << log_->All();
  requests_->clear();
  Run(400);
  ASSERT_FALSE(requests_->empty());
  const auto& c = requests_->back().command();
  EXPECT_GT(c.y(), 0.05) << "the command did not turn toward the goal";
  EXPECT_LE(std::atan2(c.y(), c.x()), 0.7 + 1e-6);
}

// A state in another frame, or one stamped before the last, is no tick to run: it is
// answered with a hold of the last targets, counted and said.
TEST_F(WalkingControllerComponentTest, RobotStateInWrongFrameOrFromThePastIsHeld) {
  Run(50);
  const auto good = states_->back();
  const std::uint64_t applied = robot_->commands_applied();
  for (int c = 0; c < 2; ++c) {
    footfall::msg::RobotState s = good;
    if (c == 0) s.header().frame_id("world");
    if (c == 1) s.header().stamp(mc::ToTimeMsg(mc::FromTimeMsg(good.header().stamp()) - 0.5));
    commands_->clear();
    g_.Publish(*state_pub_, s);
    g_.Spin();
    ASSERT_EQ(commands_->size(), 1u) << "case " << c;
    EXPECT_EQ(commands_->back().mode(), 0) << "case " << c;
    EXPECT_TRUE(AllFinite(commands_->back()));
  }
  EXPECT_TRUE(log_->Contains("frame is not 'pelvis'")) << log_->All();
  EXPECT_EQ(robot_->commands_applied(), applied + 2);
  modes_.clear();
  Run(5);
  for (int m : modes_) EXPECT_EQ(m, 1);
}

TEST_F(WalkingControllerComponentTest, NanStateBeforeAnyGoodStateIsAnsweredWithHold) {
  footfall::msg::RobotState s;
  s.tick(1);
  s.header().stamp(mc::ToTimeMsg(0.002));
  s.header().frame_id("pelvis");
  s.imu_orientation().w(1.0);
  s.joint_position()[0] = kNaN;
  g_.Publish(*state_pub_, s);
  g_.Spin();
  ASSERT_EQ(commands_->size(), 1u);
  EXPECT_EQ(commands_->back().mode(), 0);
  EXPECT_TRUE(AllFinite(commands_->back()));
}

}  // namespace
}  // namespace footfall::components_test

namespace footfall::components_test {
namespace {

// The stabiliser's gains are launch-config parameters with the Stabiliser's own ranges:
// out of range is an error naming the parameter at construction, never a silent clamp.
TEST(WalkingControllerParameters, StabiliserGainsOutOfRangeAreRefusedByName) {
  const std::map<std::string, runtime::ParameterValue> bad[] = {
      {{"dcm_zmp_gain", 0.5}},        {{"ankle_admittance", 0.1}}, {{"force_admittance", -0.001}},
      {{"max_leg_offset_m", 0.5}},    {{"damping_rate_gain", 1.0}}, {{"swing_zmp_gain", 0.05}},
      {{"request_phase", 0.95}},
  };
  for (const auto& params : bad) {
    Graph g;
    const std::string name = params.begin()->first;
    try {
      g.Add("footfall::control::WalkingControllerComponent", "walking_controller", params);
      ADD_FAILURE() << name << " out of range was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
    }
  }
}

TEST(WalkingControllerParameters, StabiliserGainsInRangeBuildAControllerThatStands) {
  Graph g;
  auto* robot = dynamic_cast<sim::RobotComponent*>(&g.Add("footfall::sim::RobotComponent", "robot"));
  ASSERT_NE(robot, nullptr);
  g.Add("footfall::control::WalkingControllerComponent", "walking_controller",
        {{"walk_speed", 0.0}, {"dcm_com_gain", 0.3}, {"dcm_zmp_gain", 3.0}, {"ankle_admittance", 0.02},
         {"force_admittance", 0.001}, {"max_ankle_offset_rad", 0.05}, {"damping_rate_gain", 0.0}});
  auto& status = g.Capture<footfall::msg::ControllerStatus>("/controller/status", QosProfile::Reliable(64));
  g.Start();
  for (int i = 0; i < 500; ++i) {  // 1 s of lock step
    robot->StepOnce();
    g.Spin();
  }
  ASSERT_FALSE(status.empty());
  EXPECT_EQ(status.back().state_name(), "standing");
}

}  // namespace
}  // namespace footfall::components_test

namespace footfall::components_test {
namespace {

// Plans stop coming: the controller says so once, on its status and in the log, stands,
// and walks on by itself when plans come again.
TEST(WalkingControllerPlannerLoss, IsReportedAndClearedWhenPlansComeAgain) {
  Graph g;
  auto* robot = dynamic_cast<sim::RobotComponent*>(&g.Add("footfall::sim::RobotComponent", "robot"));
  ASSERT_NE(robot, nullptr);
  auto& controller = g.Add("footfall::control::WalkingControllerComponent", "walking_controller",
                           {{"walk_speed", 0.3}, {"start_after_s", 0.3}, {"planner_timeout_s", 0.5}});
  LogCapture log(controller.logger());
  auto& plans = g.Pub<footfall::msg::FootstepPlan>("/planning/footsteps", QosProfile::Reliable(4));
  auto& status = g.Capture<footfall::msg::ControllerStatus>("/controller/status", QosProfile::Reliable(64));
  auto& requests = g.Capture<footfall::msg::FootstepRequest>("/planning/request", QosProfile::Reliable(64));
  g.Start();
  auto run = [&](int n) {
    for (int i = 0; i < n; ++i) {
      robot->StepOnce();
      g.Spin();
    }
  };
  run(750);  // 1.5 s: requests since 0.3 s, none answered
  ASSERT_FALSE(status.empty());
  EXPECT_TRUE(status.back().planner_lost());
  EXPECT_EQ(status.back().planner_lost_count(), 1u);
  EXPECT_TRUE(log.Contains("planner lost")) << log.All();
  EXPECT_EQ(status.back().state_name(), "standing");
  ASSERT_FALSE(requests.empty());
  const auto& r = requests.back();
  footfall::msg::FootstepPlan p;
  p.header().stamp(r.header().stamp());
  p.header().frame_id("stance_foot");
  p.request_seq(r.seq());
  p.map_stamp(r.header().stamp());
  const std::uint8_t swing = r.stance().side() == 0 ? 1 : 0;
  p.steps().push_back(Step(swing, 0.05, swing == 0 ? 0.2 : -0.2));
  p.steps().push_back(Step(r.stance().side(), 0.10, 0.0));
  g.Publish(plans, p);
  g.Spin();
  run(50);
  EXPECT_FALSE(status.back().planner_lost()) << log.All();
  EXPECT_EQ(status.back().plans_accepted(), 1u);
  EXPECT_TRUE(log.Contains("planner back")) << log.All();
  EXPECT_EQ(status.back().state_name(), "walking");
}

}  // namespace
}  // namespace footfall::components_test
