// A footstep as the planner handles it: which foot, and the sole centre's pose.
//
// Frame: the levelled base frame of the terrain map (SteppableGeometry), x forward, y left,
// z up. Units: metres, radians.
#pragma once

#include <cstdint>

namespace footfall::planning {

/// Which foot. The values match footfall/msg/Footstep.idl (0 = left, 1 = right).
enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };

inline Side Other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
inline const char* ToString(Side s) { return s == Side::kLeft ? "left" : "right"; }

struct Footstep {
  Side side = Side::kLeft;
  double x = 0.0;    ///< sole centre, m
  double y = 0.0;    ///< m
  double z = 0.0;    ///< sole height (the surface under it), m
  double yaw = 0.0;  ///< heading of the foot's long axis, rad
  int region = -1;   ///< terrain region it stands on (PlanarRegion::id), -1 unknown
  double safety = 0.0;  ///< this foot's Eq. 2 term, normalised to [0, 1] (0 = not scored)
};

}  // namespace footfall::planning
