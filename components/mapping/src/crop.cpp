#include "footfall/mapping/crop.hpp"

namespace footfall::mapping {

std::size_t CropToRegionOfInterest(const PointSet& in, const RegionOfInterest& roi, PointSet* out) {
  out->Reserve(in.size);
  const float x0 = static_cast<float>(roi.x_min), x1 = static_cast<float>(roi.x_max);
  const float y0 = static_cast<float>(roi.y_min), y1 = static_cast<float>(roi.y_max);
  const float z0 = static_cast<float>(roi.z_min), z1 = static_cast<float>(roi.z_max);
  const float* ix = in.x.data();
  const float* iy = in.y.data();
  const float* iz = in.z.data();
  float* ox = out->x.data();
  float* oy = out->y.data();
  float* oz = out->z.data();
  std::size_t n = 0;
  for (std::size_t i = 0; i < in.size; ++i) {
    // Branch-free compaction: always write, advance only when inside.
    const float x = ix[i], y = iy[i], z = iz[i];
    ox[n] = x;
    oy[n] = y;
    oz[n] = z;
    n += static_cast<std::size_t>((x >= x0) & (x < x1) & (y >= y0) & (y < y1) & (z >= z0) & (z <= z1));
  }
  out->size = n;
  return n;
}

}  // namespace footfall::mapping
