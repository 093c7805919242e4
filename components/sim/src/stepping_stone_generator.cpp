#include "footfall/sim/stepping_stone_generator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace footfall::sim {
namespace {

[[noreturn]] void Reject(const std::string& field, double value, const std::string& why) {
  std::ostringstream os;
  os << "SteppingStoneCourseOptions." << field << " = " << value << ": " << why;
  throw std::invalid_argument(os.str());
}

// A uniform draw in [lo, hi] from the raw 64-bit stream: std::uniform_real_distribution's
// output is not specified across standard libraries, this is.
double Uniform(std::mt19937_64* rng, double lo, double hi) {
  const double u = static_cast<double>((*rng)() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

}  // namespace

void SteppingStoneCourseOptions::Validate() const {
  if (!(length_m > 0)) Reject("length_m", length_m, "must be > 0");
  if (!(step_length_m > 0)) Reject("step_length_m", step_length_m, "must be > 0");
  if (!(step_jitter_m >= 0)) Reject("step_jitter_m", step_jitter_m, "must be >= 0");
  if (!(lateral_jitter_m >= 0)) Reject("lateral_jitter_m", lateral_jitter_m, "must be >= 0");
  if (!(min_stone_size_m > 0)) Reject("min_stone_size_m", min_stone_size_m, "must be > 0");
  if (!(max_stone_size_m >= min_stone_size_m))
    Reject("max_stone_size_m", max_stone_size_m, "must be >= min_stone_size_m");
  if (!(top_z_m - top_jitter_m > 0)) Reject("top_z_m", top_z_m, "must exceed top_jitter_m");
  if (!(top_jitter_m >= 0)) Reject("top_jitter_m", top_jitter_m, "must be >= 0");
  if (!(max_yaw_rad >= 0)) Reject("max_yaw_rad", max_yaw_rad, "must be >= 0");
  if (!(max_gap_m > 0)) Reject("max_gap_m", max_gap_m, "must be > 0");
  if (!(platform_size_m >= 0.5)) Reject("platform_size_m", platform_size_m, "must be >= 0.5");
  if (!(speed_mps > 0)) Reject("speed_mps", speed_mps, "must be > 0");
  if (!(time_limit_s > 0)) Reject("time_limit_s", time_limit_s, "must be > 0");
}

Scenario GenerateSteppingStones(const SteppingStoneCourseOptions& o) {
  o.Validate();
  std::mt19937_64 rng(o.seed);
  Scenario s;
  s.name = "stepping_stones_seed" + std::to_string(o.seed);
  s.seed = o.seed;
  s.time_limit_s = o.time_limit_s;
  s.forbidden_ground = true;
  s.robot.speed = o.speed_mps;
  const double half_platform = 0.5 * o.platform_size_m;
  TerrainBoxSpec start;
  start.name = "start";
  start.center = {0.0, 0.0, 0.5 * o.top_z_m};
  start.size = {o.platform_size_m, o.platform_size_m, o.top_z_m};
  s.terrain.push_back(start);

  // Footstep k lands at x_k = k * step; the first stone is the first footstep whose stone
  // clears the start platform by a few centimetres.
  const double field_end = half_platform + o.length_m;
  double last_far[2] = {half_platform, half_platform};
  int stone = 0;
  for (int k = 1;; ++k) {
    const int side = k % 2;  // 1: left (+y), 0: right
    const double sx = Uniform(&rng, o.min_stone_size_m, o.max_stone_size_m);
    const double sy = Uniform(&rng, o.min_stone_size_m, std::min(o.max_stone_size_m, 0.30));
    double x = k * o.step_length_m + Uniform(&rng, -o.step_jitter_m, o.step_jitter_m);
    const double y = (side ? 1 : -1) * o.lateral_offset_m +
                     Uniform(&rng, -o.lateral_jitter_m, o.lateral_jitter_m);
    const double top = o.top_z_m + Uniform(&rng, -o.top_jitter_m, o.top_jitter_m);
    const double yaw = Uniform(&rng, -o.max_yaw_rad, o.max_yaw_rad);
    if (x - 0.5 * sx < half_platform + 0.03) continue;  // this step is still on the platform
    if (x + 0.5 * sx > field_end) break;
    // Keep the gap to the previous stone on this side within max_gap_m.
    const double gap = (x - 0.5 * sx) - last_far[side];
    if (gap > o.max_gap_m) x -= gap - o.max_gap_m;
    TerrainBoxSpec b;
    b.name = "s" + std::to_string(++stone);
    b.center = {x, y, 0.5 * top};
    b.size = {sx, sy, top};
    b.yaw = yaw;
    s.terrain.push_back(b);
    last_far[side] = x + 0.5 * sx;
  }
  TerrainBoxSpec goal;
  goal.name = "goal";
  const double goal_x = std::max(last_far[0], last_far[1]) + 0.05 + half_platform;
  goal.center = {goal_x, 0.0, 0.5 * o.top_z_m};
  goal.size = {o.platform_size_m, o.platform_size_m, o.top_z_m};
  s.terrain.push_back(goal);
  s.goal_x = goal_x;
  ValidateScenario(s);
  return s;
}

}  // namespace footfall::sim
