// The robot's links in Foxglove's 3D panel: entity "robot" of /footfall/scene, made from
// /robot/state (footfall_msgs RobotState) with the control library's forward kinematics
// (control::LegIk::Forward, docs/robot_model.md), so the panel shows the legs as the
// controller believes them to be, placed in the world by /tf's `pelvis` frame.
//
// The entity is in frame "pelvis" and frame-locked (it moves with the pelvis transform),
// stamped with the state's stamp, and holds:
// - cubes: the torso (biped.xml's "torso" geom: 0.20 x 0.30 x 0.50 m, its centre 0.20 m
//   above the pelvis origin; translucent, the hips are inside it), then the left and the
//   right foot (RobotModel's foot box: foot_length x foot_width, 2 (ankle_height -
//   foot_com_below_ankle) thick, centred foot_com_below_ankle below the ankle, in the
//   foot's orientation);
// - cylinders: left thigh, left shank, right thigh, right shank, each from joint centre to
//   joint centre (hip -> knee, knee -> ankle), its z axis pointing up the leg (from the
//   lower joint to the upper), 0.10 and 0.08 m across (biped.xml's capsules);
// - lines: per leg (left, then right) a LINE_STRIP hip -> knee -> ankle -> sole centre,
//   the skeleton, visible through the translucent torso.
// Joint angles are RobotState.joint_position in robot_model.md's order, read the way the
// walking controller reads them (control::JointVector, leg `side` the 6 joints from
// kJointsPerLeg * Index(side)). A state whose frame_id is not "pelvis" or whose joint
// positions are not all finite is refused: counted, nothing drawn. States are drawn at
// most once per `period_s` of their stamps (the controller's 500 Hz is more than a
// viewer needs); a stamp earlier than the last drawn one (a replay restarted) is drawn.
#pragma once

#include <cstdint>
#include <string>

#include "footfall/control/leg_ik.hpp"
#include "footfall/control/robot_model.hpp"
#include "footfall_msgs/types.hpp"

namespace footfall::bridge {

inline constexpr const char* kRobotStateTopic = "/robot/state";
inline constexpr const char* kRobotEntity = "robot";

struct RobotSceneStats {
  std::uint64_t drawn = 0;      ///< states that became an entity
  std::uint64_t refused = 0;    ///< states refused (frame, non-finite joint)
  std::uint64_t throttled = 0;  ///< valid states within period_s of the last drawn
  std::string last_refusal;     ///< why the last refused state was refused
};

/// Turns RobotStates into SceneUpdate JSON with the "robot" entity. Not thread-safe.
class RobotSceneBuilder {
 public:
  /// @throws std::invalid_argument if the model is invalid or period_s is not in [0, 3600] s.
  explicit RobotSceneBuilder(const control::RobotModel& model = control::RobotModel(), double period_s = 0.02);

  /// The update for a state, or "" when it is refused or throttled (see above).
  std::string OnRobotState(const footfall::msg::RobotState& state);

  const RobotSceneStats& stats() const { return stats_; }
  const control::LegIk& ik() const { return ik_; }

 private:
  control::LegIk ik_;
  std::int64_t period_ns_;  // stamps compared in whole nanoseconds: 20 ms is 20 ms exactly
  bool drawn_any_ = false;
  std::int64_t last_drawn_ns_ = 0;
  RobotSceneStats stats_;
};

}  // namespace footfall::bridge
