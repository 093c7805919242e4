// Random stepping-stone courses from a seed, like the paper's first experiment (Sec. VII:
// "three meters of scattered stepping stones displaced up to 0.3 m apart"): one stone per
// footstep, alternating left and right of the walking line, each jittered in position,
// size, height and yaw, between a start platform and a goal platform. The floor is
// forbidden.
#pragma once

#include <cstdint>

#include "footfall/sim/scenario.hpp"

namespace footfall::sim {

struct SteppingStoneCourseOptions {
  std::uint64_t seed = 1;        ///< same seed, same course
  double length_m = 3.0;         ///< length of the stone field along x, m, > 0
  double step_length_m = 0.275;  ///< mean forward distance between consecutive stones, m
  double step_jitter_m = 0.02;   ///< uniform +- jitter of each stone's x, m
  double lateral_offset_m = 0.10;  ///< stone centres at y = +-this (the hip half width), m
  double lateral_jitter_m = 0.03;  ///< uniform +- jitter of y, m
  double min_stone_size_m = 0.25;  ///< stone side lengths drawn in [min, max], m
  double max_stone_size_m = 0.35;
  double top_z_m = 0.10;           ///< mean stone top height above the floor, m
  double top_jitter_m = 0.03;      ///< uniform +- jitter of each top, m
  double max_yaw_rad = 0.2;        ///< uniform +- yaw of each stone, rad
  double max_gap_m = 0.30;         ///< largest edge-to-edge gap between same-side stones, m
  double platform_size_m = 0.7;    ///< square start and goal platforms (top at top_z_m), m
  double speed_mps = 0.3;
  double time_limit_s = 40.0;

  /// @throws std::invalid_argument naming the field.
  void Validate() const;
};

/// A validated scenario named "stepping_stones_seed<N>": platform "start" at the origin,
/// stones "s1".."sK", platform "goal"; goal.x at the goal platform's centre.
Scenario GenerateSteppingStones(const SteppingStoneCourseOptions& options);

}  // namespace footfall::sim
