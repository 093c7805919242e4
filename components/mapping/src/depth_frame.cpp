#include "footfall/mapping/depth_frame.hpp"

#include <cmath>
#include <sstream>

namespace footfall::mapping {

std::string DepthFrame::Check() const {
  std::ostringstream why;
  const CameraIntrinsics& k = intrinsics;
  if (k.width <= 0 || k.height <= 0) {
    why << "empty frame: intrinsics.width = " << k.width << ", intrinsics.height = " << k.height;
  } else if (depth_m == nullptr || size == 0) {
    why << "empty frame: no depth data";
  } else if (!(std::isfinite(k.fx) && k.fx > 0.0) || !(std::isfinite(k.fy) && k.fy > 0.0)) {
    why << "bad intrinsics: fx = " << k.fx << ", fy = " << k.fy << " (must be > 0)";
  } else if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    why << "bad intrinsics: cx = " << k.cx << ", cy = " << k.cy;
  } else if (row_stride != 0 && row_stride < k.width) {
    why << "bad frame: row_stride = " << row_stride << " < width = " << k.width;
  } else {
    const std::size_t need =
        static_cast<std::size_t>(Stride()) * static_cast<std::size_t>(k.height - 1) +
        static_cast<std::size_t>(k.width);
    if (size < need) {
      why << "bad frame: size = " << size << " floats, " << k.width << " x " << k.height
          << " with row_stride " << Stride() << " needs " << need;
    }
  }
  return why.str();
}

}  // namespace footfall::mapping
