// The traversable points as the data block of a sensor_msgs/PointCloud2 (for the
// adapter's /terrain/points): fields x, y, z, FLOAT32 (datatype 7), offsets 0, 4, 8,
// point_step 12, one row (height 1, width n), little-endian, is_dense true.
#pragma once

#include <cstdint>
#include <vector>

#include "footfall/mapping/point_set.hpp"

namespace footfall::mapping {

constexpr std::uint32_t kPackedPointStep = 12;  ///< bytes per point: x, y, z float32

/// Writes points.size points as interleaved float32 x, y, z into `data` (resized to
/// 12 * size; reuses its memory).
void PackPointsXyz32(const PointSet& points, std::vector<std::uint8_t>* data);

}  // namespace footfall::mapping
