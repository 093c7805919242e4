// The walking controller closed around a fake LIPM robot (fake_lipm_robot.hpp): perfect
// servos, F/T from the cart-table ZMP of the CoM the joints produce. No MuJoCo.
#include "footfall/control/walking_controller.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstdio>
#include <functional>
#include <new>
#include <string>

#include "fake_lipm_robot.hpp"
#include "walk_plans.hpp"

// Counting allocator: Tick() must not allocate.
static std::atomic<bool> g_count_allocs{false};
static std::atomic<long> g_allocs{0};
void* operator new(std::size_t n) {
  if (g_count_allocs) ++g_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace footfall::control {
namespace {

using testing::FakeLipmRobot;
using testing::StraightWalk;

struct Loop {
  explicit Loop(WalkingControllerOptions o = Options()) : controller(o) {}
  static WalkingControllerOptions Options() {
    WalkingControllerOptions o;
    o.planner_timeout_s = 0.0;  // the tests hand over whole plans
    // The fake's contacts are rigid: its wrenches do not answer ankle angles or leg
    // lengths, so the contact force controllers (tested on their own and in MuJoCo) would
    // only wind up to their limits here.
    o.stabiliser.ankle_admittance = 0.0;
    o.stabiliser.force_admittance = 0.0;
    // Its ZMP is the cart-table's (no swing-leg dynamics), so no swing-leg compensation.
    o.swing_zmp_gain = 0.0;
    return o;
  }
  // Runs until t_end; `each(t)` runs before every tick.
  void RunUntil(double t_end, const std::function<void(double)>& each = {}) {
    while (t < t_end - 1e-9) {
      if (each) each(t);
      const JointTargets out = controller.Tick(robot.Read(), t);
      last = out;
      if (out.status != TickStatus::kOk) ++not_ok;
      const ControllerSignals& s = controller.signals();
      bool support[2] = {true, true};
      if (s.swinging) support[Index(s.swing_side)] = false;
      FootPose soles[2] = {controller.buffer().foot(Side::kLeft), controller.buffer().foot(Side::kRight)};
      robot.Apply(out, support, soles);
      t += dt;
    }
  }
  WalkingController controller;
  FakeLipmRobot robot;
  JointTargets last;
  double t = 0.0, dt = 0.002;
  int not_ok = 0;
};

TEST(WalkingController, StandsStillFromTheStandingPose) {
  Loop loop;
  loop.RunUntil(3.0);
  EXPECT_EQ(loop.not_ok, 0);
  EXPECT_EQ(loop.controller.state(), WalkingState::kStanding);
  const ControllerSignals& s = loop.controller.signals();
  EXPECT_NEAR(s.com.x(), 0.0, 2e-3);
  EXPECT_NEAR(s.com.y(), 0.0, 1e-6);
  EXPECT_NEAR(s.com.z(), 0.70, 1e-3);  // settled to the LIPM height
  EXPECT_NEAR(s.zmp.x(), 0.0, 2e-3);
}

TEST(WalkingController, ZmpTracksItsReferenceWithin1cm) {
  Loop loop;
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(10, 0.21);  // 0.3 m/s
  ASSERT_TRUE(loop.controller.SetPlan(plan, loop.t));
  double worst = 0.0, worst_model = 0.0;
  Eigen::Vector2d prev_ref = loop.controller.signals().zmp_ref;
  loop.RunUntil(10.0, [&](double) {
    const ControllerSignals& s = loop.controller.signals();
    // The plant's ZMP this tick answers the reference of the previous tick.
    worst = std::max(worst, (loop.robot.zmp() - prev_ref).norm());
    worst_model = std::max(worst_model, (s.zmp_model - s.zmp_ref).norm());
    prev_ref = s.zmp_ref;
  });
  EXPECT_EQ(loop.not_ok, 0);
  EXPECT_EQ(loop.controller.buffer().completed_steps(), 10);
  EXPECT_EQ(loop.controller.state(), WalkingState::kStanding);
  EXPECT_LT(worst, 0.01) << "plant ZMP vs reference";
  EXPECT_LT(worst_model, 0.01) << "cart-table ZMP vs reference";
  EXPECT_NEAR(loop.controller.signals().com.x(), 9 * 0.21, 0.01);
}

// Largest tick-to-tick change of position and of velocity of a sampled signal.
struct Jumps {
  double dp = 0.0, dv = 0.0;  // m per tick; (m/s) per tick
};
Jumps MaxJumps(const std::vector<Eigen::Vector3d>& p, double dt) {
  Jumps j;
  for (std::size_t k = 2; k < p.size(); ++k) {
    j.dp = std::max(j.dp, (p[k] - p[k - 1]).norm());
    j.dv = std::max(j.dv, ((p[k] - p[k - 1]) - (p[k - 1] - p[k - 2])).norm() / dt);
  }
  return j;
}

// The test: a landing target moved 8 cm mid-swing keeps CoM, ZMP and swing foot
// continuous. Compared against the same walk without the change, over the 0.2 s around it.
TEST(WalkingController, LandingMoved8cmMidSwingKeepsEverythingContinuous) {
  struct Run {
    std::vector<Eigen::Vector3d> com, zmp, swing;
    double t_change = 0.0, landed_x = 0.0;
  };
  auto run = [](bool retarget, double t_window) {
    Run r;
    Loop loop;
    loop.RunUntil(1.0);
    const auto plan = StraightWalk(8, 0.21);
    EXPECT_TRUE(loop.controller.SetPlan(plan, loop.t));
    bool done = false;
    loop.RunUntil(9.0, [&](double t) {
      const ControllerSignals& s = loop.controller.signals();
      // Third step (left foot), 40% into its swing: move the landing 8 cm forward.
      if (!done && s.completed_steps == 2 && s.swinging &&
          t - loop.controller.buffer().step_start_time(0) >= 0.2) {
        done = true;
        r.t_change = t;
        if (retarget) {
          Footstep step = loop.controller.buffer().step(0);
          step.pose.position.x() += 0.08;
          const ChangeResult c = loop.controller.ModifyStep(0, step, t);
          EXPECT_TRUE(c) << c.reason;
        }
      }
      if (s.completed_steps == 3 && r.landed_x == 0.0) r.landed_x = loop.controller.buffer().foot(Side::kLeft).position.x();
      const double centre = t_window > 0 ? t_window : r.t_change;
      if (done && std::abs(t - centre) < 0.1 + 1e-9 && t >= centre - 0.1) {
        r.com.push_back(s.com_cmd);
        r.zmp.push_back(Eigen::Vector3d(loop.robot.zmp().x(), loop.robot.zmp().y(), 0.0));
        r.swing.push_back(s.swing.position);
      }
    });
    EXPECT_EQ(loop.not_ok, 0);
    EXPECT_EQ(loop.controller.buffer().completed_steps(), 8);
    EXPECT_EQ(loop.controller.state(), WalkingState::kStanding);
    return r;
  };
  const Run moved = run(true, -1.0);
  const Run plain = run(false, moved.t_change);
  ASSERT_GT(moved.t_change, 0.0);
  EXPECT_NEAR(moved.landed_x, 3 * 0.21 + 0.08, 1e-9);
  EXPECT_NEAR(plain.landed_x, 3 * 0.21, 1e-9);
  const double dt = 0.002;
  const Jumps com_m = MaxJumps(moved.com, dt), com_p = MaxJumps(plain.com, dt);
  const Jumps zmp_m = MaxJumps(moved.zmp, dt), zmp_p = MaxJumps(plain.zmp, dt);
  const Jumps sw_m = MaxJumps(moved.swing, dt), sw_p = MaxJumps(plain.swing, dt);
  std::printf("per tick, moved (plain): CoM dp %.2e (%.2e) dv %.2e (%.2e); ZMP dp %.2e (%.2e)"
              " dv %.2e (%.2e); swing dp %.2e (%.2e) dv %.2e (%.2e)\n",
              com_m.dp, com_p.dp, com_m.dv, com_p.dv, zmp_m.dp, zmp_p.dp, zmp_m.dv, zmp_p.dv,
              sw_m.dp, sw_p.dp, sw_m.dv, sw_p.dv);
  // CoM: no jump in position (< 1.5 mm a tick = walking speed) or velocity (< 0.01 m/s a tick).
  EXPECT_LT(com_m.dp, 1.5e-3);
  EXPECT_LT(com_m.dv, 0.01);
  // ZMP: moves less than 1 cm a tick (an 8 cm jump would show as 8 cm).
  EXPECT_LT(zmp_m.dp, 0.01);
  // Swing foot: position steps stay walking-sized, velocity changes < 0.05 m/s a tick.
  EXPECT_LT(sw_m.dp, 1.5 * sw_p.dp + 1e-4);
  EXPECT_LT(sw_m.dv, 0.05);
}

TEST(WalkingController, OutOfBoundsChangeRefusedWhileWalkingOn) {
  Loop loop;
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(6, 0.21);
  ASSERT_TRUE(loop.controller.SetPlan(plan, loop.t));
  bool tried = false;
  std::string reason;
  loop.RunUntil(7.0, [&](double t) {
    const ControllerSignals& s = loop.controller.signals();
    if (!tried && s.completed_steps == 1 && s.swinging) {
      Footstep step = loop.controller.buffer().step(0);
      step.pose.position.x() += 0.55;
      const ChangeResult r = loop.controller.ModifyStep(0, step, t);
      EXPECT_FALSE(r);
      reason = r.reason;
      tried = true;
    }
  });
  EXPECT_TRUE(tried);
  EXPECT_FALSE(reason.empty());
  EXPECT_EQ(loop.controller.plans_rejected(), 1u);
  EXPECT_STREQ(loop.controller.last_rejection(), reason.c_str());
  EXPECT_EQ(loop.not_ok, 0);
  EXPECT_EQ(loop.controller.buffer().completed_steps(), 6);  // walked on, on the old plan
}

TEST(WalkingController, StopsOnRequestInDoubleSupport) {
  Loop loop;
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(12, 0.21);
  ASSERT_TRUE(loop.controller.SetPlan(plan, loop.t));
  bool stopped = false;
  WalkingState seen_stopping = WalkingState::kWalking;
  loop.RunUntil(8.0, [&](double t) {
    if (!stopped && loop.controller.signals().completed_steps == 3 && loop.controller.signals().swinging) {
      loop.controller.RequestStop(t);
      stopped = true;
    }
    if (loop.controller.state() == WalkingState::kStopping) seen_stopping = WalkingState::kStopping;
  });
  EXPECT_EQ(seen_stopping, WalkingState::kStopping);
  EXPECT_EQ(loop.controller.state(), WalkingState::kStanding);
  EXPECT_EQ(loop.controller.buffer().completed_steps(), 4);  // the swinging step finished
  EXPECT_EQ(loop.not_ok, 0);
  const ControllerSignals& s = loop.controller.signals();
  EXPECT_FALSE(s.swinging);
}

// A stop asked while a request is in flight: its answer (planned to walk on) must not
// refill the buffer, or the robot walks past where it was told to stop.
TEST(WalkingController, PlanAnsweringARequestMadeBeforeTheStopIsRefused) {
  Loop loop;
  loop.controller.SetWalkCommand(Eigen::Vector3d(0.3, 0, 0));
  FootstepRequestInfo req;
  bool asked = false;
  loop.RunUntil(8.0, [&](double t) {
    if (!loop.controller.FootstepRequestNeeded(t)) return;
    if (asked) return;
    req = loop.controller.MakeFootstepRequest(t);
    asked = true;
  });
  ASSERT_TRUE(asked);
  loop.controller.SetWalkCommand(Eigen::Vector3d::Zero());
  loop.controller.RequestStop(loop.t);
  Footstep steps[3];
  Side side = req.swinging ? req.swing_target.side : Other(req.stance.side);
  for (int i = 0; i < 3; ++i) {
    steps[i].side = side;
    steps[i].pose.position = Eigen::Vector3d(0.21 * (i + 1), side == Side::kRight ? -0.2 : 0.2, 0.0);
    side = Other(side);
  }
  const ChangeResult r = loop.controller.SetPlanFromRequest(req.seq, steps, 3, loop.t);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("made before the stop"), std::string::npos) << r.reason;
  loop.RunUntil(loop.t + 3.0);
  EXPECT_EQ(loop.controller.state(), WalkingState::kStanding);
  EXPECT_EQ(loop.not_ok, 0);
}

// A stop asked early in a swing, before that swing's request is due: the request must not
// go out, or its answer (steps with no forward bias, the command being zero) is taken, as
// it answers a request made after the stop, and the robot walks on. Seen on the stepping
// stones, `stop_after_distance_m` 2.15: 3 of 8 lock-step trials walked on to the goal.
TEST(WalkingController, AStopEarlyInASwingAsksForNoMoreSteps) {
  Loop loop;
  loop.controller.SetWalkCommand(Eigen::Vector3d(0.3, 0, 0));
  loop.RunUntil(0.5);
  const auto plan = StraightWalk(12, 0.21);
  ASSERT_TRUE(loop.controller.SetPlan(plan, loop.t));
  bool stopped = false;
  int requests_after_stop = 0;
  loop.RunUntil(8.0, [&](double t) {
    if (!stopped && loop.controller.signals().completed_steps == 3 && loop.controller.signals().swinging) {
      loop.controller.SetWalkCommand(Eigen::Vector3d::Zero());
      loop.controller.RequestStop(t);
      stopped = true;
    }
    if (loop.controller.FootstepRequestNeeded(t)) {
      loop.controller.MakeFootstepRequest(t);
      if (stopped) ++requests_after_stop;
    }
  });
  ASSERT_TRUE(stopped);
  EXPECT_EQ(requests_after_stop, 0);
  EXPECT_EQ(loop.controller.state(), WalkingState::kStanding);
  EXPECT_EQ(loop.controller.buffer().completed_steps(), 4);
  // A new command walks again: the standing robot asks for steps.
  loop.controller.SetWalkCommand(Eigen::Vector3d(0.3, 0, 0));
  bool asked = false;
  loop.RunUntil(loop.t + 1.0, [&](double t) { asked |= loop.controller.FootstepRequestNeeded(t); });
  EXPECT_TRUE(asked);
  EXPECT_EQ(loop.not_ok, 0);
}

TEST(WalkingController, PlannerSilentPastTimeoutStops) {
  WalkingControllerOptions o = Loop::Options();
  o.planner_timeout_s = 1.0;
  Loop loop(o);
  loop.RunUntil(0.5);
  const auto plan = StraightWalk(12, 0.21);
  ASSERT_TRUE(loop.controller.SetPlan(plan, loop.t));
  int requests = 0;
  bool saw_stopping = false;
  loop.RunUntil(8.0, [&](double t) {  // requests go out; nobody answers
    if (loop.controller.FootstepRequestNeeded(t)) {
      loop.controller.MakeFootstepRequest(t);
      ++requests;
    }
    saw_stopping |= loop.controller.state() == WalkingState::kStopping;
  });
  EXPECT_TRUE(saw_stopping);
  EXPECT_EQ(loop.controller.state(), WalkingState::kStanding);
  // First request 5% into the first swing; 1 s later the second swing is under way and
  // is finished, then the robot stops.
  EXPECT_EQ(loop.controller.buffer().completed_steps(), 2);
  EXPECT_EQ(requests, 2);
  EXPECT_EQ(loop.not_ok, 0);
}

// request_pose_lag_s: a request describes the robot as it was that long ago. Two identical
// walks, one asking 10 ms later with a 10 ms lag, must send the same request: the same
// stamp and the same footholds relative to the same base.
TEST(WalkingController, RequestWithAPoseLagDescribesTheRobotAsItWasThen) {
  WalkingControllerOptions now_options = Loop::Options(), lag_options = Loop::Options();
  now_options.request_pose_lag_s = 0.0;
  lag_options.request_pose_lag_s = 0.01;
  Loop now(now_options), lagged(lag_options);
  now.RunUntil(1.0);
  lagged.RunUntil(1.0);
  const auto plan = StraightWalk(6, 0.21);
  ASSERT_TRUE(now.controller.SetPlan(plan, now.t));
  ASSERT_TRUE(lagged.controller.SetPlan(plan, lagged.t));
  // 0.1 s into the first swing (found on a third, identical walk). A call comes before the
  // tick at its time, so the newest tick of `now` asked at t_ask - lag + dt is t_ask - lag.
  double swing_start = -1.0;
  Loop probe(lag_options);
  probe.RunUntil(1.0);
  ASSERT_TRUE(probe.controller.SetPlan(plan, probe.t));
  probe.RunUntil(3.0, [&](double t) {
    if (swing_start < 0 && probe.controller.signals().swinging) swing_start = t;
  });
  ASSERT_GT(swing_start, 0.0) << "no swing";
  const double t_ask = swing_start + 0.1, lag = 0.01;
  FootstepRequestInfo a, b;
  bool asked_a = false, asked_b = false;
  now.RunUntil(3.0, [&](double t) {
    if (!asked_a && t >= t_ask - lag + now.dt - 1e-9) { a = now.controller.MakeFootstepRequest(t); asked_a = true; }
  });
  lagged.RunUntil(3.0, [&](double t) {
    if (!asked_b && t >= t_ask - 1e-9) { b = lagged.controller.MakeFootstepRequest(t); asked_b = true; }
  });
  ASSERT_TRUE(asked_a && asked_b);
  ASSERT_TRUE(b.swinging) << "asked outside a swing at " << t_ask;
  EXPECT_NEAR(b.stamp, t_ask - lag, 1e-9);
  EXPECT_NEAR(a.stamp, b.stamp, 1e-9);
  EXPECT_EQ(a.stance.side, b.stance.side);
  EXPECT_LT((a.stance.pose.position - b.stance.pose.position).norm(), 1e-9);
  EXPECT_NEAR(a.stance.pose.yaw, b.stance.pose.yaw, 1e-9);
  EXPECT_LT((a.swing_target.pose.position - b.swing_target.pose.position).norm(), 1e-9);
  // Touchdown counts from the stamp (the planner adds the two).
  EXPECT_NEAR(a.time_to_touchdown_s, b.time_to_touchdown_s, 1e-9);
  EXPECT_GT(b.time_to_touchdown_s, 0.0);
  ASSERT_EQ(a.buffered_count, b.buffered_count);
  for (int i = 0; i < a.buffered_count; ++i)
    EXPECT_LT((a.buffered[i].pose.position - b.buffered[i].pose.position).norm(), 1e-9) << "buffered step " << i;
  // And the lag is real: the base moved in those 10 ms (about 0.5 mm early in the first
  // step), so a request of now differs by far more than the 1e-9 above.
  FootstepRequestInfo c;
  bool asked_c = false;
  Loop now2(now_options);
  now2.RunUntil(1.0);
  ASSERT_TRUE(now2.controller.SetPlan(plan, now2.t));
  now2.RunUntil(3.0, [&](double t) {
    if (!asked_c && t >= t_ask - 1e-9) { c = now2.controller.MakeFootstepRequest(t); asked_c = true; }
  });
  EXPECT_GT((c.stance.pose.position - b.stance.pose.position).norm(), 1e-4);
}

TEST(WalkingController, RequestPoseLagOutsideItsHistoryIsRefused) {
  WalkingControllerOptions o = Loop::Options();
  o.request_pose_lag_s = 0.2;
  EXPECT_NE(o.Validate().find("request_pose_lag_s"), std::string::npos) << o.Validate();
  o.request_pose_lag_s = -0.001;
  EXPECT_NE(o.Validate().find("request_pose_lag_s"), std::string::npos);
  o.request_pose_lag_s = 0.05;
  EXPECT_EQ(o.Validate(), "");
}

TEST(WalkingController, RequestsOncePerSingleSupportAndTakesStanceRelativePlans) {
  WalkingControllerOptions o = Loop::Options();
  o.planner_timeout_s = 1.0;
  Loop loop(o);
  loop.controller.SetWalkCommand(Eigen::Vector3d(0.3, 0, 0));
  int requests = 0, accepted = 0;
  // A fake planner: answers each request with 3 steps of 0.21 m relative to the stance sole.
  loop.RunUntil(8.0, [&](double t) {
    if (!loop.controller.FootstepRequestNeeded(t)) return;
    const FootstepRequestInfo req = loop.controller.MakeFootstepRequest(t);
    ++requests;
    EXPECT_FALSE(loop.controller.FootstepRequestNeeded(t));
    Footstep steps[3];
    Side side = req.swinging ? req.swing_target.side : Other(req.stance.side);
    for (int i = 0; i < 3; ++i) {
      steps[i].side = side;
      const double offset_y = (req.stance.side == Side::kLeft) ? (i % 2 == 0 ? -0.2 : 0.0)
                                                               : (i % 2 == 0 ? 0.2 : 0.0);
      steps[i].pose.position = Eigen::Vector3d(0.21 * (i + 1), offset_y, 0.0);
      side = Other(side);
    }
    const ChangeResult r = loop.controller.SetPlanFromRequest(req.seq, steps, 3, t);
    EXPECT_TRUE(r) << r.reason;
    accepted += r.accepted;
  });
  const int steps = loop.controller.buffer().completed_steps();
  EXPECT_GE(steps, 8);
  EXPECT_EQ(loop.not_ok, 0);
  // One request while standing, then one per single support.
  EXPECT_GE(requests, steps);
  EXPECT_LE(requests, steps + 2);
  EXPECT_EQ(accepted, requests);
  // A plan for an unknown request is refused.
  Footstep s;
  EXPECT_FALSE(loop.controller.SetPlanFromRequest(99999, &s, 1, loop.t));
}

// Four 0.21 m steps relative to a left stance sole, right foot first: the answer to a
// request made during the swing of step 1 of StraightWalk.
void StepsFromLeftStance(Footstep (&steps)[4]) {
  Side side = Side::kRight;
  for (int i = 0; i < 4; ++i) {
    steps[i].side = side;
    steps[i].pose.position = Eigen::Vector3d(0.21 * (i + 1), side == Side::kRight ? -0.2 : 0.0, 0.0);
    side = Other(side);
  }
}

// An answer that arrives after a landing (an unasked revision during double support, or a
// slow planner): the steps already walked are dropped, the rest apply.
TEST(WalkingController, LateAnswerDropsTheStepsAlreadyLanded) {
  Loop loop;
  loop.RunUntil(1.0);
  const auto plan = StraightWalk(6, 0.21);
  ASSERT_TRUE(loop.controller.SetPlan(plan, loop.t));
  FootstepRequestInfo req;
  bool asked = false;
  loop.RunUntil(5.0, [&](double t) {
    if (!asked && loop.controller.FootstepRequestNeeded(t) && loop.controller.signals().completed_steps == 1) {
      req = loop.controller.MakeFootstepRequest(t);  // during the swing of step 1 (right foot)
      asked = true;
    }
    if (asked && loop.controller.buffer().completed_steps() == 2) return;
  });
  ASSERT_TRUE(asked);
  // Step 1 has landed meanwhile. Answer relative to the request's stance (left foot at x =
  // 0.21): right at +0.21 (landed), left at +0.42, right at +0.63; a step that has not
  // started its swing is moved 5 cm out.
  ASSERT_GE(loop.controller.buffer().completed_steps(), 2);
  ASSERT_LT(loop.controller.buffer().completed_steps(), 4);
  const int landed_since = loop.controller.buffer().completed_steps() - 1;
  Footstep steps[4];
  StepsFromLeftStance(steps);
  steps[landed_since + 1].pose.position.y() += steps[landed_since + 1].side == Side::kLeft ? 0.05 : -0.05;  // not yet swinging
  const ChangeResult r = loop.controller.SetPlanFromRequest(req.seq, steps, 4, loop.t);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(loop.controller.buffer().size(), 4 - landed_since);
  // All four landed: refused as stale.
  loop.RunUntil(12.0);
  EXPECT_FALSE(loop.controller.SetPlanFromRequest(req.seq, steps, 2, loop.t));
  EXPECT_EQ(loop.not_ok, 0);
}

// The same late answer, but its landed step 0 is 15 cm from where that foot came down:
// the later steps were planned from a foothold the robot is not on, so the plan is refused
// whole, with the reason (issue: a plan whose only bad step had landed made the robot fall).
TEST(WalkingController, LateAnswerWhoseLandedStepDisagreesIsRefused) {
  Loop loop;
  loop.RunUntil(1.0);
  ASSERT_TRUE(loop.controller.SetPlan(StraightWalk(6, 0.21), loop.t));
  FootstepRequestInfo req;
  bool asked = false;
  loop.RunUntil(5.0, [&](double t) {
    if (!asked && loop.controller.FootstepRequestNeeded(t) && loop.controller.signals().completed_steps == 1) {
      req = loop.controller.MakeFootstepRequest(t);
      asked = true;
    }
  });
  ASSERT_TRUE(asked);
  ASSERT_GE(loop.controller.buffer().completed_steps(), 2);
  const int buffered = loop.controller.buffer().size();
  Footstep steps[4];
  StepsFromLeftStance(steps);
  steps[0].pose.position.x() += 0.15;
  const ChangeResult r = loop.controller.SetPlanFromRequest(req.seq, steps, 4, loop.t);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.reason).find("has landed, but 0.150 m"), std::string::npos) << r.reason;
  EXPECT_EQ(loop.controller.buffer().size(), buffered) << "a refused plan must leave the buffer as it was";
  // Where it really landed, the same plan is taken.
  steps[0].pose.position.x() -= 0.15;
  EXPECT_TRUE(loop.controller.SetPlanFromRequest(req.seq, steps, 4, loop.t));
  EXPECT_EQ(loop.not_ok, 0);
}

// No plan accepted for planner_timeout_s after a request: the planner is lost, walking ends
// after the swinging step, and the next accepted plan clears it.
TEST(WalkingController, PlannerLostStopsWalkingAndAPlanClearsIt) {
  WalkingControllerOptions o = Loop::Options();
  o.planner_timeout_s = 0.5;
  Loop loop(o);
  loop.RunUntil(1.0);
  ASSERT_TRUE(loop.controller.SetPlan(StraightWalk(12, 0.2), loop.t));
  loop.controller.SetWalkCommand(Eigen::Vector3d(0.3, 0, 0));
  double lost_at = -1;
  int steps_at_loss = -1;
  loop.RunUntil(6.0, [&](double t) {
    if (loop.controller.FootstepRequestNeeded(t)) loop.controller.MakeFootstepRequest(t);  // never answered
    if (lost_at < 0 && loop.controller.planner_lost()) {
      lost_at = t;
      steps_at_loss = loop.controller.buffer().completed_steps();
    }
  });
  ASSERT_GT(lost_at, 0.0) << "the planner was never declared lost";
  EXPECT_LE(loop.controller.buffer().completed_steps(), steps_at_loss + 1) << "walked on after the loss";
  EXPECT_TRUE(loop.controller.buffer().empty());
  EXPECT_EQ(loop.controller.buffer().PhaseAt(loop.t), GaitPhase::kStanding);
  EXPECT_LT(loop.controller.buffer().completed_steps(), 12);
  // A plan for the newest request brings it back.
  FootstepRequestInfo req;
  loop.RunUntil(7.0, [&](double t) {
    if (loop.controller.FootstepRequestNeeded(t)) req = loop.controller.MakeFootstepRequest(t);
  });
  ASSERT_GT(req.seq, 0u);
  Footstep steps[2];
  steps[0].side = Other(req.stance.side);
  steps[0].pose.position = Eigen::Vector3d(0.1, req.stance.side == Side::kLeft ? -0.2 : 0.2, 0.0);
  steps[1].side = req.stance.side;
  steps[1].pose.position = Eigen::Vector3d(0.2, 0.0, 0.0);
  ASSERT_TRUE(loop.controller.SetPlanFromRequest(req.seq, steps, 2, loop.t));
  EXPECT_FALSE(loop.controller.planner_lost());
  EXPECT_EQ(loop.not_ok, 0);
}

// A planner that answers every request without a usable plan ("no feasible plan") is alive,
// not lost: the robot walks out every step it holds, then stands. Declaring it lost would
// stop the robot on the first stone where two requests in a row find no plan (it did: 3
// of 20 stepping-stone trials fell or missed a stone after such a stop and restart).
TEST(WalkingController, PlannerThatAnswersWithoutAPlanIsNotLost) {
  WalkingControllerOptions o = Loop::Options();
  o.planner_timeout_s = 0.5;
  Loop loop(o);
  loop.RunUntil(1.0);
  ASSERT_TRUE(loop.controller.SetPlan(StraightWalk(8, 0.2), loop.t));
  loop.controller.SetWalkCommand(Eigen::Vector3d(0.3, 0, 0));
  bool ever_lost = false;
  loop.RunUntil(9.0, [&](double t) {
    if (loop.controller.FootstepRequestNeeded(t)) {
      loop.controller.MakeFootstepRequest(t);
      loop.controller.PlannerAnswered();  // "no feasible plan"
    }
    ever_lost = ever_lost || loop.controller.planner_lost();
  });
  EXPECT_FALSE(ever_lost);
  EXPECT_EQ(loop.controller.buffer().completed_steps(), 8) << "the held steps were not all walked";
  EXPECT_EQ(loop.controller.buffer().PhaseAt(loop.t), GaitPhase::kStanding);
  EXPECT_EQ(loop.not_ok, 0);
}

TEST(WalkingController, TickDoesNotAllocate) {
  Loop loop;
  loop.RunUntil(0.5);
  const auto plan = StraightWalk(4, 0.21);
  ASSERT_TRUE(loop.controller.SetPlan(plan, loop.t));
  SensorInput in = loop.robot.Read();
  g_allocs = 0;
  g_count_allocs = true;
  for (int k = 0; k < 1500; ++k) {
    const JointTargets out = loop.controller.Tick(in, loop.t);
    loop.t += loop.dt;
    (void)out;
    if (k == 400) {  // a mid-swing change inside the loop does not allocate either
      Footstep step = loop.controller.buffer().step(0);
      step.pose.position.x() += 0.02;
      (void)loop.controller.ModifyStep(0, step, loop.t);
    }
  }
  g_count_allocs = false;
  EXPECT_EQ(g_allocs.load(), 0);
}

TEST(WalkingController, BadInputHoldsThenFaults) {
  Loop loop;
  loop.RunUntil(0.2);
  SensorInput in = loop.robot.Read();
  in.q[2] = std::nan("");
  JointTargets out = loop.controller.Tick(in, loop.t);
  EXPECT_EQ(out.status, TickStatus::kBadInput);
  EXPECT_EQ(out.position, loop.last.position);
  for (int k = 0; k < 10; ++k) out = loop.controller.Tick(in, loop.t);
  EXPECT_EQ(out.status, TickStatus::kFault);
  EXPECT_EQ(loop.controller.state(), WalkingState::kFault);
}

TEST(WalkingController, TiltBeyondBoundIsAFall) {
  Loop loop;
  loop.RunUntil(0.2);
  SensorInput in = loop.robot.Read();
  in.imu_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitX()));
  const JointTargets out = loop.controller.Tick(in, loop.t);
  EXPECT_EQ(out.status, TickStatus::kFallen);
  EXPECT_EQ(loop.controller.state(), WalkingState::kFallen);
  EXPECT_STREQ(loop.controller.state_reason(), "pelvis tilt beyond max_tilt_rad");
}

TEST(WalkingController, RejectsBadOptionsNamingTheField) {
  WalkingControllerOptions o;
  o.request_phase = 2.0;
  try {
    WalkingController c(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("request_phase"), std::string::npos);
  }
}

}  // namespace
}  // namespace footfall::control
