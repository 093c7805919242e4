#include "footfall/mapping/point_cloud_packing.hpp"

#include <cstring>

namespace footfall::mapping {

void PackPointsXyz32(const PointSet& points, std::vector<std::uint8_t>* data) {
  static_assert(sizeof(float) == 4, "float32 expected");
  data->resize(static_cast<std::size_t>(kPackedPointStep) * points.size);
  std::uint8_t* out = data->data();
  for (std::size_t i = 0; i < points.size; ++i, out += kPackedPointStep) {
    std::memcpy(out, &points.x[i], 4);  // x86 and ARM hosts are little-endian
    std::memcpy(out + 4, &points.y[i], 4);
    std::memcpy(out + 8, &points.z[i], 4);
  }
}

}  // namespace footfall::mapping
