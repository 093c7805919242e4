// A cv::Mat header over memory kept between frames: OpenCV outputs written into a header
// of the right size and type are not reallocated, so masks whose size changes from plane
// to plane stop costing an allocation each (private to the library).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace footfall::mapping {

/// A rows x cols Mat of `type` over *mem (grown, never shrunk; 8-byte aligned).
inline cv::Mat MatOver(std::vector<std::uint64_t>* mem, int rows, int cols, int type) {
  const std::size_t bytes = static_cast<std::size_t>(rows) * cols * CV_ELEM_SIZE(type);
  if (mem->size() * sizeof(std::uint64_t) < bytes) mem->resize(bytes / sizeof(std::uint64_t) + 1);
  return cv::Mat(rows, cols, type, mem->data());
}

}  // namespace footfall::mapping
