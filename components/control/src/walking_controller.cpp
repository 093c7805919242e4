#include "footfall/control/walking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace footfall::control {
namespace {

double MeanYaw(double a, double b) { return a + 0.5 * std::remainder(b - a, 2.0 * M_PI); }

// Options as the parts need them: one control period, one CoM height, one robot.
WalkingControllerOptions Consistent(WalkingControllerOptions o) {
  o.stabiliser.com_height = o.preview.com_height;
  o.stabiliser.gravity = o.preview.gravity;
  o.stabiliser.mass = o.model.TotalMass();
  o.stabiliser.foot_length = o.model.foot_length;
  o.stabiliser.foot_width = o.model.foot_width;
  o.estimator.dt = o.preview.dt;
  o.stabiliser.velocity_cutoff_hz = o.estimator.com_velocity_cutoff_hz;
  return o;
}

const WalkingControllerOptions& Checked(const WalkingControllerOptions& o) {
  const std::string err = o.Validate();
  if (!err.empty()) throw std::invalid_argument(err);
  return o;
}

FootPose Compose(const FootPose& frame, const FootPose& rel) {
  FootPose p;
  p.position = frame.position + YawRotation(frame.yaw) * rel.position;
  p.yaw = frame.yaw + rel.yaw;
  return p;
}

FootPose Relative(const Eigen::Vector3d& origin, double yaw, const FootPose& p) {
  FootPose r;
  r.position = YawRotation(yaw).transpose() * (p.position - origin);
  r.yaw = std::remainder(p.yaw - yaw, 2.0 * M_PI);
  return r;
}

}  // namespace

const char* Name(TickStatus s) {
  switch (s) {
    case TickStatus::kOk: return "ok";
    case TickStatus::kIkLimited: return "ik_limited";
    case TickStatus::kIkUnreachable: return "ik_unreachable";
    case TickStatus::kBadInput: return "bad_input";
    case TickStatus::kFallen: return "fallen";
    case TickStatus::kFault: return "fault";
  }
  return "unknown";
}

std::string WalkingControllerOptions::Validate() const {
  std::string e = model.Validate();
  if (e.empty()) e = preview.Validate();
  if (e.empty()) e = buffer.Validate();
  if (e.empty()) e = swing.Validate();
  if (!e.empty()) return e;
  std::ostringstream s;
  if (!(std::isfinite(planner_timeout_s) && planner_timeout_s >= 0.0))
    s << "WalkingControllerOptions.planner_timeout_s must be >= 0, got " << planner_timeout_s;
  else if (!(request_phase >= 0.0 && request_phase < 1.0))
    s << "WalkingControllerOptions.request_phase must be in [0, 1), got " << request_phase;
  else if (!(standing_request_period_s > 0.0))
    s << "WalkingControllerOptions.standing_request_period_s must be > 0, got "
      << standing_request_period_s;
  else if (!(std::isfinite(request_pose_lag_s) && request_pose_lag_s >= 0.0 &&
             request_pose_lag_s <= (kRequestBaseHistoryTicks - 1) * preview.dt + 1e-12))
    s << "WalkingControllerOptions.request_pose_lag_s must be in [0, " << (kRequestBaseHistoryTicks - 1) * preview.dt
      << "] s (" << kRequestBaseHistoryTicks - 1 << " control periods), got " << request_pose_lag_s;
  else if (!(height_settle_s > 0.0))
    s << "WalkingControllerOptions.height_settle_s must be > 0, got " << height_settle_s;
  else if (!(std::isfinite(swing_zmp_gain) && swing_zmp_gain >= 0.0 && swing_zmp_gain <= 0.02))
    s << "WalkingControllerOptions.swing_zmp_gain must be in [0, 0.02] s^2, got " << swing_zmp_gain;
  else if (pelvis_iterations < 0 || pelvis_iterations > 20)
    s << "WalkingControllerOptions.pelvis_iterations must be in [0, 20], got " << pelvis_iterations;
  else if (!(std::isfinite(max_landed_mismatch_m) && max_landed_mismatch_m > 0.0))
    s << "WalkingControllerOptions.max_landed_mismatch_m must be > 0, got " << max_landed_mismatch_m;
  else if (!(std::isfinite(max_landed_mismatch_yaw_rad) && max_landed_mismatch_yaw_rad > 0.0))
    s << "WalkingControllerOptions.max_landed_mismatch_yaw_rad must be > 0, got " << max_landed_mismatch_yaw_rad;
  else if (!start_position.allFinite())
    s << "WalkingControllerOptions.start_position must be finite";
  return s.str();
}

WalkingController::WalkingController(const WalkingControllerOptions& options)
    : options_(Consistent(Checked(options))),
      buffer_(options_.buffer),
      preview_(options_.preview),
      swing_(options_.swing),
      stabiliser_(options_.stabiliser),
      estimator_(options_.model, options_.estimator),
      com_model_(options_.model),
      machine_(options_.state_machine),
      dt_(options_.preview.dt) {
  const int n = preview_.preview_steps() + 1;
  ref_x_.assign(n, 0.0);
  ref_y_.assign(n, 0.0);
  ref_z_.assign(n, 0.0);
}

void WalkingController::Reset() {
  initialised_ = false;
  has_last_ = false;
  machine_.Reset();
  stabiliser_.Reset();
  estimator_.Reset();
}

void WalkingController::Initialise(const SensorInput& in, double t) {
  // The world: gravity-aligned with the IMU's yaw, mid-feet at start_position, soles at z 0.
  FootPose rel[2];
  estimator_.SolesRelative(in, rel);
  const Eigen::Vector3d mid = 0.5 * (rel[0].position + rel[1].position);
  const Eigen::Vector3d pelvis(options_.start_position.x() - mid.x(),
                               options_.start_position.y() - mid.y(), -mid.z());
  FootPose feet[2];
  for (int i = 0; i < 2; ++i) {
    feet[i].position = pelvis + rel[i].position;
    feet[i].yaw = rel[i].yaw;
  }
  buffer_.Reset(feet[0], feet[1], t);
  estimator_.Reset();
  const bool both[2] = {true, true};
  const EstimatedState& est = estimator_.Update(in, both, feet);
  preview_.Reset(est.com.head<2>());
  stabiliser_.Reset();
  machine_.Reset();
  pelvis_ = est.pelvis;
  const double ground = mid.z() + pelvis.z();  // = 0
  height_ = Quintic(t, options_.height_settle_s, {est.com.z() - ground}, {options_.preview.com_height});
  swing_active_ = false;
  requested_this_swing_ = false;
  base_history_size_ = base_history_next_ = 0;
  ik_unreachable_ticks_ = bad_input_ticks_ = 0;
  last_plan_time_ = t;
  unanswered_since_ = -1.0;
  planner_lost_ = false;
  for (int i = 0; i < kNumJoints; ++i) {
    last_.position[i] = in.q[i];
    last_.velocity[i] = 0.0;
  }
  has_last_ = true;
  initialised_ = true;
}

JointTargets WalkingController::Hold(TickStatus status) const {
  JointTargets out = last_;
  out.velocity.fill(0.0);
  out.status = status;
  out.state = machine_.state();
  return out;
}

JointTargets WalkingController::Tick(const SensorInput& in, double t) {
  const char* bad = in.Check();
  if (bad[0] != '\0') {
    ++bad_input_ticks_;
    StateMachineInput smi;
    smi.bad_input_ticks = bad_input_ticks_;
    smi.buffer_empty = buffer_.empty();
    if (initialised_) machine_.Update(smi);
    if (!has_last_) {
      JointTargets z;
      z.status = TickStatus::kBadInput;
      return z;
    }
    return Hold(machine_.state() == WalkingState::kFault ? TickStatus::kFault : TickStatus::kBadInput);
  }
  bad_input_ticks_ = 0;
  if (!initialised_) Initialise(in, t);
  if (machine_.state() == WalkingState::kFallen) return Hold(TickStatus::kFallen);
  if (machine_.state() == WalkingState::kFault) return Hold(TickStatus::kFault);
  last_tick_time_ = t;

  // The planner went quiet (no answer of any kind): walk out the swinging step and stop in
  // double support on footholds that were planned; stay lost until a plan is taken. A
  // planner that answers without a usable plan is alive: the held steps are walked out.
  // Once: truncating again on a later tick would drop the swinging step at its touchdown
  // tick, before Advance() lands it.
  if (!planner_lost_ && options_.planner_timeout_s > 0.0 && unanswered_since_ >= 0.0 &&
      t - unanswered_since_ > options_.planner_timeout_s) {
    buffer_.Truncate(0, t);
    planner_lost_ = true;
  }

  // Step Data Buffer: landings, phase, swing start.
  const BufferEvent ev = buffer_.Advance(t);
  if (ev.landed) swing_active_ = false;
  const GaitPhase phase = buffer_.PhaseAt(t);
  if (phase == GaitPhase::kSingleSupport && !swing_active_) {
    const Footstep& s = buffer_.step(0);
    swing_.Start(buffer_.foot(s.side), s.pose, buffer_.step_start_time(0), s.single_support_s,
                 s.swing_height, s.terrain_max_z);
    swing_active_ = true;
    swing_side_ = s.side;
    requested_this_swing_ = false;
  }

  // Preview control on the reference rebuilt from the buffer (Nishiwaki and Kagami 2006).
  const int n = preview_.preview_steps() + 1;
  buffer_.FillZmpReference(t, dt_, n, ref_x_.data(), ref_y_.data(), ref_z_.data());
  const Eigen::Vector2d zmp_ref(ref_x_[0], ref_y_[0]);
  CompensateSwingZmp(t, n);
  preview_.Update(ref_x_.data(), ref_y_.data());
  const Kinematic1d h = height_.Eval(t);
  Eigen::Vector3d com_ref, com_vel_ref;
  com_ref << preview_.com(), ref_z_[0] + h.p;
  com_vel_ref << preview_.com_velocity(), (ref_z_[1] - ref_z_[0]) / dt_ + h.v;

  // Feet: supports where the buffer has them, the swing foot on its trajectory.
  bool support[2] = {true, true};
  FootPose planned[2] = {buffer_.foot(Side::kLeft), buffer_.foot(Side::kRight)};
  FootPose foot_cmd[2] = {planned[0], planned[1]};
  SwingState sw;
  if (swing_active_) {
    support[Index(swing_side_)] = false;
    sw = swing_.Eval(t);
    foot_cmd[Index(swing_side_)].position = sw.position;
    foot_cmd[Index(swing_side_)].yaw = sw.yaw;
  }

  // State estimate and stabiliser.
  const EstimatedState& est = estimator_.Update(in, support, planned);
  base_history_[static_cast<std::size_t>(base_history_next_)] = BaseOf(est, t);
  base_history_next_ = (base_history_next_ + 1) % kRequestBaseHistoryTicks;
  base_history_size_ = std::min(base_history_size_ + 1, kRequestBaseHistoryTicks);
  StabiliserInput si;
  si.com_ref = com_ref;
  si.com_vel_ref = com_vel_ref;
  si.zmp_ref = zmp_ref;
  si.com = est.com;
  si.com_vel = est.com_velocity;
  si.zmp = est.zmp_valid ? est.zmp : si.zmp_ref;
  si.support[0] = support[0];
  si.support[1] = support[1];
  si.feet[0] = planned[0];
  si.feet[1] = planned[1];
  si.wrench[0] = in.wrench[0];
  si.wrench[1] = in.wrench[1];
  si.ankle_height = options_.model.ankle_height;
  si.tilt = est.tilt;
  si.gyro = est.tilt_rate;
  const StabiliserOutput so = stabiliser_.Update(si, dt_);

  // Pelvis fix and leg IK.
  const double pelvis_yaw = MeanYaw(foot_cmd[0].yaw, foot_cmd[1].yaw);
  const Eigen::Matrix3d R_pelvis = YawRotation(pelvis_yaw);
  Eigen::Vector3d sole[2];
  for (int i = 0; i < 2; ++i) {
    sole[i] = foot_cmd[i].position;
    if (support[i]) sole[i].z() += so.leg_dz[i];
  }
  const PelvisSolution ps = com_model_.SolvePelvis(
      so.com_cmd, R_pelvis, sole[0], YawRotation(foot_cmd[0].yaw), sole[1],
      YawRotation(foot_cmd[1].yaw), pelvis_, options_.pelvis_iterations);
  pelvis_ = ps.pelvis;

  JointTargets out;
  const IkResult* ik[2] = {&ps.ik_left, &ps.ik_right};
  bool unreachable = false, limited = false;
  for (int leg = 0; leg < 2; ++leg) {
    LegJoints q = ik[leg]->q;
    // Ankle compliance: the stabiliser's offsets on the ankle joints (the last two axes, so
    // the offset rotates the sole about the ankle centre exactly).
    q[4] += so.ankle_pitch[leg];
    q[5] += so.ankle_roll[leg];
    q[4] = std::clamp(q[4], options_.model.q_min[4], options_.model.q_max[4]);
    q[5] = std::clamp(q[5], options_.model.q_min[5], options_.model.q_max[5]);
    unreachable |= ik[leg]->status == IkStatus::kUnreachable;
    limited |= ik[leg]->status == IkStatus::kJointLimit;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int k = 6 * leg + j;
      out.position[k] = q[j];
      out.velocity[k] = has_last_ ? (q[j] - last_.position[k]) / dt_ : 0.0;
    }
  }
  ik_unreachable_ticks_ = unreachable ? ik_unreachable_ticks_ + 1 : 0;

  // State machine.
  StateMachineInput smi;
  smi.buffer_empty = buffer_.empty();
  smi.transition_done = buffer_.PhaseAt(t) == GaitPhase::kStanding;
  smi.tilt_rad = std::acos(std::clamp(est.pelvis_rotation(2, 2), -1.0, 1.0));
  smi.pelvis_height_m = est.pelvis_height;
  smi.ik_unreachable_ticks = ik_unreachable_ticks_;
  const WalkingState state = machine_.Update(smi);

  out.state = state;
  out.status = unreachable ? TickStatus::kIkUnreachable
                           : (limited ? TickStatus::kIkLimited : TickStatus::kOk);
  if (state == WalkingState::kFallen) return Hold(TickStatus::kFallen);
  if (state == WalkingState::kFault) return Hold(TickStatus::kFault);
  last_ = out;
  has_last_ = true;

  // Signals.
  ControllerSignals& g = signals_;
  g.t = t;
  g.state = state;
  g.phase = phase;
  g.com_ref = com_ref;
  g.com_vel_ref = com_vel_ref;
  g.com_cmd = so.com_cmd;
  g.com = est.com;
  g.com_vel = est.com_velocity;
  g.zmp_ref = si.zmp_ref;
  g.zmp_model = preview_.zmp();
  g.zmp = est.zmp;
  g.zmp_compensated = so.zmp_compensated;
  g.dcm_ref = so.dcm_ref;
  g.dcm = so.dcm;
  g.swinging = swing_active_;
  g.swing_side = swing_side_;
  g.swing = sw;
  g.foot_cmd[0] = foot_cmd[0];
  g.foot_cmd[1] = foot_cmd[1];
  g.pelvis_cmd = ps.pelvis;
  g.tilt = est.tilt;
  g.fz[0] = est.fz[0];
  g.fz[1] = est.fz[1];
  g.stabiliser = so;
  g.ik[0] = ps.ik_left.status;
  g.ik[1] = ps.ik_right.status;
  g.pelvis_residual = ps.residual;
  g.completed_steps = buffer_.completed_steps();
  g.buffered_steps = buffer_.size();
  return out;
}

void WalkingController::CompensateSwingZmp(double t, int n) {
  const double kappa = options_.swing_zmp_gain;
  if (kappa <= 0.0) return;
  const double b = options_.swing.horizontal_begin, e = options_.swing.horizontal_end;
  FootPose lift[2] = {buffer_.foot(Side::kLeft), buffer_.foot(Side::kRight)};
  const double t_end = t + (n - 1) * dt_;
  for (int k = 0; k < buffer_.size(); ++k) {
    const Footstep& s = buffer_.step(k);
    const double ts = buffer_.step_start_time(k);
    if (ts > t_end) break;
    if (k == 0 && swing_active_) {
      // The swing under way, retargets included: its own acceleration.
      const int j1 = std::min(n - 1, static_cast<int>((swing_.touchdown_time() - t) / dt_));
      for (int j = 0; j <= j1; ++j) {
        const Eigen::Vector3d a = swing_.Eval(t + j * dt_).acceleration;
        ref_x_[j] -= kappa * a.x();
        ref_y_[j] -= kappa * a.y();
      }
    } else {
      // A planned swing: the rest-to-rest quintic's acceleration, D (60 s - 180 s^2 +
      // 120 s^3) / T_h^2 over its horizontal window.
      const double h0 = ts + b * s.single_support_s, h1 = ts + e * s.single_support_s;
      const double th = h1 - h0;
      const Eigen::Vector2d d = (s.pose.position - lift[Index(s.side)].position).head<2>() * (kappa / (th * th));
      const int j0 = std::max(0, static_cast<int>(std::ceil((h0 - t) / dt_)));
      const int j1 = std::min(n - 1, static_cast<int>((h1 - t) / dt_));
      for (int j = j0; j <= j1; ++j) {
        const double u = (t + j * dt_ - h0) / th;
        const double shape = u * (60.0 + u * (-180.0 + u * 120.0));
        ref_x_[j] -= shape * d.x();
        ref_y_[j] -= shape * d.y();
      }
    }
    lift[Index(s.side)] = s.pose;
  }
}

void WalkingController::PlannerAnswered() { unanswered_since_ = -1.0; }

ChangeResult WalkingController::AfterChange(const ChangeResult& r, double t) {
  if (r) {
    ++plans_accepted_;
    last_plan_time_ = t;
    unanswered_since_ = -1.0;
    planner_lost_ = false;
    RetargetSwingIfNeeded(t);
  } else {
    ++plans_rejected_;
    last_rejection_ = r;
  }
  return r;
}

void WalkingController::RetargetSwingIfNeeded(double t) {
  if (!swing_active_ || buffer_.empty() || !buffer_.swinging(t)) return;
  const Footstep& s = buffer_.step(0);
  const FootPose& cur = swing_.target();
  auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= 1e-12; };
  if ((s.pose.position - cur.position).norm() > 1e-12 || std::abs(s.pose.yaw - cur.yaw) > 1e-12 ||
      !same(s.swing_height, swing_.swing_height()) || !same(s.terrain_max_z, swing_.terrain_max_z())) {
    swing_.Retarget(s.pose, s.swing_height, s.terrain_max_z, std::max(t, last_tick_time_));
    ++swing_retargets_;
    last_swing_retarget_s_ = std::max(t, last_tick_time_);
  }
}

ChangeResult WalkingController::SetPlan(const Footstep* steps, int count, double t) {
  if (!initialised_) return AfterChange(ChangeResult::Refuse("controller not initialised: Tick() first"), t);
  return AfterChange(buffer_.SetPlan(steps, count, t), t);
}

ChangeResult WalkingController::ModifyStep(int index, const Footstep& step, double t) {
  if (!initialised_) return AfterChange(ChangeResult::Refuse("controller not initialised: Tick() first"), t);
  return AfterChange(buffer_.ModifyStep(index, step, t), t);
}

ChangeResult WalkingController::SetPlanFromRequest(std::uint32_t request_seq, const Footstep* steps_rel,
                                                   int count, double t) {
  if (request_seq < stop_fence_seq_)
    return AfterChange(ChangeResult::Refuse("plan answers request %u, made before the stop (requests from %u on count)",
                                            request_seq, stop_fence_seq_), t);
  const RequestRecord* rec = nullptr;
  for (const RequestRecord& r : requests_)
    if (r.seq == request_seq && r.completed >= 0) rec = &r;
  if (!rec)
    return AfterChange(ChangeResult::Refuse("plan answers unknown request_seq %u", request_seq), t);
  // Steps that have landed since the request are history: plan step i is buffer step
  // (completed at request + i), so drop the first `landed` of them.
  const int landed = buffer_.completed_steps() - rec->completed;
  if (landed >= count && count > 0)
    return AfterChange(ChangeResult::Refuse("stale plan: all %d steps of request %u have landed", count,
                                            request_seq), t);
  const int first = count > 0 ? landed : 0;
  if (count > StepDataBuffer::kCapacity)
    return AfterChange(ChangeResult::Refuse("plan has %d steps; the buffer holds 0 to %d", count,
                                            StepDataBuffer::kCapacity), t);
  // The steps that landed since the request are not applied, but the rest of the plan
  // stands on them: each foot's last landed plan step must be where that foot now stands.
  for (int i = 0; i < first; ++i) {
    bool last_of_side = true;
    for (int j = i + 1; j < first; ++j) last_of_side &= steps_rel[j].side != steps_rel[i].side;
    if (!last_of_side) continue;
    const FootPose planned = Compose(rec->stance, steps_rel[i].pose);
    const FootPose& stands = buffer_.foot(steps_rel[i].side);
    const double d = (planned.position - stands.position).head<2>().norm();
    const double dyaw = std::abs(std::remainder(planned.yaw - stands.yaw, 2.0 * M_PI));
    if (!(d <= options_.max_landed_mismatch_m && dyaw <= options_.max_landed_mismatch_yaw_rad))
      return AfterChange(ChangeResult::Refuse("plan for request %u: its step %d (%s) has landed, but %.3f m and %.2f rad from "
                                              "where that foot stands (limits %.3f m, %.2f rad): the later steps stand on it",
                                              request_seq, i, Name(steps_rel[i].side), d, dyaw,
                                              options_.max_landed_mismatch_m, options_.max_landed_mismatch_yaw_rad),
                         t);
  }
  std::array<Footstep, StepDataBuffer::kCapacity> world;
  for (int i = first; i < count; ++i) {
    Footstep& w = world[i - first];
    w = steps_rel[i];
    w.pose = Compose(rec->stance, steps_rel[i].pose);
    if (std::isfinite(steps_rel[i].terrain_max_z))
      w.terrain_max_z = rec->stance.position.z() + steps_rel[i].terrain_max_z;
  }
  count -= first;
  return SetPlan(world.data(), count, t);
}

void WalkingController::RequestStop(double t) {
  buffer_.Truncate(0, t);
  // A plan in flight answers a request made while walking: applied now it would refill the
  // buffer and walk on past the stop (seen on the stepping stones: 6 of 20 stops walked on).
  stop_fence_seq_ = next_seq_;
  stopping_ = true;
}

bool WalkingController::FootstepRequestNeeded(double t) const {
  if (!initialised_) return false;
  const WalkingState s = machine_.state();
  if (s == WalkingState::kFallen || s == WalkingState::kFault) return false;
  if (swing_active_ && buffer_.swinging(t)) {
    // A stop: the swing is walked out and nothing more asked for. A request now would be
    // answered after the stop fence, so taken, and the robot walked on (with no command
    // the planner still returns steps): 3 of 8 stops on the stones did.
    if (stopping_) return false;
    const double frac = (t - buffer_.step_start_time(0)) / buffer_.step(0).single_support_s;
    return !requested_this_swing_ && frac >= options_.request_phase;
  }
  if (buffer_.empty() && command_.norm() > 1e-9)
    return t - last_request_time_ >= options_.standing_request_period_s;
  return false;
}

WalkingController::BaseSample WalkingController::BaseOf(const EstimatedState& est, double t) {
  return {t, est.pelvis, std::atan2(est.pelvis_rotation(1, 0), est.pelvis_rotation(0, 0))};
}

const WalkingController::BaseSample& WalkingController::BaseAtLeastAgo(double t, double lag) const {
  // Newest first; the oldest kept when none is old enough (the first ticks of a run).
  int k = (base_history_next_ + kRequestBaseHistoryTicks - 1) % kRequestBaseHistoryTicks;
  for (int n = 1; n < base_history_size_; ++n) {
    if (base_history_[static_cast<std::size_t>(k)].t <= t - lag + 1e-9) break;
    k = (k + kRequestBaseHistoryTicks - 1) % kRequestBaseHistoryTicks;
  }
  return base_history_[static_cast<std::size_t>(k)];
}

FootstepRequestInfo WalkingController::MakeFootstepRequest(double t) {
  FootstepRequestInfo r;
  r.seq = next_seq_++;
  r.command = command_;
  // Every pose of the request is relative to the base of request_pose_lag_s ago, and the
  // request is stamped then: the footholds do not move, and the VIO has that instant.
  const BaseSample base =
      base_history_size_ > 0 ? BaseAtLeastAgo(t, options_.request_pose_lag_s) : BaseOf(estimator_.state(), t);
  r.stamp = base.t;
  const double base_yaw = base.yaw;
  const Eigen::Vector3d& origin = base.pelvis;
  const Side stance = buffer_.stance_side(t);
  r.stance.side = stance;
  r.stance.pose = Relative(origin, base_yaw, buffer_.foot(stance));
  r.swinging = swing_active_ && buffer_.swinging(t);
  int first = 0;
  if (!buffer_.empty()) {
    r.swing_target = buffer_.step(0);
    r.swing_target.pose = Relative(origin, base_yaw, buffer_.step(0).pose);
    // From the stamp, the instant the request describes (the planner adds it to the stamp).
    r.time_to_touchdown_s = std::max(0.0, buffer_.step_landing_time(0) - r.stamp);
    first = 1;
  } else {
    r.swing_target.side = Other(stance);
    r.swing_target.pose = Relative(origin, base_yaw, buffer_.foot(Other(stance)));
  }
  for (int i = first; i < buffer_.size() && r.buffered_count < 8; ++i) {
    Footstep s = buffer_.step(i);
    s.pose = Relative(origin, base_yaw, s.pose);
    r.buffered[r.buffered_count++] = s;
  }
  RequestRecord& rec = requests_[r.seq % requests_.size()];
  rec.seq = r.seq;
  rec.stance = buffer_.foot(stance);
  rec.completed = buffer_.completed_steps();
  if (r.swinging) requested_this_swing_ = true;
  last_request_time_ = t;
  if (unanswered_since_ < 0.0) unanswered_since_ = t;
  return r;
}

}  // namespace footfall::control
