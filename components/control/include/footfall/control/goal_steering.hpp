// Where to point the walk command so the robot reaches a goal point (issue 10, "goals
// anywhere, and turning"). The robot turns while it walks: each step turns its sole at most
// the reachable region's toe-out (paper Sec. V), so at walking speed it cannot follow an
// arc tighter than a minimum turning radius. A goal inside one of the two circles of that
// radius tangent to the heading is never met by turning harder: the robot circles it. Seen on `turn_flat` before this existed: 3 of 10 free-running trials and 1 of
// 10 lock-step ones orbited the goal at 1.1-1.6 m until the time limit.
//
// So the robot walks straight on until the goal can be turned onto, then turns (Dubins's
// way out of a target inside the turning circle). Two alternatives were measured and are
// worse on `turn_flat` (lock step, 20 trials): stepping sideways straight at the goal (13 of
// 20: the depth camera looks ahead, so sideways footholds are off the map and the robot
// shuffles), and turning in place with no velocity (18 of 20: the planner's safety score
// pulls the feet forward into the mapped area, so it still circles).
#pragma once

#include <Eigen/Core>

namespace footfall::control {

struct GoalSteeringOptions {
  /// rad, how far the commanded direction may turn from the base's heading (a walker turns
  /// while it walks; the planner's yaw cost and reachable region turn the feet).
  double max_heading_error_rad = 0.7;
  /// m, the tightest arc the robot follows at walking speed while turning at
  /// max_heading_error_rad (measured about 1.0 m at 0.7 rad on flat ground).
  double min_turn_radius_m = 1.0;
  /// >= 1: a goal that needed walking on must be reachable on an arc this much wider than
  /// min_turn_radius_m before the turn starts again (hysteresis, so the mode does not
  /// chatter on the boundary as the CoM sways).
  double resume_margin = 1.3;
};

enum class SteeringMode { kArc, kWalkOn };

struct SteeringCommand {
  double heading = 0.0;  ///< rad, world yaw of the commanded walking direction
  SteeringMode mode = SteeringMode::kArc;
  double bearing_error = 0.0;  ///< rad, the goal's bearing from the base's heading, (-pi, pi]
};

/// The walking direction toward a goal `to` (goal minus CoM, world x-y) from a base with
/// world yaw `yaw`. kArc: the bearing, clamped to max_heading_error_rad. kWalkOn: straight
/// ahead, because the goal is beyond max_heading_error_rad and inside a turning circle: the
/// arc through it tangent to the heading, radius |to| / (2 sin|bearing|), is tighter than
/// min_turn_radius_m (or, after `previous` kWalkOn, than resume_margin times it).
SteeringCommand SteerTowardGoal(double yaw, const Eigen::Vector2d& to, const GoalSteeringOptions& options,
                                SteeringMode previous = SteeringMode::kArc);

}  // namespace footfall::control
