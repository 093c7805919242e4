// The `walking_controller` component (motion host, paper Sec. VI): each RobotState, on the
// zero-copy inline path, runs one control tick and answers with a JointCommand in the same
// call; plans from the planner are queued to the tick through a mailbox (the controller
// is single-threaded); footstep requests go out during single support; ControllerStatus
// reports state, CoM and ZMP against their references, plan counts and loop health.
#include <fmt/format.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include "footfall/control/goal_steering.hpp"
#include "footfall/control/plan_gate.hpp"
#include "footfall/control/walking_controller.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/diagnostics.hpp"

namespace footfall::control {

namespace mc = footfall::msg_conversion;
using runtime::QosProfile;

namespace {

Wrench ToWrench(const geometry_msgs::msg::Wrench& w) {
  Wrench out;
  out.force = mc::FromMsg(w.force());
  out.torque = mc::FromMsg(w.torque());
  return out;
}

footfall::msg::Footstep ToStepMsg(const Footstep& s, const Eigen::Isometry3d& frame_inv) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = YawRotation(s.pose.yaw);
  T.translation() = s.pose.position;
  footfall::msg::Footstep m;
  m.side(static_cast<std::uint8_t>(s.side));
  m.pose(mc::ToPoseMsg(frame_inv * T));
  m.single_support_s(s.single_support_s);
  m.double_support_s(s.double_support_s);
  m.swing_height(s.swing_height);
  m.region_id(-1);
  return m;
}

}  // namespace

class WalkingControllerComponent : public runtime::Component {
 public:
  explicit WalkingControllerComponent(const runtime::ComponentOptions& options) : Component(options) {
    WalkingControllerOptions o;
    o.preview.com_height = declare_parameter<double>("com_height", o.preview.com_height, {"LIPM CoM height, m", 0.3, 1.5});
    o.preview.horizon_s = declare_parameter<double>("preview_horizon_s", o.preview.horizon_s, {"preview horizon, s", 0.2, 5.0});
    // Every stabiliser gain (paper Sec. VI-B) under its field name, with the range the
    // Stabiliser enforces: a bad value is a launch-config error, not a clamp at run time.
    VisitGains(&o.stabiliser, [this](const char* name, double& field, double lo, double hi, const char* what) {
      field = declare_parameter<double>(name, field, {what, lo, hi});
    });
    o.swing_zmp_gain = declare_parameter<double>("swing_zmp_gain", o.swing_zmp_gain,
                                                 {"swing-leg ZMP compensation, s^2 (0 = off)", 0.0, 0.02});
    o.request_phase = declare_parameter<double>("request_phase", o.request_phase,
                                                {"fraction of single support at which the next plan is requested", 0.0, 0.9});
    o.request_pose_lag_s = declare_parameter<double>(
        "request_pose_lag_s", o.request_pose_lag_s,
        {"a request's poses and stamp are of this long ago, an instant the VIO has sampled, s (0 = now)", 0.0, 0.06});
    o.buffer.max_landing_change_m =
        declare_parameter<double>("max_landing_change_m", o.buffer.max_landing_change_m, {"mid-swing landing change bound, m", 0.0, 2.0});
    o.buffer.min_swing_time_left_s =
        declare_parameter<double>("min_swing_time_left_s", o.buffer.min_swing_time_left_s, {"least swing time left for a change, s", 0.0, 1.0});
    o.buffer.first_swing_side = declare_parameter<std::string>("first_swing_side", "left",
                                                               {"foot that swings first from standing", {}, {}, {"left", "right"}}) == "left"
                                    ? Side::kLeft
                                    : Side::kRight;
    o.planner_timeout_s = declare_parameter<double>("planner_timeout_s", o.planner_timeout_s, {"stop after a request unanswered this long, s", 0.0, 60.0});
    PlanGateOptions g;
    g.max_plan_age_s = declare_parameter<double>("max_plan_age_s", g.max_plan_age_s, {"plans stamped longer ago are stale, s", 0.01, 10.0});
    g.max_future_s = declare_parameter<double>("max_plan_future_s", g.max_future_s,
                                               {"plans stamped further ahead mean the clocks disagree, s", 0.0, 1.0});
    g.max_map_age_s = declare_parameter<double>("max_map_age_s", g.max_map_age_s, {"plans built on older maps are refused, s", 0.01, 10.0});
    g.rebind_after_s = declare_parameter<double>("planner_rebind_after_s", g.rebind_after_s,
                                                 {"another plan writer may take over after the planner was silent this long, s", 0.05, 60.0});
    gate_ = std::make_unique<PlanGate>(g);
    max_clock_offset_s_ = declare_parameter<double>(
        "max_clock_offset_s", 0.05, {"on wall time, plans from a host whose clock is further off are refused, s", 1e-4, 10.0});
    on_sim_time_ = context().sim_clock() != nullptr;
    max_step_tilt_rad_ = declare_parameter<double>("max_step_tilt_rad", 0.05,
                                                   {"a step's rotation must be a yaw about the stance sole's normal within this, rad", 1e-4, 0.5});
    o.max_landed_mismatch_m = declare_parameter<double>(
        "max_landed_mismatch_m", o.max_landed_mismatch_m, {"a landed plan step this far from where the foot stands refuses the plan, m", 0.005, 0.5});
    walk_speed_ = declare_parameter<double>("walk_speed", 0.3, {"commanded forward speed, m/s", -0.5, 1.0});
    hold_heading_ = declare_parameter<bool>("hold_heading", true);
    start_after_s_ = declare_parameter<double>("start_after_s", 1.5, {"stand this long before walking, s", 0.0, 60.0});
    stop_at_x_ = declare_parameter<double>("stop_after_distance_m", 0.0, {"stop walking after this distance, m (0 = never)", 0.0, 1000.0});
    const double status_rate = declare_parameter<double>("status_rate_hz", 50.0, {"ControllerStatus rate", 1.0, 500.0});
    max_state_gap_s_ = declare_parameter<double>("max_state_gap_s", 0.02, {"RobotState gap that counts as a dropout, s", 0.001, 1.0});
    controller_ = std::make_unique<WalkingController>(o);  // throws naming a bad option
    diagnostics();  // on /diagnostics from the start
    status_every_ = std::max(1, static_cast<int>(std::lround(1.0 / (status_rate * o.preview.dt))));

    // Published from the control tick (the robot's real-time thread when free-running):
    // other processes get them from the topics' sender threads, the tick never waits on DDS.
    constexpr auto kOffThread = DdsSend::kOffThread;
    command_pub_ = create_publisher<footfall::msg::JointCommand>("/robot/command", QosProfile::BestEffort(1), 8, kOffThread);
    request_pub_ = create_publisher<footfall::msg::FootstepRequest>("/planning/request", QosProfile::Reliable(4), 8, kOffThread);
    status_pub_ = create_publisher<footfall::msg::ControllerStatus>("/controller/status", QosProfile::Reliable(1), 8, kOffThread);
    // Every pooled request sized now (the IDL's bound: 8 buffered steps), so the tick never
    // grows one (consecutive Borrows hand out each slot once).
    for (int k = 0; k < 8; ++k) request_pub_->Borrow()->buffered().reserve(8);
    state_sub_ = create_subscription<footfall::msg::RobotState>(
        "/robot/state", QosProfile::BestEffort(1),
        [this](const std::shared_ptr<const footfall::msg::RobotState>& s) { OnState(*s); }, {runtime::Delivery::kInline});
    plan_sub_ = create_subscription<footfall::msg::FootstepPlan>(
        "/planning/footsteps", QosProfile::Reliable(4),
        [this](const std::shared_ptr<const footfall::msg::FootstepPlan>& p, const runtime::MessageInfo& info) {
          WriterId w;
          w.bytes = info.publisher_guid;
          if (info.from_dds) NoteClockOffset(info);
          OnPlan(*p, w);
        });
    // Loop health for ControllerStatus, gathered once a second off the control path: this
    // tick's compute time, and the lateness and misses of the loop that drives it (the
    // robot's, when it runs in this process).
    health_timer_ = create_wall_timer(1.0, [this] { GatherLoopHealth(); });
    walk_sub_ = create_subscription<footfall::msg::WalkCommand>(
        "/controller/walk", QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::WalkCommand>& w) { OnWalk(*w); });
    goal_tolerance_m_ = declare_parameter<double>("goal_tolerance_m", 0.1, {"a goal pose this near is reached: stop, m", 0.01, 5.0});
    steering_options_.max_heading_error_rad = declare_parameter<double>(
        "max_heading_error_rad", steering_options_.max_heading_error_rad,
        {"steering toward a goal: the commanded direction turns at most this far from the base's heading, rad", 0.05, 1.6});
    steering_options_.min_turn_radius_m = declare_parameter<double>(
        "min_turn_radius_m", steering_options_.min_turn_radius_m,
        {"steering toward a goal: the tightest arc walked; a goal inside it is walked on from until it can be turned onto, m", 0.1, 10.0});
    steering_options_.resume_margin = declare_parameter<double>(
        "turn_resume_margin", steering_options_.resume_margin,
        {"steering toward a goal: after walking on, the turn resumes once an arc this many times min_turn_radius_m reaches the goal", 1.0, 3.0});
    goal_sub_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "/goal_pose", QosProfile::Latched(),
        [this](const std::shared_ptr<const geometry_msgs::msg::PoseStamped>& g) { OnGoal(*g); });
  }

  const WalkingController& controller() const { return *controller_; }

 private:
  // A plan converted and checked off the control thread, handed over through the mailbox.
  struct PendingPlan {
    std::uint32_t seq = 0, revision = 0;
    int n = 0;
    std::array<Footstep, 8> steps{};
  };
  static constexpr int kMailboxSlots = 4;

  // Refuses what the controller must never act on, before it can take a mailbox slot: a
  // plan that fails here cannot push a good one out. Every refusal is counted and said.
  void OnPlan(const footfall::msg::FootstepPlan& p, const WriterId& writer) {
    auto refuse = [&](const std::string& why) {
      plans_refused_.fetch_add(1, std::memory_order_relaxed);
      diagnostics().Reject("plan", why);
      if (plan_log_.Allow(state_time_.load(std::memory_order_acquire)))
        logger()->warn("plan for request {} rev {} refused: {} ({} refused so far)", p.request_seq(), p.revision(), why,
                       plans_refused_.load());
      std::lock_guard<std::mutex> lock(reason_mutex_);
      last_refusal_ = why;
    };
    PlanHeader h;
    h.request_seq = p.request_seq();
    h.revision = p.revision();
    h.ok = p.status() == 0;
    h.writer = writer;
    h.stamp_s = mc::FromTimeMsg(p.header().stamp());
    h.map_stamp_s = mc::FromTimeMsg(p.map_stamp());
    // On wall time, stamps of two hosts compare only with synchronised clocks.
    if (!on_sim_time_) {
      const double off = ClockOffset();
      if (std::isfinite(off) && std::abs(off) > max_clock_offset_s_)
        // off = reception - source: negative when the planner's clock runs ahead.
        return refuse(fmt::format("the planner's clock is {:.3f} s {} this host's (limit {:.3f} s): sync the two hosts "
                                  "(chrony or PTP, docs/running_graphs.md)",
                                  std::abs(off), off < 0 ? "ahead of" : "behind", max_clock_offset_s_));
    }
    GateResult g;
    {
      std::lock_guard<std::mutex> lock(mailbox_mutex_);
      NoteRequests();
      g = gate_->Check(h, state_time_.load(std::memory_order_acquire));
    }
    if (g.verdict == GateResult::kIgnore) {
      plans_ignored_.fetch_add(1, std::memory_order_relaxed);
      diagnostics().Count("plans_ignored");
      logger()->debug("plan ignored: {}", g.why.reason);
      return;
    }
    if (g.verdict == GateResult::kRefuse) {
      if (g.foreign && gate_->foreign_plans() == 1)
        logger()->error("a second writer publishes plans on {}: configuration error, its plans are refused", plan_sub_->topic());
      return refuse(g.why.reason);
    }
    // The bound planner answered in order and in time, usable or not: it is alive.
    planner_answers_.fetch_add(1, std::memory_order_release);
    if (p.status() != 0) {
      {
        std::lock_guard<std::mutex> lock(mailbox_mutex_);
        gate_->Commit(h, state_time_.load(std::memory_order_acquire));
      }
      ++plans_failed_;
      diagnostics().Count("plans_failed");
      logger()->warn("plan for request {} not usable: {} ({})", p.request_seq(),
                     p.status() == 1 ? "no feasible plan" : "rejected", p.reason());
      return;
    }
    if (p.header().frame_id() != "stance_foot")
      return refuse(fmt::format("frame '{}' (stance_foot expected)", p.header().frame_id()));
    if (p.steps().empty()) return refuse("status OK with no steps");
    if (p.steps().size() > 8) return refuse(fmt::format("{} steps (at most 8)", p.steps().size()));
    PendingPlan pending;
    pending.seq = p.request_seq();
    pending.revision = p.revision();
    pending.n = static_cast<int>(p.steps().size());
    for (int i = 0; i < pending.n; ++i) {
      const auto& s = p.steps()[static_cast<std::size_t>(i)];
      const auto& q = s.pose().orientation();
      const double qn = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
      if (!mc::IsFinite(s.pose().position()) || !std::isfinite(qn)) return refuse(fmt::format("step {} has a non-finite pose", i));
      if (std::abs(qn - 1.0) >= 2e-3) return refuse(fmt::format("step {} quaternion has norm {:.4f} (unit expected)", i, qn));
      if (s.side() > 1) return refuse(fmt::format("step {} side {} (0 left, 1 right)", i, s.side()));
      if (!std::isfinite(s.single_support_s()) || !std::isfinite(s.double_support_s()) || !std::isfinite(s.swing_height()))
        return refuse(fmt::format("step {} has a non-finite timing or swing height", i));
      const Eigen::Isometry3d T = mc::FromMsg(s.pose());
      // Feet are kept level (types.hpp): a step may only turn about the stance sole's normal.
      const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0));
      if (tilt > max_step_tilt_rad_)
        return refuse(fmt::format("step {} is tilted {:.3f} rad from the stance sole's normal (a yaw within {:.3f} rad expected)", i,
                                  tilt, max_step_tilt_rad_));
      Footstep& f = pending.steps[static_cast<std::size_t>(i)];
      f.side = s.side() == 0 ? Side::kLeft : Side::kRight;
      f.pose.position = T.translation();
      f.pose.yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
      f.single_support_s = s.single_support_s();
      f.double_support_s = s.double_support_s();
      f.swing_height = s.swing_height();
    }
    if (g.first_bind || g.rebound) {
      char id[48];
      logger()->info("planner {}: writer {} answers request {}", g.first_bind ? "bound" : "changed (the old one was silent)",
                     writer.Format(id), p.request_seq());
    }
    std::lock_guard<std::mutex> lock(mailbox_mutex_);
    gate_->Commit(h, state_time_.load(std::memory_order_acquire));
    if (mailbox_count_ == kMailboxSlots) {
      // The control thread has not taken the oldest: the newer plan supersedes it.
      mailbox_head_ = (mailbox_head_ + 1) % kMailboxSlots;
      --mailbox_count_;
      plans_ignored_.fetch_add(1, std::memory_order_relaxed);
    }
    mailbox_[(mailbox_head_ + mailbox_count_) % kMailboxSlots] = pending;
    ++mailbox_count_;
  }

  // The planner's host clock against this one, from DDS source timestamps against
  // reception: reception - source = offset + transport latency, so the smallest over the
  // last 2 s of plans is the offset plus the smallest latency (tens of us on a LAN).
  // Staleness checks compare stamps made on two machines; on simulated time /clock is
  // the one clock and this is only reported, on wall time a large offset stops walking.
  void NoteClockOffset(const runtime::MessageInfo& info) {
    if (info.source_timestamp_ns == 0 || info.reception_timestamp_ns == 0) return;
    const double d = 1e-9 * static_cast<double>(info.reception_timestamp_ns - info.source_timestamp_ns);
    const double t = 1e-9 * static_cast<double>(info.reception_timestamp_ns);
    std::lock_guard<std::mutex> lock(offset_mutex_);
    if (t - offset_window_start_ > 2.0) {
      offset_s_ = offset_window_min_;
      offset_window_min_ = d;
      offset_window_start_ = t;
    } else {
      offset_window_min_ = std::min(offset_window_min_, d);
    }
    if (!std::isfinite(offset_s_)) offset_s_ = offset_window_min_;
  }
  double ClockOffset() {
    std::lock_guard<std::mutex> lock(offset_mutex_);
    return offset_s_;
  }

  // A goal pose (Nav2's /goal_pose): where to walk, x-y in the robot's start frame ("start":
  // x forward, y left of where the controller started). Walking then steers toward it.
  void OnGoal(const geometry_msgs::msg::PoseStamped& g) {
    const auto& p = g.pose().position();
    std::string why;
    if (g.header().frame_id() != "start") why = fmt::format("frame '{}' ('start' expected)", g.header().frame_id());
    else if (!std::isfinite(p.x()) || !std::isfinite(p.y())) why = "position is not finite";
    else if (std::hypot(p.x(), p.y()) > 1000.0) why = fmt::format("({:.1f}, {:.1f}) m is more than 1 km away", p.x(), p.y());
    if (!why.empty()) {
      diagnostics().Reject("goal", why);
      logger()->warn("goal pose refused: {}", why);
      return;
    }
    logger()->info("goal ({:.2f}, {:.2f}) m from the start: steering toward it", p.x(), p.y());
    std::lock_guard<std::mutex> lock(mailbox_mutex_);
    goal_start_ = Eigen::Vector2d(p.x(), p.y());
    goal_set_ = true;
  }

  void OnWalk(const footfall::msg::WalkCommand& w) {
    std::lock_guard<std::mutex> lock(mailbox_mutex_);
    if (w.stop()) {
      stop_requested_ = true;
    } else if (std::isfinite(w.velocity().x()) && std::isfinite(w.velocity().y()) && std::isfinite(w.velocity().z())) {
      walk_command_ = mc::FromMsg(w.velocity());
      walk_command_set_ = true;
    } else {
      diagnostics().Reject("walk_command", "velocity has NaN");
      logger()->warn("WalkCommand with NaN refused");
    }
  }

  // A RobotState the controller cannot take (wrong frame, time not moving forward) is
  // answered with a hold of the last targets: the robot waits for an answer every period.
  void HoldOn(const footfall::msg::RobotState& s, const char* what) {
    ++states_refused_;
    diagnostics().Reject("robot_state", what);
    if (states_refused_ == 1 || states_refused_ % 1000 == 0)
      logger()->warn("RobotState refused: {} ({} so far); holding", what, states_refused_);
    auto cmd = command_pub_->Borrow();
    cmd->header().stamp(s.header().stamp());
    cmd->tick(s.tick());
    cmd->mode(0);
    for (int i = 0; i < kNumJoints; ++i) {
      cmd->position()[static_cast<std::size_t>(i)] = last_position_[static_cast<std::size_t>(i)];
      cmd->velocity()[static_cast<std::size_t>(i)] = 0.0;
      cmd->torque()[static_cast<std::size_t>(i)] = 0.0;
    }
    command_pub_->Publish(std::move(cmd));
  }

  void OnState(const footfall::msg::RobotState& s) {
    const double t = mc::FromTimeMsg(s.header().stamp());
    if (s.header().frame_id() != "pelvis") return HoldOn(s, "frame is not 'pelvis'");
    if (!std::isfinite(t) || (has_last_t_ && t < last_t_)) return HoldOn(s, "stamp is older than the last state's");
    if (has_last_t_ && t - last_t_ > max_state_gap_s_) ++state_gaps_;
    has_last_t_ = true;
    last_t_ = t;
    SensorInput in;
    for (int i = 0; i < kNumJoints; ++i) {
      in.q[i] = s.joint_position()[static_cast<std::size_t>(i)];
      in.dq[i] = s.joint_velocity()[static_cast<std::size_t>(i)];
    }
    in.imu_orientation = mc::FromMsg(s.imu_orientation());
    in.imu_angular_velocity = mc::FromMsg(s.imu_angular_velocity());
    in.imu_linear_acceleration = mc::FromMsg(s.imu_linear_acceleration());
    in.wrench[0] = ToWrench(s.left_ankle_wrench());
    in.wrench[1] = ToWrench(s.right_ankle_wrench());

    state_time_.store(t, std::memory_order_release);
    ApplyMailbox(t);
    // A NaN or zero IMU quaternion (Tick holds on it) must not become the held heading or
    // the walk command: the last good yaw stands in for it.
    if (in.imu_orientation.coeffs().allFinite() && in.imu_orientation.norm() > 0.5) {
      const Eigen::Matrix3d R = in.imu_orientation.normalized().toRotationMatrix();
      current_yaw_ = std::atan2(R(1, 0), R(0, 0));
    }
    const double yaw = current_yaw_;
    if (!walking_started_ && t >= start_after_s_ && walk_speed_ != 0.0) {
      command_ = Eigen::Vector3d(walk_speed_, 0, 0);
      heading_ = yaw;
      walking_started_ = true;
      commanding_ = true;
    }
    if (commanding_ && steering_ && ticks_ > 0) SteerTowardGoal(t, yaw);
    if (commanding_) {
      // The command is in the heading the robot had when it started (the course's
      // direction), or toward the goal, rotated into the base frame: a base that has
      // yawed is steered back instead of walking off along its new "forward".
      const double d = hold_heading_ || steering_ ? WrapPi(heading_ - yaw) : 0.0;
      controller_->SetWalkCommand(Eigen::Vector3d(std::cos(d) * command_.x() - std::sin(d) * command_.y(),
                                                  std::sin(d) * command_.x() + std::cos(d) * command_.y(), command_.z()));
    }
    if (stop_at_x_ > 0 && !stopped_for_distance_ && controller_->signals().com.x() - start_x_ > stop_at_x_) {
      commanding_ = false;
      controller_->SetWalkCommand(Eigen::Vector3d::Zero());
      controller_->RequestStop(t);
      stopped_for_distance_ = true;
      logger()->info("stopping at {:.2f} s, {:.2f} m from the start (stop_after_distance_m {:.2f}); buffer {} step(s)", t,
                     controller_->signals().com.x() - start_x_, stop_at_x_, controller_->buffer().size());
    }
    const auto tick_start = std::chrono::steady_clock::now();
    const JointTargets out = controller_->Tick(in, t);  // validates the input itself (kBadInput)
    tick_time_.Record(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - tick_start).count());
    if (ticks_ == 0) {
      start_x_ = controller_->signals().com.x();
      start_xy_ = controller_->signals().com.head<2>();
      start_yaw_ = yaw;
    }
    ++ticks_;

    auto cmd = command_pub_->Borrow();
    cmd->header().stamp(s.header().stamp());
    cmd->tick(s.tick());
    // The robot never acts on garbage: bad input or a fault holds, a fall goes limp.
    cmd->mode(out.status == TickStatus::kBadInput || out.status == TickStatus::kFault ? 0
              : out.status == TickStatus::kFallen                                    ? 2
                                                                                     : 1);
    for (int i = 0; i < kNumJoints; ++i) {
      cmd->position()[static_cast<std::size_t>(i)] = out.position[static_cast<std::size_t>(i)];
      last_position_[static_cast<std::size_t>(i)] = out.position[static_cast<std::size_t>(i)];
      cmd->velocity()[static_cast<std::size_t>(i)] = out.velocity[static_cast<std::size_t>(i)];
      cmd->torque()[static_cast<std::size_t>(i)] = 0.0;
    }
    command_pub_->Publish(std::move(cmd));

    ReportPlannerState(t);
    if (controller_->FootstepRequestNeeded(t)) {
      const FootstepRequestInfo info = controller_->MakeFootstepRequest(t);
      request_times_[info.seq % request_times_.size()].store(t, std::memory_order_relaxed);
      newest_request_.store(info.seq, std::memory_order_release);
      PublishRequest(info);
    }
    if (ticks_ % static_cast<std::uint64_t>(status_every_) == 0) PublishStatus(t, s);
  }

  void ApplyMailbox(double t) {
    std::array<PendingPlan, kMailboxSlots>& plans = taken_;  // a member: nothing built per tick
    int n_plans = 0;
    bool stop = false, walk = false;
    Eigen::Vector3d walk_cmd;
    {
      std::unique_lock<std::mutex> lock(mailbox_mutex_, std::try_to_lock);
      if (!lock.owns_lock()) return;  // a plan is being written: take it next tick
      for (; mailbox_count_ > 0; --mailbox_count_, mailbox_head_ = (mailbox_head_ + 1) % kMailboxSlots)
        plans[static_cast<std::size_t>(n_plans++)] = mailbox_[static_cast<std::size_t>(mailbox_head_)];
      stop = stop_requested_;
      stop_requested_ = false;
      walk = walk_command_set_;
      walk_command_set_ = false;
      walk_cmd = walk_command_;
      if (goal_set_) {
        goal_set_ = false;
        steer_goal_ = goal_start_;
        steering_ = true;
        goal_reached_ = false;
      }
    }
    if (walk) {
      if (!commanding_) heading_ = current_yaw_;
      command_ = walk_cmd;
      commanding_ = true;
      walking_started_ = true;
    }
    if (stop) {
      commanding_ = false;
      controller_->SetWalkCommand(Eigen::Vector3d::Zero());
      controller_->RequestStop(t);
      walking_started_ = true;  // do not restart on the timer
    }
    const std::uint64_t answers = planner_answers_.load(std::memory_order_acquire);
    if (answers != answers_seen_) {
      answers_seen_ = answers;
      controller_->PlannerAnswered();
    }
    // In the order they came: each is checked against the buffer as the one before left it.
    for (int i = 0; i < n_plans; ++i) {
      const PendingPlan& plan = plans[static_cast<std::size_t>(i)];
      const ChangeResult r = controller_->SetPlanFromRequest(plan.seq, plan.steps.data(), plan.n, t);
      if (r.accepted) {
        diagnostics().Count("plans_accepted");
        continue;
      }
      diagnostics().Reject("plan", r.reason);
      if (apply_log_.Allow(t)) logger()->warn("plan {} rev {} refused: {}", plan.seq, plan.revision, r.reason);
      std::unique_lock<std::mutex> lock(reason_mutex_, std::try_to_lock);
      if (lock.owns_lock()) last_refusal_ = r.reason;
    }
  }

  static double WrapPi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

  // Heads for the goal (control::SteerTowardGoal: turned at most max_heading_error_rad from
  // the base's heading, or straight on while the goal is inside the turning circle). Within
  // goal_tolerance_m it stops, once.
  void SteerTowardGoal(double t, double yaw) {
    const double c = std::cos(start_yaw_), sn = std::sin(start_yaw_);
    const Eigen::Vector2d goal = start_xy_ + Eigen::Vector2d(c * steer_goal_.x() - sn * steer_goal_.y(), sn * steer_goal_.x() + c * steer_goal_.y());
    const Eigen::Vector2d to = goal - controller_->signals().com.head<2>();
    if (to.norm() < goal_tolerance_m_) {
      if (!goal_reached_) {
        goal_reached_ = true;
        commanding_ = false;
        controller_->SetWalkCommand(Eigen::Vector3d::Zero());
        controller_->RequestStop(t);
        logger()->info("goal reached at {:.2f} s ({:.2f} m away): stopping", t, to.norm());
      }
      return;
    }
    const control::SteeringCommand steer = control::SteerTowardGoal(yaw, to, steering_options_, steering_mode_);
    heading_ = steer.heading;
    if (steer.mode != steering_mode_) {
      steering_mode_ = steer.mode;
      logger()->info("goal {:.2f} m away at {:.2f} rad from the heading: {}", to.norm(), steer.bearing_error,
                     steer.mode == control::SteeringMode::kWalkOn ? "inside the turning circle, walking on until it can be turned onto"
                                                              : "turning onto it while walking");
    }
  }

  // One line when the planner is lost and one when it is back (control thread, rare).
  void ReportPlannerState(double t) {
    const bool lost = controller_->planner_lost();
    if (lost == reported_lost_) return;
    reported_lost_ = lost;
    if (lost) {
      planner_lost_count_.fetch_add(1, std::memory_order_relaxed);
      diagnostics().SetError("planner lost: no plan accepted for planner_timeout_s; standing in double support");
      logger()->warn("planner lost at {:.2f} s: no plan accepted for {:.1f} s since request {}; {}", t,
                     controller_->options().planner_timeout_s, controller_->newest_request_seq(),
                     controller_->buffer().empty() ? "standing in double support" : "finishing the swinging step, then standing");
    } else {
      diagnostics().ClearError();
      logger()->info("planner back at {:.2f} s: a plan was accepted, walking on", t);
    }
  }

  // Tells the gate of the requests made since it last heard (under mailbox_mutex_). Eight
  // requests take seconds; the ring is only overwritten after that many.
  void NoteRequests() {
    const std::uint32_t newest = newest_request_.load(std::memory_order_acquire);
    const auto kept = static_cast<std::uint32_t>(request_times_.size());
    std::uint32_t first = gate_->newest_request() + 1;
    if (newest >= kept && first < newest - (kept - 1)) first = newest - (kept - 1);
    for (std::uint32_t seq = first; seq != 0 && seq <= newest; ++seq)
      gate_->NoteRequest(seq, request_times_[seq % kept].load(std::memory_order_relaxed));
  }

  void PublishRequest(const FootstepRequestInfo& info) {
    auto r = request_pub_->Borrow();
    // The instant the request's poses describe (request_pose_lag_s before the state).
    r->header().stamp(mc::ToTimeMsg(info.stamp));
    r->header().frame_id() = "base_level";
    r->seq(info.seq);
    // FootstepRequestInfo poses are already in the levelled base frame.
    const Eigen::Isometry3d id = Eigen::Isometry3d::Identity();
    r->stance(ToStepMsg(info.stance, id));
    r->swing_target(ToStepMsg(info.swing_target, id));
    r->buffered().clear();
    for (int i = 0; i < info.buffered_count && i < 8; ++i) r->buffered().push_back(ToStepMsg(info.buffered[static_cast<std::size_t>(i)], id));
    r->command(mc::ToVector3Msg(info.command));
    r->time_to_touchdown_s(info.time_to_touchdown_s);
    r->max_steps(0);
    request_pub_->Publish(std::move(r));
  }

  void PublishStatus(double t, const footfall::msg::RobotState& s) {
    const ControllerSignals& sig = controller_->signals();
    auto st = status_pub_->Borrow();
    st->header().stamp(s.header().stamp());
    // Assigned in place: a pooled message keeps its strings' storage, so the real-time tick
    // allocates nothing (a std::string made from "controller_world" would: 16 chars).
    st->header().frame_id() = "controller_world";
    st->state(static_cast<std::uint8_t>(controller_->state()));
    st->state_name() = Name(controller_->state());
    st->step_index(static_cast<std::uint32_t>(sig.completed_steps));
    const bool swinging = controller_->buffer().swinging(t);
    st->phase(swinging ? 1 : 0);
    st->swing_side(swinging ? static_cast<std::int8_t>(sig.swing_side) : -1);
    st->phase_elapsed_s(swinging ? t - controller_->buffer().step_start_time(0) : 0.0);
    st->phase_duration_s(swinging ? controller_->buffer().step(0).single_support_s : 0.0);
    st->com(mc::ToPointMsg(sig.com));
    st->com_ref(mc::ToPointMsg(sig.com_ref));
    st->zmp(mc::ToPointMsg({sig.zmp.x(), sig.zmp.y(), 0.0}));
    st->zmp_ref(mc::ToPointMsg({sig.zmp_ref.x(), sig.zmp_ref.y(), 0.0}));
    st->plans_accepted(controller_->plans_accepted());
    // Every refusal, wherever it was made: by the gate and the checks in OnPlan, or by the
    // controller against its buffer.
    st->plans_rejected(controller_->plans_rejected() + static_cast<std::uint32_t>(plans_refused_.load()));
    st->plans_ignored(static_cast<std::uint32_t>(plans_ignored_.load()));
    st->plans_failed(static_cast<std::uint32_t>(plans_failed_.load()));
    {
      // The control thread never waits here: a refusal being written shows next time.
      std::unique_lock<std::mutex> lock(reason_mutex_, std::try_to_lock);
      if (lock.owns_lock()) last_refusal_shown_ = last_refusal_;
    }
    st->last_rejection() = last_refusal_shown_;
    st->planner_lost(controller_->planner_lost());
    st->planner_lost_count(static_cast<std::uint32_t>(planner_lost_count_.load()));
    {
      std::unique_lock<std::mutex> lock(mailbox_mutex_, std::try_to_lock);
      if (lock.owns_lock()) {
        silence_s_ = gate_->silence_s(t);
        foreign_plans_ = gate_->foreign_plans();
        char id[48];
        if (gate_->bound()) planner_id_ = gate_->planner().Format(id);
      }
    }
    st->planner_silence_s(std::isfinite(silence_s_) ? silence_s_ : -1.0);
    st->planner_writer() = planner_id_;
    {
      std::unique_lock<std::mutex> lock(offset_mutex_, std::try_to_lock);
      if (lock.owns_lock()) offset_shown_ = offset_s_;
    }
    st->planner_clock_offset_ms(std::isfinite(offset_shown_) ? offset_shown_ * 1e3 : 0.0);
    st->foreign_plans(foreign_plans_);
    st->swing_retargets(controller_->swing_retargets());
    st->last_swing_retarget_s(controller_->last_swing_retarget_s());
    st->ticks(ticks_);
    // On the inline path a late tick is a late RobotState: the driving loop's misses, or
    // gaps in the state stream when that loop is in another process.
    st->deadline_misses(loop_misses_.load() > 0 ? loop_misses_.load() : state_gaps_);
    st->tick_time_p99_us(tick_p99_us_.load());
    st->lateness_p99_us(lateness_p99_us_.load());
    st->lateness_max_us(lateness_max_us_.load());
    status_pub_->Publish(std::move(st));
  }

  void GatherLoopHealth() {
    CountPlansRefusedOnTheWire();
    tick_p99_us_.store(tick_time_.QuantileUs(0.99));
    for (const auto& l : context().AllLoopStats()) {
      lateness_p99_us_.store(l.lateness_p99_us);
      lateness_max_us_.store(l.lateness_max_us);
      loop_misses_.store(l.deadline_misses);
      break;  // the motion host runs one loop: the robot's (or the hardware driver's)
    }
  }

  // Plans the DDS layer refused before they reached OnPlan (a sequence over the IDL's
  // bound of 8 steps) are refusals too: counted and said like the others.
  void CountPlansRefusedOnTheWire() {
    runtime::DdsParticipant* dds = context().dds();
    if (dds == nullptr) return;
    std::string why;
    const std::uint64_t n = dds->samples_over_bound(runtime::MessageTraits<footfall::msg::FootstepPlan>::kDdsTypeName, &why);
    if (n <= wire_refused_seen_) return;
    const std::uint64_t fresh = n - wire_refused_seen_;
    wire_refused_seen_ = n;
    plans_refused_.fetch_add(fresh, std::memory_order_relaxed);
    const std::string reason = "refused on arrival: " + why;
    for (std::uint64_t k = 0; k < fresh; ++k) diagnostics().Reject("plan", reason);
    logger()->warn("plan {} ({} so far)", reason, n);
    std::lock_guard<std::mutex> lock(reason_mutex_);
    last_refusal_ = reason;
  }

  std::unique_ptr<WalkingController> controller_;
  std::uint64_t wire_refused_seen_ = 0;  // health timer only
  runtime::LatencyHistogram tick_time_;
  std::atomic<double> tick_p99_us_{0.0}, lateness_p99_us_{0.0}, lateness_max_us_{0.0};
  std::atomic<std::uint64_t> loop_misses_{0};
  std::unique_ptr<runtime::Timer> health_timer_;
  double walk_speed_ = 0.3, start_after_s_ = 1.5, stop_at_x_ = 0.0, start_x_ = 0.0;
  double max_state_gap_s_ = 0.02, last_t_ = 0.0;
  bool has_last_t_ = false, walking_started_ = false, stopped_for_distance_ = false;
  bool hold_heading_ = true, commanding_ = false;
  double heading_ = 0.0, current_yaw_ = 0.0;  // rad, the held heading and the base's yaw now
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();  // vx, vy, yaw rate in the held heading
  int status_every_ = 10;
  std::uint64_t ticks_ = 0, state_gaps_ = 0, states_refused_ = 0;
  std::array<double, kNumJoints> last_position_{};
  std::atomic<std::uint64_t> plans_failed_{0};
  // A log line per refusal kind would flood under a bad sender: at most a few a second.
  struct RateLimit {
    double last = -1e300;
    int burst = 0;
    bool Allow(double t) {
      if (t - last > 1.0) { last = t; burst = 0; }
      return ++burst <= 3;
    }
  };
  std::mutex mailbox_mutex_;  // the mailbox and the gate
  std::unique_ptr<PlanGate> gate_;
  std::array<PendingPlan, kMailboxSlots> mailbox_{};
  std::array<PendingPlan, kMailboxSlots> taken_{};  // the control thread's copy of what it took
  int mailbox_head_ = 0, mailbox_count_ = 0;
  std::atomic<double> state_time_{0.0};
  std::atomic<std::uint32_t> newest_request_{0};
  // When each of the last requests was made (by seq % 8), for the gate's silence: written
  // by the control thread before newest_request_, read after it (no lock on that thread).
  std::array<std::atomic<double>, 8> request_times_{};
  std::atomic<std::uint64_t> plans_refused_{0}, plans_ignored_{0}, planner_lost_count_{0};
  std::atomic<std::uint64_t> planner_answers_{0};  // answers of the bound planner (DDS thread)
  std::uint64_t answers_seen_ = 0;                 // control thread
  std::mutex reason_mutex_;
  std::string last_refusal_;
  std::string last_refusal_shown_;
  RateLimit plan_log_, apply_log_;  // OnPlan's thread, the control thread
  bool reported_lost_ = false;
  double max_step_tilt_rad_ = 0.05;
  double silence_s_ = -1.0;
  std::uint32_t foreign_plans_ = 0;
  std::string planner_id_;
  std::mutex offset_mutex_;
  double offset_s_ = std::numeric_limits<double>::quiet_NaN(), offset_window_min_ = std::numeric_limits<double>::infinity();
  double offset_window_start_ = -1e300, offset_shown_ = std::numeric_limits<double>::quiet_NaN();
  double max_clock_offset_s_ = 0.05;
  bool on_sim_time_ = true;
  bool stop_requested_ = false, walk_command_set_ = false;
  // The goal: written by OnGoal under mailbox_mutex_, taken by the control thread.
  bool goal_set_ = false;
  Eigen::Vector2d goal_start_ = Eigen::Vector2d::Zero();
  // Control thread: the goal being walked to, in the start frame, and the start pose.
  bool steering_ = false, goal_reached_ = false;
  Eigen::Vector2d steer_goal_ = Eigen::Vector2d::Zero(), start_xy_ = Eigen::Vector2d::Zero();
  double start_yaw_ = 0.0, goal_tolerance_m_ = 0.1;
  control::GoalSteeringOptions steering_options_;
  control::SteeringMode steering_mode_ = control::SteeringMode::kArc;
  Eigen::Vector3d walk_command_ = Eigen::Vector3d::Zero();
  std::shared_ptr<runtime::Publisher<footfall::msg::JointCommand>> command_pub_;
  std::shared_ptr<runtime::Publisher<footfall::msg::FootstepRequest>> request_pub_;
  std::shared_ptr<runtime::Publisher<footfall::msg::ControllerStatus>> status_pub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::RobotState>> state_sub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::FootstepPlan>> plan_sub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::WalkCommand>> walk_sub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
};

}  // namespace footfall::control

FOOTFALL_REGISTER_COMPONENT(footfall::control::WalkingControllerComponent)
