#include "footfall/bridge/robot_scene.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "scene_json.hpp"

namespace footfall::bridge {

using nlohmann::json;
using namespace scene_json;
namespace control = footfall::control;

namespace {

// biped.xml's "torso" box (half sizes 0.10 0.15 0.25 at pos 0 0 0.20) and the capsule
// radii of the thigh (0.05) and shank (0.04): drawing only, the FK needs none of them.
const Eigen::Vector3d kTorsoCentre(0.0, 0.0, 0.20), kTorsoSize(0.20, 0.30, 0.50);
constexpr double kThighDiameter = 0.10, kShankDiameter = 0.08, kSkeletonThickness = 0.01;

json LegColor(control::Side side, double a) {
  return side == control::Side::kLeft ? Color(0.95, 0.75, 0.1, a) : Color(0.65, 0.3, 0.9, a);
}

// A cylinder from `lower` to `upper`: Foxglove's cylinder is centred on its pose, its
// height along the pose's z axis.
json Link(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double diameter, const json& color) {
  const Eigen::Vector3d d = upper - lower;
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
  return {{"pose", Pose(0.5 * (lower + upper), q)},
          {"size", Vec(diameter, diameter, d.norm())},
          {"bottom_scale", 1.0},
          {"top_scale", 1.0},
          {"color", color}};
}

}  // namespace

RobotSceneBuilder::RobotSceneBuilder(const control::RobotModel& model, double period_s) : ik_(model), period_ns_(0) {
  if (const std::string why = model.Validate(); !why.empty()) throw std::invalid_argument("robot scene: " + why);
  if (!(period_s >= 0.0 && period_s <= 3600.0)) throw std::invalid_argument("robot scene: period must be in [0, 3600] s");
  period_ns_ = std::llround(period_s * 1e9);
  if (!(model.foot_com_below_ankle > 0.0 && model.foot_com_below_ankle < model.ankle_height))
    throw std::invalid_argument("robot scene: the foot box needs 0 < foot_com_below_ankle < ankle_height");
}

std::string RobotSceneBuilder::OnRobotState(const footfall::msg::RobotState& state) {
  if (state.header().frame_id() != "pelvis") {
    ++stats_.refused;
    stats_.last_refusal = "frame_id is '" + state.header().frame_id() + "', not 'pelvis'";
    return "";
  }
  // The walking controller's reading of the message (walking_controller_component's
  // OnState: joint_position[i] -> SensorInput::q[i]), legs split as its state estimator
  // splits them.
  control::JointVector q;
  for (int i = 0; i < control::kNumJoints; ++i) q[i] = state.joint_position()[static_cast<std::size_t>(i)];
  if (!q.allFinite()) {
    ++stats_.refused;
    stats_.last_refusal = "joint_position is not finite";
    return "";
  }
  const std::int64_t t = std::int64_t{state.header().stamp().sec()} * 1000000000 + state.header().stamp().nanosec();
  if (drawn_any_ && t >= last_drawn_ns_ && t - last_drawn_ns_ < period_ns_) {
    ++stats_.throttled;
    return "";
  }
  drawn_any_ = true;
  last_drawn_ns_ = t;
  ++stats_.drawn;

  const control::RobotModel& m = ik_.model();
  json e = Entity(kRobotEntity, "pelvis", state.header().stamp(), /*frame_locked=*/true);
  e["cubes"].push_back({{"pose", Pose(kTorsoCentre, Eigen::Quaterniond::Identity())},
                        {"size", Vec(kTorsoSize)},
                        {"color", Color(0.3, 0.4, 0.6, 0.4)}});
  for (control::Side side : {control::Side::kLeft, control::Side::kRight}) {
    const control::LegJoints leg = q.segment<control::kJointsPerLeg>(control::kJointsPerLeg * control::Index(side));
    const control::LegPoints p = ik_.Forward(side, leg, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    const Eigen::Vector3d foot_centre = p.ankle + p.foot_rotation * Eigen::Vector3d(0.0, 0.0, -m.foot_com_below_ankle);
    e["cubes"].push_back({{"pose", Pose(foot_centre, Eigen::Quaterniond(p.foot_rotation))},
                          {"size", Vec(m.foot_length, m.foot_width, 2.0 * (m.ankle_height - m.foot_com_below_ankle))},
                          {"color", LegColor(side, 1.0)}});
    e["cylinders"].push_back(Link(p.knee, p.hip, kThighDiameter, LegColor(side, 0.8)));
    e["cylinders"].push_back(Link(p.ankle, p.knee, kShankDiameter, LegColor(side, 0.8)));
    e["lines"].push_back({{"type", 0},  // LINE_STRIP
                          {"pose", Pose(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity())},
                          {"thickness", kSkeletonThickness},
                          {"scale_invariant", false},
                          {"points", json::array({Vec(p.hip), Vec(p.knee), Vec(p.ankle), Vec(p.sole)})},
                          {"color", Color(0.1, 0.1, 0.1, 1.0)},
                          {"colors", json::array()},
                          {"indices", json::array()}});
  }
  e["metadata"].push_back(KeyValue("tick", std::to_string(state.tick())));
  return json{{"deletions", json::array()}, {"entities", json::array({e})}}.dump();
}

}  // namespace footfall::bridge
