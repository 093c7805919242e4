// What "the same output" means for a lock-step replay: the CDR bytes, byte for byte, of
// everything but the fields that measure the computer rather than the computation. Those
// are wall-clock durations, different on every run of the same inputs:
// - footfall/msg/TerrainMap.processing_time_us (the mapper's time for the frame),
// - footfall/msg/FootstepPlan.planning_time_us (the planner's time for the plan).
// Everything else (stamps, sequence numbers, regions, grid, octree, steps, scores, sample
// counts) is a function of the inputs and the simulated clock, and must repeat.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "footfall/bag/raw_dds.hpp"

namespace footfall::bag {

/// `cdr` (a sample of `dds_type`) with the wall-clock fields above set to 0 and
/// re-serialised; other types unchanged. Bytes that do not decode are returned unchanged
/// (they then compare unequal to any decodable sample).
RawSample MaskWallClockFields(const std::string& dds_type, const std::uint8_t* cdr, std::size_t size);

/// Where two samples first differ (byte offset), or -1 when they are equal.
long FirstDifference(const RawSample& a, const RawSample& b);

}  // namespace footfall::bag
