// Footstep plans for the control tests: straight walks in the controller's world frame.
#pragma once

#include <vector>

#include "footfall/control/types.hpp"

namespace footfall::control::testing {

/// `count` steps forward, footholds `step_length` m apart in x, alternating from `first`,
/// feet `width` apart about y0, from feet at x = x0; the last step joins the other foot.
/// Speed: step_length / (ss + ds).
inline std::vector<Footstep> StraightWalk(int count, double step_length, double x0 = 0.0,
                                          Side first = Side::kLeft, double width = 0.2,
                                          double ss = 0.5, double ds = 0.2,
                                          double swing_height = 0.05, double y0 = 0.0) {
  std::vector<Footstep> steps;
  Side side = first;
  for (int i = 0; i < count; ++i) {
    const bool last = i == count - 1 && count > 1;
    const double x = x0 + (last ? i : i + 1) * step_length;
    Footstep s;
    s.side = side;
    s.pose.position = Eigen::Vector3d(x, y0 + (side == Side::kLeft ? 0.5 : -0.5) * width, 0.0);
    s.single_support_s = ss;
    s.double_support_s = ds;
    s.swing_height = swing_height;
    steps.push_back(s);
    side = Other(side);
  }
  return steps;
}

}  // namespace footfall::control::testing
