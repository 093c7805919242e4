#include "footfall/control/goal_steering.hpp"

#include <algorithm>
#include <cmath>

namespace footfall::control {

SteeringCommand SteerTowardGoal(double yaw, const Eigen::Vector2d& to, const GoalSteeringOptions& o,
                                SteeringMode previous) {
  SteeringCommand c;
  const double bearing = std::atan2(to.y(), to.x()) - yaw;
  c.bearing_error = std::atan2(std::sin(bearing), std::cos(bearing));
  const double e = std::abs(c.bearing_error);
  const double d = to.norm();
  // Pure pursuit's arc: a circle tangent to the heading through the goal has chord d at
  // angle e to the tangent, so radius d / (2 sin e). It is tighter than the turning radius
  // exactly when the goal lies inside one of the two turning circles (centres a radius to
  // either side), which is where turning toward it circles it. A goal behind and outside
  // them is reached by turning round (a U-turn), so it needs no case of its own.
  const double radius = (previous == SteeringMode::kWalkOn ? o.resume_margin : 1.0) * o.min_turn_radius_m;
  const bool arc_too_tight = d < 2.0 * radius * std::sin(e);
  if (e > o.max_heading_error_rad && arc_too_tight) {
    c.mode = SteeringMode::kWalkOn;
    c.heading = yaw;
  } else {
    c.mode = SteeringMode::kArc;
    c.heading = yaw + std::clamp(c.bearing_error, -o.max_heading_error_rad, o.max_heading_error_rad);
  }
  return c;
}

}  // namespace footfall::control
