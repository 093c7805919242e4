// What a trial's video shows (footfall scenario --video), from the runner's records: the
// footsteps to mark at a moment and the caption. The drawing itself is footfall::viz.
#pragma once

#include <string>
#include <vector>

#include "footfall/viz/trial_video.hpp"
#include "scenario_run.hpp"

namespace footfall::sim {

/// The marks at this moment: the newest requested plan (blue), the newest revision that
/// came after it (orange: where the planner moved the steps), and every executed step
/// (green). `planned` is in arrival order, each plan starting at index 0.
std::vector<viz::FootMark> VideoFootMarks(const std::vector<PlannedStep>& planned, const std::vector<Touchdown>& touchdowns);

/// time, step and outcome at the top left; scenario, seed and the colour key at the bottom.
viz::Caption VideoCaption(const std::string& scenario, std::uint64_t seed, double time_s, int steps, const std::string& outcome);

/// `trial_<seed>.mp4` in `dir` (the report folder, or "" for the current folder).
std::string VideoPath(const std::string& dir, std::uint64_t seed);

}  // namespace footfall::sim
