// The `footstep_planner` component (vision host, paper Sec. V): answers FootstepRequest on
// /planning/request with FootstepPlan on /planning/footsteps from the newest TerrainMap,
// and when a new map makes the active landing step or the next steps invalid, pushes a
// revised plan unasked (the paper's on-the-fly replanning).
//
// Frames (DESIGN.md "Frames"): the map is the levelled base at the depth frame's stamp;
// the request's stance foot is relative to the levelled base at the request's stamp. The
// VIO motion between the two stamps moves the stance foot into the map; the answer is
// relative to the stance sole, the one frame both hosts agree on.
#include <fmt/format.h>

#include <cmath>

#include "footfall/mapping/pose_interpolation.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/planning/footstep_planner.hpp"
#include "footfall/runtime/component_registry.hpp"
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
    min_revision_lead_s_ = declare_parameter<double>(
        "min_revision_lead_s", 0.15, {"no revision of the landing step this close to its touchdown, s (the controller refuses them)", 0.0, 2.0});
    replan_window_s_ = declare_parameter<double>("replan_window_s", 1.5, {"a plan is checked against new maps this long, s", 0.0, 10.0});
    planner_ = std::make_unique<FootstepPlanner>(o);  // validates the options

    plan_pub_ = create_publisher<footfall::msg::FootstepPlan>("/planning/footsteps", QosProfile::Reliable(4), 8);
    map_sub_ = create_subscription<footfall::msg::TerrainMap>(
        "/terrain/map", QosProfile::Reliable(1), [this](const std::shared_ptr<const footfall::msg::TerrainMap>& m) { OnMap(*m); });
    vio_sub_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "/vio/pose", QosProfile::BestEffort(10), [this](const std::shared_ptr<const geometry_msgs::msg::PoseStamped>& p) {
          if (!mc::IsValid(p->pose())) {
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
          if (poses_.size() > 0 && newest_pose_ < stamp && stamp - newest_pose_ <= pose_tolerance_s_) {
            if (pending_) OnRequest(*pending_);  // superseded: answer the older one as it is
            pending_ = r;
            return;
          }
          OnRequest(*r);
        });
  }

 private:
  struct Active {
    bool valid = false;
    std::uint32_t seq = 0, revision = 0;
    double request_stamp = 0.0;
    double touchdown_time = 0.0;  // when the landing step of the request touches down, s
    Footstep stance_world;  // in the VIO world, levelled
    std::array<Footstep, kMaxPlanSteps> steps_world{};
    int n = 0;
    double command_vx = 0.0, command_vy = 0.0;  // world frame
    int max_steps = 0;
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
      logger()->warn("TerrainMap in frame '{}' refused (base_level expected)", m.header().frame_id());
      has_map_ = false;  // as for a malformed map: the newest map is unusable, so is the older one
      return;
    }
    if (!mc::IsValid(m.base_pose()) && !m.empty()) {
      logger()->warn("TerrainMap with an invalid base pose refused");
      has_map_ = false;
      return;
    }
    if (const std::string why = mapping::GeometryFromMsg(m, &map_); !why.empty()) {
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
      logger()->warn("request {} rejected: {}", r.seq(), why);
      Publish(r.seq(), 0, false, kMsgRejected, why, nullptr, 0, Eigen::Isometry3d::Identity(), {});
    };
    if (r.header().frame_id() != "base_level") return reject("frame '" + r.header().frame_id() + "' (base_level expected)");
    if (!Finite(r.stance()) || r.stance().side() > 1) return reject("stance foot has NaN, a non-unit quaternion or a bad side");
    if (!std::isfinite(r.command().x()) || !std::isfinite(r.command().y())) return reject("commanded velocity is not finite");
    if (r.max_steps() > kMaxPlanSteps) return reject(fmt::format("max_steps {} > {}", r.max_steps(), kMaxPlanSteps));
    if (!has_map_) return reject("no terrain map yet");
    if (map_.empty) return reject("the newest terrain map is empty");
    const double t_req = mc::FromTimeMsg(r.header().stamp());
    const mapping::PoseLookup at_req = poses_.Lookup(t_req, pose_tolerance_s_);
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
    Answer(r.seq(), 0, false, req, stance_map, result);
    active_.valid = result.status == PlanStatus::kOk;
    active_.seq = r.seq();
    active_.revision = 0;
    active_.request_stamp = t_req;
    active_.touchdown_time = t_req + (std::isfinite(r.time_to_touchdown_s()) ? r.time_to_touchdown_s() : 0.0);
    active_.stance_world = StepOf(world_T_map_ * stance_map, req.stance.side, req.stance);
    active_.n = result.num_steps;
    for (int i = 0; i < result.num_steps; ++i)
      active_.steps_world[i] = StepOf(world_T_map_ * PoseOf(result.steps[i]), result.steps[i].side, result.steps[i]);
    const Eigen::Vector3d vw = world_T_map_.linear() * Eigen::Vector3d(req.command_vx, req.command_vy, 0);
    active_.command_vx = vw.x();
    active_.command_vy = vw.y();
    active_.max_steps = req.max_steps;
  }

  // A new map: is the plan being walked still valid on it? If not, replan from the same
  // stance foot and push the revision unasked.
  void CheckActivePlan() {
    if (!active_.valid) return;
    if (mc::FromTimeMsg(map_stamp_msg_) - active_.request_stamp > replan_window_s_) {
      active_.valid = false;
      return;
    }
    const Eigen::Isometry3d map_T_world = world_T_map_.inverse();
    const Footstep stance = StepOf(map_T_world * PoseOf(active_.stance_world), active_.stance_world.side, active_.stance_world);
    std::array<Footstep, kMaxPlanSteps> steps{};
    for (int i = 0; i < active_.n; ++i)
      steps[i] = StepOf(map_T_world * PoseOf(active_.steps_world[i]), active_.steps_world[i].side, active_.steps_world[i]);
    const PlanCheck check = planner_->CheckPlan(stance, steps.data(), active_.n, map_);
    if (logger()->should_log(spdlog::level::debug)) {
      const auto at = map_.grid.At(steps[0].x, steps[0].y);
      logger()->debug("map at {:.3f} s: plan {} rev {} {} (first invalid {}), landing ({:.3f}, {:.3f}): region {}, edge {:.3f} m",
                      mc::FromTimeMsg(map_stamp_msg_), active_.seq, active_.revision, check.valid ? "valid" : "invalid",
                      check.first_invalid, steps[0].x, steps[0].y, at.region, at.edge_distance);
    }
    if (check.valid) return;
    // Near touchdown the landing step slides under the robot, out of the camera's view, and
    // would look invalid; the controller could not take a change that late anyway.
    if (check.first_invalid == 0 && mc::FromTimeMsg(map_stamp_msg_) > active_.touchdown_time - min_revision_lead_s_) return;
    PlanRequest req;
    req.stance = stance;
    const Eigen::Vector3d v = map_T_world.linear() * Eigen::Vector3d(active_.command_vx, active_.command_vy, 0);
    req.command_vx = v.x();
    req.command_vy = v.y();
    req.time_s = mc::FromTimeMsg(map_stamp_msg_);
    req.max_steps = active_.max_steps;
    PlanResult result;
    planner_->Replan(req, steps.data(), active_.n, map_, &result);
    ++revisions_;
    logger()->info("map at {:.3f} s invalidates step {} of plan {}: revision {} ({})", req.time_s, check.first_invalid,
                   active_.seq, active_.revision + 1, ToString(result.status));
    Answer(active_.seq, ++active_.revision, true, req, PoseOf(stance), result);
    if (result.status != PlanStatus::kOk) {
      active_.valid = false;
      return;
    }
    active_.n = result.num_steps;
    for (int i = 0; i < result.num_steps; ++i)
      active_.steps_world[i] = StepOf(world_T_map_ * PoseOf(result.steps[i]), result.steps[i].side, result.steps[i]);
  }

  void Answer(std::uint32_t seq, std::uint32_t revision, bool unsolicited, const PlanRequest& req,
              const Eigen::Isometry3d& stance_map, const PlanResult& result) {
    const std::uint8_t status = result.status == PlanStatus::kOk ? kMsgOk
                                : result.status == PlanStatus::kNoFeasiblePlan ? kMsgNoFeasible : kMsgRejected;
    if (status != kMsgOk) logger()->warn("plan {} rev {}: {}: {}", seq, revision, ToString(result.status), result.Reason());
    Publish(seq, revision, unsolicited, status, status == kMsgOk ? "" : result.Reason(), result.steps.data(),
            status == kMsgOk ? result.num_steps : 0, stance_map, result);
    (void)req;
  }

  void Publish(std::uint32_t seq, std::uint32_t revision, bool unsolicited, std::uint8_t status, const std::string& reason,
               const Footstep* steps, int n, const Eigen::Isometry3d& stance_map, const PlanResult& result) {
    auto p = plan_pub_->Borrow();
    p->header().stamp(mc::ToTimeMsg(now().seconds()));
    p->header().frame_id("stance_foot");
    p->request_seq(seq);
    p->revision(revision);
    p->unsolicited(unsolicited);
    p->status(status);
    p->reason(reason);
    p->map_stamp(map_stamp_msg_);
    p->stance(footfall::msg::Footstep());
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
  double single_support_s_ = 0.5, double_support_s_ = 0.2, swing_height_ = 0.05;
  double pose_tolerance_s_ = 0.05, replan_window_s_ = 1.5, min_revision_lead_s_ = 0.15;
  std::uint64_t rejected_ = 0, revisions_ = 0, bad_poses_ = 0;
  double newest_pose_ = -1e300;  // newest VIO stamp, s
  std::shared_ptr<const footfall::msg::FootstepRequest> pending_;  // waiting for the VIO
  std::shared_ptr<runtime::Publisher<footfall::msg::FootstepPlan>> plan_pub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::TerrainMap>> map_sub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::PoseStamped>> vio_sub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::FootstepRequest>> request_sub_;
};

}  // namespace footfall::planning

FOOTFALL_REGISTER_COMPONENT(footfall::planning::FootstepPlannerComponent)
