// The `footstep_planner` component (vision host, paper Sec. V): answers FootstepRequest on
// /planning/request with FootstepPlan on /planning/footsteps from the newest TerrainMap,
// and assesses the plan being walked on every new map (FootstepPlanner::AssessPlan); when
// the ReplanPolicy (the core's, replan_policy.hpp) says so, it pushes a revised plan unasked
// (the paper's on-the-fly replanning). The decision is the core's; this file translates.
//
// FootstepPlan.stance is the stance foot the steps are relative to, in the plan's own frame
// (frame_id "stance_foot"): always the identity pose, with the stance foot's side (and
// region_id -1: the sole is not a planned step), so a reader never sees a zero quaternion.
//
// Frames (DESIGN.md "Frames"): the map is the levelled base at the depth frame's stamp;
// the request's stance foot is relative to the levelled base at the request's stamp. The
// VIO motion between the two stamps moves the stance foot into the map; the answer is
// relative to the stance sole, the one frame both hosts agree on.
#include <fmt/format.h>

#include <cmath>

#include "footfall/mapping/pose_interpolation.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/footstep_planner.hpp"
#include "footfall/planning/replan_policy.hpp"
#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/diagnostics.hpp"
#include "map_conversion.hpp"

namespace footfall::planning {

namespace mc = footfall::msg_conversion;
using runtime::QosProfile;

namespace {

enum PlanStatusMsg : std::uint8_t { kMsgOk = 0, kMsgNoFeasible = 1, kMsgRejected = 2 };

double YawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

Eigen::Isometry3d PoseOf(const Footstep& f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(f.x, f.y, f.z);
  return T;
}

Footstep StepOf(const Eigen::Isometry3d& T, Side side, const Footstep& like) {
  Footstep f = like;
  f.side = side;
  f.x = T.translation().x();
  f.y = T.translation().y();
  f.z = T.translation().z();
  f.yaw = YawOf(T.linear());
  return f;
}

bool Finite(const footfall::msg::Footstep& s) {
  return mc::IsValid(s.pose()) && std::isfinite(s.single_support_s()) && std::isfinite(s.double_support_s());
}

}  // namespace

class FootstepPlannerComponent : public runtime::Component {
 public:
  explicit FootstepPlannerComponent(const runtime::ComponentOptions& options) : Component(options) {
    PlannerOptions o;
    o.max_steps = declare_parameter<int>("max_steps", o.max_steps, {"default plan length", 2, kMaxPlanSteps});
    o.min_steps = declare_parameter<int>("min_steps", o.min_steps, {"shortest plan reported OK", 1, kMaxPlanSteps});
    o.max_samples = declare_parameter<int>("max_samples", o.max_samples, {"sample budget per plan", 1, 1000000});
    o.time_budget_us = declare_parameter<double>("time_budget_us", o.time_budget_us, {"time budget per plan, us", 1.0, 1e7});
    o.seed = static_cast<std::uint64_t>(declare_parameter<int>("seed", static_cast<int>(o.seed), {"sampling seed", 0, 2e9}));
    o.foot.length = declare_parameter<double>("foot_length", o.foot.length, {"sole length, m", 0.05, 0.5});
    o.foot.width = declare_parameter<double>("foot_width", o.foot.width, {"sole width, m", 0.03, 0.3});
    o.limits.max_step_x = declare_parameter<double>("max_step_x", o.limits.max_step_x, {"m", 0.0, 1.0});
    o.limits.min_step_x = declare_parameter<double>("min_step_x", o.limits.min_step_x, {"m", -1.0, 1.0});
    o.limits.min_step_width = declare_parameter<double>("min_step_width", o.limits.min_step_width, {"m", 0.0, 1.0});
    o.limits.max_step_width = declare_parameter<double>("max_step_width", o.limits.max_step_width, {"m", 0.0, 1.0});
    o.limits.max_step_up = declare_parameter<double>("max_step_up", o.limits.max_step_up, {"m", 0.0, 1.0});
    o.limits.max_step_down = declare_parameter<double>("max_step_down", o.limits.max_step_down, {"m", 0.0, 1.0});
    o.test_points.rbf_sigma = declare_parameter<double>("rbf_sigma", o.test_points.rbf_sigma, {"Eq. 2 RBF width, m", 1e-3, 10.0});
    o.objective.desired_step_advance =
        declare_parameter<double>("desired_step_advance", o.objective.desired_step_advance, {"m per step", 0.0, 1.0});
    o.min_edge_distance = declare_parameter<double>("min_edge_distance", o.min_edge_distance, {"m", 0.0, 0.2});
    o.max_map_age_s = declare_parameter<double>("max_map_age_s", o.max_map_age_s, {"older maps are refused, s", 0.01, 10.0});
    const std::string mode = declare_parameter<std::string>("safety_mode", "edge_distance",
                                                            {"Eq. 2 as in the paper, or edge-distance weighted", {}, {}, {"indicator", "edge_distance"}});
    o.safety.mode = mode == "indicator" ? SafetyMode::kIndicator : SafetyMode::kEdgeDistance;
    single_support_s_ = declare_parameter<double>("single_support_s", 0.5, {"swing time of planned steps, s", 0.2, 2.0});
    double_support_s_ = declare_parameter<double>("double_support_s", 0.2, {"double support after each step, s", 0.05, 2.0});
    swing_height_ = declare_parameter<double>("swing_height", 0.05, {"clearance over the higher foothold, m", 0.0, 0.3});
    pose_tolerance_s_ = declare_parameter<double>("pose_tolerance_s", 0.05, {"VIO pose this close to a stamp, s", 1e-3, 1.0});
    pose_ahead_s_ = declare_parameter<double>(
        "pose_extrapolation_s", 0.0,
        {"a request at most this much newer than the newest VIO pose is answered at once, the pose carried forward at the "
         "VIO's velocity (0: wait for the VIO), s",
         0.0, 0.05});
    vio_frame_ = declare_parameter<std::string>("vio_frame_id", "vio_odom", {"frame of /vio/pose (the vio component's odometry frame)", {}, {}, {}});
    // Every threshold of the replan policy under its field name, with the range the core
    // validates (one table, VisitReplanPolicyOptions).
    ReplanPolicyOptions rp;
    VisitReplanPolicyOptions(&rp, [this](const char* name, auto& field, auto lo, auto hi, const char* what) {
      using T = std::decay_t<decltype(field)>;
      field = declare_parameter<T>(name, field, {what, static_cast<double>(lo), static_cast<double>(hi)});
    });
    planner_ = std::make_unique<FootstepPlanner>(o);  // validates the options
    policy_ = std::make_unique<ReplanPolicy>(rp);

    diagnostics();  // on /diagnostics from the start
    plan_pub_ = create_publisher<footfall::msg::FootstepPlan>("/planning/footsteps", QosProfile::Reliable(4), 8);
    map_sub_ = create_subscription<footfall::msg::TerrainMap>(
        "/terrain/map", QosProfile::Reliable(1), [this](const std::shared_ptr<const footfall::msg::TerrainMap>& m) { OnMap(*m); });
    vio_sub_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "/vio/pose", QosProfile::BestEffort(10), [this](const std::shared_ptr<const geometry_msgs::msg::PoseStamped>& p) {
          if (p->header().frame_id() != vio_frame_) {
            diagnostics().Reject("vio_pose", "frame '" + p->header().frame_id() + "', '" + vio_frame_ + "' expected");
            if (++foreign_frame_poses_ % 100 == 1)
              logger()->warn("VIO pose in frame '{}' refused ('{}' expected; {} so far)", p->header().frame_id(), vio_frame_,
                             foreign_frame_poses_);
            return;
          }
          if (!mc::IsValid(p->pose())) {
            diagnostics().Reject("vio_pose", "NaN or a non-unit quaternion");
            if (++bad_poses_ % 100 == 1) logger()->warn("VIO pose with NaN or a non-unit quaternion refused ({} so far)", bad_poses_);
            return;
          }
          const double t = mc::FromTimeMsg(p->header().stamp());
          if (poses_.Push({t, mc::FromMsg(p->pose())})) newest_pose_ = std::max(newest_pose_, t);
          // A request that waited for the VIO to reach its stamp goes now.
          if (pending_ && newest_pose_ >= mc::FromTimeMsg(pending_->header().stamp())) {
            auto r = std::move(pending_);
            pending_.reset();
            OnRequest(*r);
          }
        });
    request_sub_ = create_subscription<footfall::msg::FootstepRequest>(
        "/planning/request", QosProfile::Reliable(4),
        [this](const std::shared_ptr<const footfall::msg::FootstepRequest>& r) {
          // The stance foot is moved into the map by the VIO motion up to the request's
          // stamp: interpolate it, never extrapolate from older samples. A request newer
          // than the VIO waits (at most pose_tolerance_s, checked when it is answered).
          const double stamp = mc::FromTimeMsg(r->header().stamp());
          // Up to pose_extrapolation_s newer (0 by default), it is answered now (LookupAhead):
          // waiting for the next 200 Hz pose is most of the request-to-plan time (docs/planning.md).
          if (poses_.size() > 0 && newest_pose_ < stamp && stamp - newest_pose_ > pose_ahead_s_ &&
              stamp - newest_pose_ <= pose_tolerance_s_) {
            if (pending_) OnRequest(*pending_);  // superseded: answer the older one as it is
            pending_ = r;
            return;
          }
          OnRequest(*r);
        });
    // A restarted simulator (a new motion host): its requests start again at 1 and its
    // poses from zero. The old run's poses, map, waiting request and walked plan go.
    reset_ = on_clock_reset([this](runtime::Time, runtime::Time) {
      poses_.Clear();
      newest_pose_ = -1e300;
      has_map_ = false;
      pending_.reset();
      active_ = Active{};
      policy_->Stop();
      diagnostics().Count("clock_resets");
    });
  }

  // What the policy did over the run, for logs and reports (revisions per reason and the
  // ones it held back).
  ~FootstepPlannerComponent() override {
    logger()->info(
        "{} revisions sent (landing clearly invalid {}, landing invalid on consecutive maps {}, score drop {}, later step {}, "
        "ground under the landing moved {}); "
        "held back: {} maps with the landing due but within min_revision_lead_s of touchdown, {} score drops without a safer landing, {} with no plan on their map; "
        "{} VIO poses in a foreign frame",
        revisions_, revisions_by_reason_[1], revisions_by_reason_[2], revisions_by_reason_[3], revisions_by_reason_[4],
        revisions_by_reason_[5],
        held_by_lead_, score_drop_kept_, failed_replans_, foreign_frame_poses_);
  }

 private:
  // What a revision needs besides the steps (which the policy holds, in the world frame).
  struct Active {
    std::uint32_t seq = 0, revision = 0;
    double command_vx = 0.0, command_vy = 0.0;  // world frame
    int max_steps = 0;                           // the request's, 0 = planner default
    bool failure_sent = false;                   // a failed revision was sent for this plan
  };

  void OnMap(const footfall::msg::TerrainMap& m) {
    // A request still waiting for a VIO pose that has not come in time is answered now
    // (rejected for want of a pose), never left unanswered.
    if (pending_ && now().seconds() - mc::FromTimeMsg(pending_->header().stamp()) > pose_tolerance_s_) {
      auto r = std::move(pending_);
      pending_.reset();
      OnRequest(*r);
    }
    if (m.header().frame_id() != "base_level") {
      diagnostics().Reject("map", "frame '" + m.header().frame_id() + "', base_level expected");
      logger()->warn("TerrainMap in frame '{}' refused (base_level expected)", m.header().frame_id());
      has_map_ = false;  // as for a malformed map: the newest map is unusable, so is the older one
      return;
    }
    if (!mc::IsValid(m.base_pose()) && !m.empty()) {
      diagnostics().Reject("map", "invalid base pose");
      logger()->warn("TerrainMap with an invalid base pose refused");
      has_map_ = false;
      return;
    }
    if (const std::string why = mapping::GeometryFromMsg(m, &map_); !why.empty()) {
      diagnostics().Reject("map", "malformed: " + why);
      logger()->warn("malformed TerrainMap refused: {}", why);
      has_map_ = false;  // never plan on a map we could not read
      return;
    }
    world_T_map_ = m.empty() ? Eigen::Isometry3d::Identity() : mapping::LevelledFrame(mc::FromMsg(m.base_pose()));
    map_stamp_msg_ = m.header().stamp();
    has_map_ = true;
    if (!m.empty()) CheckActivePlan();
  }

  void OnRequest(const footfall::msg::FootstepRequest& r) {
    auto reject = [&](const std::string& why) {
      ++rejected_;
      diagnostics().Reject("request", why);
      logger()->warn("request {} rejected: {}", r.seq(), why);
      policy_->Stop();  // the controller walks no plan of ours now
      Publish(r.seq(), 0, false, kMsgRejected, why, nullptr, 0, Eigen::Isometry3d::Identity(), {},
              r.stance().side() == 1 ? Side::kRight : Side::kLeft);
    };
    if (r.header().frame_id() != "base_level") return reject("frame '" + r.header().frame_id() + "' (base_level expected)");
    if (!Finite(r.stance()) || r.stance().side() > 1) return reject("stance foot has NaN, a non-unit quaternion or a bad side");
    if (!std::isfinite(r.command().x()) || !std::isfinite(r.command().y())) return reject("commanded velocity is not finite");
    if (r.max_steps() > kMaxPlanSteps) return reject(fmt::format("max_steps {} > {}", r.max_steps(), kMaxPlanSteps));
    if (!has_map_) return reject("no terrain map yet");
    if (map_.empty) return reject("the newest terrain map is empty");
    const double t_req = mc::FromTimeMsg(r.header().stamp());
    const mapping::PoseLookup at_req = poses_.LookupAhead(t_req, pose_tolerance_s_, pose_ahead_s_);
    if (!at_req.ok) return reject("no VIO pose at the request's stamp: " + at_req.reason);
    const Eigen::Isometry3d world_T_req = mapping::LevelledFrame(at_req.pose);
    const Eigen::Isometry3d map_T_req = world_T_map_.inverse() * world_T_req;

    PlanRequest req;
    const Eigen::Isometry3d stance_map = map_T_req * mc::FromMsg(r.stance().pose());
    Footstep like;
    req.stance = StepOf(stance_map, r.stance().side() == 0 ? Side::kLeft : Side::kRight, like);
    const Eigen::Vector3d v = map_T_req.linear() * Eigen::Vector3d(r.command().x(), r.command().y(), 0.0);
    req.command_vx = v.x();
    req.command_vy = v.y();
    req.time_s = t_req;
    req.max_steps = r.max_steps();
    PlanResult result;
    planner_->Plan(req, map_, &result);
    Answer(r.seq(), 0, false, req.stance.side, stance_map, result);
    active_.seq = r.seq();
    active_.revision = 0;
    const Eigen::Vector3d vw = world_T_map_.linear() * Eigen::Vector3d(req.command_vx, req.command_vy, 0);
    active_.command_vx = vw.x();
    active_.command_vy = vw.y();
    active_.max_steps = req.max_steps;
    active_.failure_sent = false;
    if (result.status != PlanStatus::kOk) {
      policy_->Stop();
      return;
    }
    WalkedPlan w;
    w.stance = StepOf(world_T_map_ * stance_map, req.stance.side, req.stance);
    w.n = result.num_steps;
    for (int i = 0; i < result.num_steps; ++i) w.steps[i] = ToWorld(result.steps[i]);
    w.planned_at_s = t_req;
    w.step_period_s = single_support_s_ + double_support_s_;
    // From standing (no swing under way) the controller reports no touchdown time; the
    // first step then lands after a double and a single support.
    const double ttd = std::isfinite(r.time_to_touchdown_s()) ? r.time_to_touchdown_s() : 0.0;
    w.first_touchdown_s = t_req + (ttd > 0.0 ? ttd : w.step_period_s);
    // The plan on its own map: the reaches a moved stone is measured against.
    planner_->AssessPlan(req.stance, result.steps.data(), result.num_steps, map_, &assessment_);
    policy_->Start(w, &assessment_);
  }

  Footstep ToWorld(const Footstep& map_step) const {
    return StepOf(world_T_map_ * PoseOf(map_step), map_step.side, map_step);
  }
  Footstep ToMap(const Footstep& world_step) const {
    return StepOf(world_T_map_.inverse() * PoseOf(world_step), world_step.side, world_step);
  }

  // A new map: assess the plan being walked on it, let the policy decide, and revise from
  // the step it names, keeping the steps before it (landed, or too near touchdown).
  void CheckActivePlan() {
    if (!policy_->active()) return;
    const double t = mc::FromTimeMsg(map_stamp_msg_);
    const WalkedPlan& w = policy_->plan();
    const Footstep stance = ToMap(w.stance);
    std::array<Footstep, kMaxPlanSteps> steps{};
    for (int i = 0; i < w.n; ++i) steps[i] = ToMap(w.steps[i]);
    planner_->AssessPlan(stance, steps.data(), w.n, map_, &assessment_);
    const ReplanDecision d = policy_->Decide(t, assessment_);
    if (logger()->should_log(spdlog::level::debug)) LogAssessment(t, d, w);
    if (d.held_by_lead) ++held_by_lead_;
    if (d.action != ReplanAction::kRevise) return;

    // Replan from step f on, from the step before it (the stance foot for f = 0).
    const int f = d.replan_from;
    const int wanted_total = active_.max_steps > 0 ? active_.max_steps : planner_->options().max_steps;
    const int wanted = std::min(std::max(wanted_total - f, planner_->options().min_steps), kMaxPlanSteps - f);
    if (wanted < planner_->options().min_steps) return;  // no room left in a FootstepPlan
    PlanRequest req;
    req.stance = f == 0 ? stance : steps[f - 1];
    const Eigen::Vector3d v = world_T_map_.linear().transpose() * Eigen::Vector3d(active_.command_vx, active_.command_vy, 0);
    req.command_vx = v.x();
    req.command_vy = v.y();
    req.time_s = t;
    req.max_steps = wanted;
    // The old step carried along with its ground, when the map shows how far it moved: a
    // candidate the revision can take even if the samples miss it.
    Footstep hint = steps[f];
    if (d.shift_known) {
      const double c = std::cos(hint.yaw), s = std::sin(hint.yaw);
      hint.x += c * d.shift_x - s * d.shift_y;
      hint.y += s * d.shift_x + c * d.shift_y;
    }
    planner_->Replan(req, steps.data() + f, w.n - f, map_, &replanned_, 0, d.shift_known ? &hint : nullptr);
    if (logger()->should_log(spdlog::level::debug)) {
      const Footstep& from = f == 0 ? w.stance : w.steps[f - 1];
      const Footstep rel = InFrameOf(req.stance, steps[f]);
      logger()->debug("replan t {:.3f} plan {} step {} ({}): from ({:.3f}, {:.3f}, {:.3f}) world, old step ({:.3f}, {:.3f}, {:.3f}) "
                      "world, ({:+.3f}, {:+.3f}) from its support, ground shift {}; {}{}",
                      t, active_.seq, f, ToString(d.reason), from.x, from.y, from.yaw, w.steps[f].x, w.steps[f].y, w.steps[f].yaw,
                      rel.x, rel.y, d.shift_known ? fmt::format("({:+.3f}, {:+.3f}) in its sole frame", d.shift_x, d.shift_y) : "unknown",
                      ToString(replanned_.status),
                      replanned_.status == PlanStatus::kOk
                          ? fmt::format(", new step ({:+.3f}, {:+.3f}) from its support",
                                        InFrameOf(req.stance, replanned_.steps[0]).x, InFrameOf(req.stance, replanned_.steps[0]).y)
                          : "");
    }
    if (replanned_.status == PlanStatus::kOk && d.reason == ReplanReason::kScoreDrop &&
        replanned_.steps[0].safety <= assessment_.steps[f].safety) {
      // The drop is real but this map offers no safer landing: keep walking, and measure
      // further drops from here.
      ++score_drop_kept_;
      policy_->Rebaseline(f, assessment_);
      logger()->debug("map at {:.3f} s: plan {} landing score {:.3f} (planned {:.3f}), no safer landing ({:.3f}): kept", t,
                      active_.seq, assessment_.steps[f].safety, w.steps[f].safety, replanned_.steps[0].safety);
      return;
    }
    if (replanned_.status != PlanStatus::kOk) {
      // No way on from this map (a stone still moving, a bad frame): the controller keeps
      // walking the plan, so the policy keeps checking it and the next map tries again.
      // The failure is sent once per plan, as a revision with its reason.
      ++failed_replans_;
      logger()->info("map at {:.3f} s: plan {} step {} {} ({}), no revision possible on this map: {}", t, active_.seq, f,
                     ToString(d.reason), ToString(d.why), replanned_.Reason());
      if (!active_.failure_sent) {
        active_.failure_sent = true;
        Answer(active_.seq, ++active_.revision, true, w.stance.side, PoseOf(stance), replanned_);
      }
      return;
    }
    // The whole plan for the message: the kept steps, then the new ones.
    revised_ = replanned_;
    for (int i = 0; i < f; ++i) revised_.steps[i] = steps[i];
    for (int i = 0; i < replanned_.num_steps; ++i) revised_.steps[f + i] = replanned_.steps[i];
    revised_.num_steps = f + replanned_.num_steps;
    ++revisions_;
    ++revisions_by_reason_[static_cast<std::size_t>(d.reason)];
    logger()->info("map at {:.3f} s: revision {} of plan {} from step {} ({}: step {} {}, overhang {:.3f} m, score {:.3f} of {:.3f})",
                   t, active_.revision + 1, active_.seq, f, ToString(d.reason), f, ToString(d.why), assessment_.steps[f].overhang_m,
                   assessment_.steps[f].safety, w.steps[f].safety);
    Answer(active_.seq, ++active_.revision, true, w.stance.side, PoseOf(stance), revised_);
    std::array<Footstep, kMaxPlanSteps> world{};
    for (int i = 0; i < f; ++i) world[i] = w.steps[i];  // unchanged, with their planned scores
    for (int i = f; i < revised_.num_steps; ++i) world[i] = ToWorld(revised_.steps[i]);
    // The revised plan on this map: the reaches later moves are measured against.
    planner_->AssessPlan(stance, revised_.steps.data(), revised_.num_steps, map_, &assessment_);
    policy_->Revised(world.data(), revised_.num_steps, &assessment_);
  }

  // One line per map: what the new map says about each step of the walked plan.
  void LogAssessment(double t, const ReplanDecision& d, const WalkedPlan& w) const {
    std::string per_step;
    for (int i = 0; i < assessment_.n; ++i) {
      const StepAssessment& s = assessment_.steps[i];
      double mx = 0.0, my = 0.0;  // the ground's shift under the sole since planning (any size)
      SupportShift(policy_->reference(i), s.reach, 0.0, &mx, &my);
      per_step += fmt::format(" | {}{} {} oh {:.3f} sc {:.3f}/{:.3f} mv {:+.3f} {:+.3f} td {:+.3f}", i, i == d.next_landing ? "*" : "",
                              s.valid() ? "ok" : ToString(s.why), s.overhang_m, s.safety, w.steps[i].safety, mx, my,
                              policy_->TouchdownTime(i) - t);
    }
    logger()->debug("assess t {:.3f} plan {} rev {} -> {}{}{}{}", t, active_.seq, active_.revision, ToString(d.action),
                    d.action == ReplanAction::kRevise ? fmt::format(" from {} ({})", d.replan_from, ToString(d.reason)) : "",
                    d.held_by_lead ? fmt::format(" held by lead ({})", ToString(d.held_reason)) : "", per_step);
  }

  void Answer(std::uint32_t seq, std::uint32_t revision, bool unsolicited, Side stance_side,
              const Eigen::Isometry3d& stance_map, const PlanResult& result) {
    const std::uint8_t status = result.status == PlanStatus::kOk ? kMsgOk
                                : result.status == PlanStatus::kNoFeasiblePlan ? kMsgNoFeasible : kMsgRejected;
    if (status != kMsgOk) {
      diagnostics().Count("plans_failed");
      logger()->warn("plan {} rev {}: {}: {}", seq, revision, ToString(result.status), result.Reason());
    }
    Publish(seq, revision, unsolicited, status, status == kMsgOk ? "" : result.Reason(), result.steps.data(),
            status == kMsgOk ? result.num_steps : 0, stance_map, result, stance_side);
  }

  void Publish(std::uint32_t seq, std::uint32_t revision, bool unsolicited, std::uint8_t status, const std::string& reason,
               const Footstep* steps, int n, const Eigen::Isometry3d& stance_map, const PlanResult& result,
               Side stance_side) {
    auto p = plan_pub_->Borrow();
    p->header().stamp(mc::ToTimeMsg(now().seconds()));
    p->header().frame_id("stance_foot");
    p->request_seq(seq);
    p->revision(revision);
    p->unsolicited(unsolicited);
    p->status(status);
    p->reason(reason);
    p->map_stamp(map_stamp_msg_);
    // The stance foot in its own frame: the identity pose, its side, no timing of its own.
    footfall::msg::Footstep stance;
    stance.side(static_cast<std::uint8_t>(stance_side));
    stance.pose(mc::ToPoseMsg(Eigen::Isometry3d::Identity()));
    stance.region_id(-1);
    p->stance(stance);
    p->steps().clear();
    const Eigen::Isometry3d stance_inv = stance_map.inverse();
    for (int i = 0; i < n; ++i) {
      footfall::msg::Footstep s;
      s.side(static_cast<std::uint8_t>(steps[i].side));
      s.pose(mc::ToPoseMsg(stance_inv * PoseOf(steps[i])));  // relative to the stance sole
      s.single_support_s(single_support_s_);
      s.double_support_s(double_support_s_);
      s.swing_height(swing_height_);
      s.safety_score(steps[i].safety);
      s.region_id(steps[i].region);
      p->steps().push_back(s);
    }
    p->planning_time_us(result.planning_time_us);
    p->samples(static_cast<std::uint32_t>(result.samples));
    plan_pub_->Publish(std::move(p));
  }

  std::unique_ptr<FootstepPlanner> planner_;
  terrain::SteppableGeometry map_;
  bool has_map_ = false;
  Eigen::Isometry3d world_T_map_ = Eigen::Isometry3d::Identity();
  builtin_interfaces::msg::Time map_stamp_msg_;
  mapping::PoseBuffer poses_;
  Active active_;
  std::unique_ptr<ReplanPolicy> policy_;
  PlanAssessment assessment_;       // of the newest map (kept: no allocation per map)
  PlanResult replanned_, revised_;  // Replan's answer, and the whole revised plan
  double single_support_s_ = 0.5, double_support_s_ = 0.2, swing_height_ = 0.05;
  double pose_tolerance_s_ = 0.05;
  double pose_ahead_s_ = 0.0;  // pose_extrapolation_s
  std::string vio_frame_ = "vio_odom";
  std::uint64_t rejected_ = 0, revisions_ = 0, bad_poses_ = 0, foreign_frame_poses_ = 0;
  std::uint64_t held_by_lead_ = 0, score_drop_kept_ = 0;  // revisions the policy held back
  std::uint64_t failed_replans_ = 0;                      // revisions due but not possible on their map
  std::array<std::uint64_t, 6> revisions_by_reason_{};    // by ReplanReason
  double newest_pose_ = -1e300;  // newest VIO stamp, s
  std::shared_ptr<const footfall::msg::FootstepRequest> pending_;  // waiting for the VIO
  std::shared_ptr<runtime::Publisher<footfall::msg::FootstepPlan>> plan_pub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::TerrainMap>> map_sub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::PoseStamped>> vio_sub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::FootstepRequest>> request_sub_;
  std::unique_ptr<ClockResetHandle> reset_;  // last: unregistered before the state goes
};

}  // namespace footfall::planning

FOOTFALL_REGISTER_COMPONENT(footfall::planning::FootstepPlannerComponent)
