// Stage 1 of Sec. IV: "The raw point cloud of the terrain ... is first transformed to the
// robot's base frame to fit the orientation of the world."
#pragma once

#include <Eigen/Geometry>
#include <cstddef>

#include "footfall/mapping/depth_conversion_stats.hpp"
#include "footfall/mapping/depth_frame.hpp"
#include "footfall/mapping/point_set.hpp"

namespace footfall::mapping {

/// Back-projects every valid pixel, p_opt = z ((u - cx) / fx, (v - cy) / fy, 1), and moves
/// it into the levelled base frame, p = base_T_optical p_opt. `out` grows to
/// width * height once and is reused. `frame` must pass frame.Check().
DepthConversionStats DepthToPoints(const DepthFrame& frame, const Eigen::Isometry3d& base_T_optical,
                                   double min_depth_m, double max_depth_m, PointSet* out);

}  // namespace footfall::mapping
