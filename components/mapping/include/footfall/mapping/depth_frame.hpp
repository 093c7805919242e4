// One depth image as the mapper reads it: a non-owning view, so an adapter can hand over a
// message's buffer without copying it.
#pragma once

#include <cstddef>
#include <string>

namespace footfall::mapping {

/// Pinhole intrinsics: pixel (u, v) with z-depth z is the point
/// ((u - cx) / fx * z, (v - cy) / fy * z, z) in the optical frame (z forward, x right, y down).
struct CameraIntrinsics {
  int width = 0;    ///< pixels
  int height = 0;   ///< pixels
  double fx = 0.0;  ///< focal length along u, pixels, > 0
  double fy = 0.0;  ///< focal length along v, pixels, > 0
  double cx = 0.0;  ///< principal point, pixels
  double cy = 0.0;  ///< principal point, pixels
};

/// A row-major float image of z-depth in metres; NaN, 0, inf or negative = no return.
struct DepthFrame {
  const float* depth_m = nullptr;  ///< pixel (u, v) at depth_m[v * row_stride + u]
  std::size_t size = 0;            ///< number of floats behind depth_m
  int row_stride = 0;              ///< floats per row; 0 = intrinsics.width
  CameraIntrinsics intrinsics;
  double stamp_s = 0.0;            ///< acquisition time, s (copied into the map)

  int Stride() const { return row_stride > 0 ? row_stride : intrinsics.width; }

  /// "" when the frame can be read, else why not (bad size, stride or intrinsics). Bad
  /// frames are data, not caller mistakes: the mapper answers them with an empty map.
  std::string Check() const;
};

}  // namespace footfall::mapping
