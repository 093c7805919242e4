#include "footfall/mapping/depth_to_points.hpp"

#include <cmath>

namespace footfall::mapping {

DepthConversionStats DepthToPoints(const DepthFrame& frame, const Eigen::Isometry3d& base_T_optical,
                                   double min_depth_m, double max_depth_m, PointSet* out) {
  const CameraIntrinsics& k = frame.intrinsics;
  DepthConversionStats st;
  st.pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  out->Reserve(st.pixels);
  // p = R (z (xn, yn, 1)) + t = t + z (R0 xn + (R1 yn + R2)): the bracket is per row.
  const Eigen::Matrix3f R = base_T_optical.linear().cast<float>();
  const Eigen::Vector3f t = base_T_optical.translation().cast<float>();
  const float inv_fx = static_cast<float>(1.0 / k.fx), inv_fy = static_cast<float>(1.0 / k.fy);
  const float cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
  const float zmin = static_cast<float>(min_depth_m), zmax = static_cast<float>(max_depth_m);
  const float r00 = R(0, 0), r10 = R(1, 0), r20 = R(2, 0);
  float* ox = out->x.data();
  float* oy = out->y.data();
  float* oz = out->z.data();
  std::size_t n = 0;
  const int stride = frame.Stride();
  for (int v = 0; v < k.height; ++v) {
    const float yn = (static_cast<float>(v) - cy) * inv_fy;
    const float bx = R(0, 1) * yn + R(0, 2), by = R(1, 1) * yn + R(1, 2), bz = R(2, 1) * yn + R(2, 2);
    const float* row = frame.depth_m + static_cast<std::size_t>(v) * static_cast<std::size_t>(stride);
    for (int u = 0; u < k.width; ++u) {
      const float z = row[u];
      if (!(z >= zmin && z <= zmax)) {  // NaN fails both comparisons
        if (std::isfinite(z) && z > 0.0f)
          ++st.out_of_range;
        else
          ++st.no_return;
        continue;
      }
      const float xn = (static_cast<float>(u) - cx) * inv_fx;
      ox[n] = t.x() + z * (r00 * xn + bx);
      oy[n] = t.y() + z * (r10 * xn + by);
      oz[n] = t.z() + z * (r20 * xn + bz);
      ++n;
    }
  }
  out->size = n;
  st.valid = n;
  return st;
}

}  // namespace footfall::mapping
