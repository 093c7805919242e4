// Course families: random courses nobody tuned for, each from a documented family of
// terrain and a seed (the same seed gives the same course, byte for byte), written as
// scenario files (`footfall scenario generate`, docs/scenarios.md "Course families").
//
// Every course runs straight along +x (the controller cannot turn yet): a start platform
// (front edge at x = 0.13 m, top 0.10 m; the robot stands at the origin), the family's
// terrain, a goal platform (0.7 x 0.8 m) whose centre is a point goal (radius 0.3 m). The
// floor is forbidden. Left foot first; where a family lays one stone per footstep, stone
// s<k> is for step k (step 1 = the first step off the start platform).
//
// The ranges are chosen so the robot can walk every course: the 0.22 x 0.12 m sole with
// its validity points 1 cm inside a stone (planner `min_edge_distance`), steps of at most
// 0.35 m forward from the support foot (`max_step_x`; the families stay at or below
// 0.31 m centre to centre), lateral centre distance 0.10-0.32 m, 0.15 m up or down, and a
// swing apex 5 cm above the higher of its two footholds (`swing_height`; the planner sends
// no terrain height in between, so a stance stone must not stand much above the footholds
// the swing foot moves between: `max_rise_m` below). Each family's comment says which
// constraint bounds which range. Options outside their validation range throw.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "footfall/sim/scenario.hpp"

namespace footfall::sim {

/// What every family shares. Visit order = the file header's order.
struct CourseFrameOptions {
  double length_m = 3.0;        ///< terrain length along x between the platforms, m
  double speed_mps = 0.3;       ///< commanded walking speed, m/s
  double time_limit_s = 40.0;   ///< s
  double goal_radius_m = kDefaultGoalRadiusM;  ///< point goal at the goal platform's centre, m

  template <class F>
  void Visit(F&& f) {
    f("length_m", length_m, 1.0, 6.0, "terrain length along x between the platforms, m");
    f("speed_mps", speed_mps, 0.1, 0.5, "commanded walking speed, m/s");
    f("time_limit_s", time_limit_s, 10.0, 600.0, "time limit, s");
    f("goal_radius_m", goal_radius_m, 0.1, 0.35, "point goal radius around the goal platform's centre, m");
  }
};

/// `staggered`: one stone per footstep alternating left and right, tops +-4 cm around
/// 0.12 m (a step changes height by up to 8 cm). Feasibility: a stance stone stands at most
/// `max_rise_m` above the higher of the two stones the swing foot moves between (the apex
/// is 5 cm over the higher foothold and the swing passes beside the stance stone).
struct StaggeredOptions {
  CourseFrameOptions frame;
  double step_length_m = 0.27;   ///< mean x distance between consecutive stones, m
  double step_jitter_m = 0.02;   ///< +- on each stone's x, m
  double lateral_offset_m = 0.11;  ///< stone centres at y = +-this, m
  double lateral_jitter_m = 0.02;  ///< +- on y, m
  double min_length_m = 0.26, max_length_m = 0.32;  ///< stone size along x, m
  double min_width_m = 0.22, max_width_m = 0.26;    ///< stone size along y, m
  double mid_top_m = 0.12;       ///< tops in [mid_top - top_range, mid_top + top_range], m
  double top_range_m = 0.04;
  double max_yaw_rad = 0.15;     ///< +- stone yaw, rad
  double max_rise_m = 0.025;     ///< stance stone above the swing's higher foothold, m

  template <class F>
  void Visit(F&& f) {
    frame.Visit(f);
    f("step_length_m", step_length_m, 0.22, 0.31, "mean x distance between consecutive stones, m");
    f("step_jitter_m", step_jitter_m, 0.0, 0.02, "+- on each stone's x, m");
    f("lateral_offset_m", lateral_offset_m, 0.08, 0.14, "stone centres at y = +-this, m");
    f("lateral_jitter_m", lateral_jitter_m, 0.0, 0.03, "+- on y, m");
    f("min_length_m", min_length_m, 0.26, 0.40, "stone size along x, lower end, m");
    f("max_length_m", max_length_m, 0.26, 0.40, "stone size along x, upper end, m");
    f("min_width_m", min_width_m, 0.18, 0.30, "stone size along y, lower end, m");
    f("max_width_m", max_width_m, 0.18, 0.30, "stone size along y, upper end, m");
    f("mid_top_m", mid_top_m, 0.08, 0.20, "middle of the stone tops, m");
    f("top_range_m", top_range_m, 0.0, 0.05, "tops within +-this of mid_top_m, m");
    f("max_yaw_rad", max_yaw_rad, 0.0, 0.25, "+- stone yaw, rad");
    f("max_rise_m", max_rise_m, 0.0, 0.03, "stance stone above the higher swing foothold, m");
  }
};

/// `rotated_line`: one line of large stones on the walking line, each carrying both feet,
/// yawed up to +-0.35 rad, tops +-1.5 cm. The x gap between consecutive stones, measured
/// along every line |y| <= 0.16 m (the outer edges of the feet), is within [min_gap,
/// max_gap]: a foot crosses a gap of 0.06 m from 1 cm behind one edge to 1 cm past the next
/// with a 0.30 m step, plus up to 0.044 m when the sole is not turned to the slanted edges
/// (still under the 0.35 m reach).
struct RotatedLineOptions {
  CourseFrameOptions frame;
  double min_length_m = 0.40, max_length_m = 0.50;  ///< stone size along its own x, m
  double min_width_m = 0.50, max_width_m = 0.60;    ///< along its own y, m
  double max_yaw_rad = 0.35;     ///< +- stone yaw, rad
  double min_gap_m = 0.02, max_gap_m = 0.06;  ///< x gap along |y| <= feet_band_m, m
  double feet_band_m = 0.16;     ///< half width of the band the feet use, m
  double lateral_jitter_m = 0.02;  ///< +- on the stone centre's y, m
  double mid_top_m = 0.10, top_range_m = 0.015;  ///< tops in mid +- range, m

  template <class F>
  void Visit(F&& f) {
    frame.Visit(f);
    f("min_length_m", min_length_m, 0.36, 0.80, "stone size along its own x, lower end, m");
    f("max_length_m", max_length_m, 0.36, 0.80, "stone size along its own x, upper end, m");
    f("min_width_m", min_width_m, 0.45, 0.80, "stone size along its own y, lower end, m");
    f("max_width_m", max_width_m, 0.45, 0.80, "stone size along its own y, upper end, m");
    f("max_yaw_rad", max_yaw_rad, 0.0, 0.40, "+- stone yaw, rad");
    f("min_gap_m", min_gap_m, 0.0, 0.06, "x gap between stones along the feet band, lower end, m");
    f("max_gap_m", max_gap_m, 0.0, 0.06, "x gap between stones along the feet band, upper end, m");
    f("feet_band_m", feet_band_m, 0.10, 0.20, "half width of the band the feet use, m");
    f("lateral_jitter_m", lateral_jitter_m, 0.0, 0.05, "+- on the stone centre's y, m");
    f("mid_top_m", mid_top_m, 0.06, 0.20, "middle of the stone tops, m");
    f("top_range_m", top_range_m, 0.0, 0.03, "tops within +-this of mid_top_m, m");
  }
};

/// `touching`: two columns of tiles (left y in [0, column_width], right the mirror) laid
/// edge to edge along x with staggered joints, and every pair of touching tiles (the start
/// platform included) differs in top height by 1-2 cm: the mapper must keep near-equal
/// neighbours apart. Tiles are at least 0.30 m long, so a 0.22 m sole fits on one with
/// 6 cm to spare. Both columns end at the field's end (max_length >= 1.5 min_length lets
/// every column length from 2 min_length up be tiled); the goal platform stands goal_gap_m
/// apart.
struct TouchingOptions {
  CourseFrameOptions frame;
  double min_length_m = 0.30, max_length_m = 0.45;  ///< tile size along x, m
  double column_width_m = 0.26;  ///< tile size along y, m (each foot inside one column)
  double min_step_m = 0.01, max_step_m = 0.02;  ///< top difference between touching tiles, m
  double min_top_m = 0.06, max_top_m = 0.15;    ///< every tile top within these, m
  double goal_gap_m = 0.05;      ///< x gap before the goal platform, m

  template <class F>
  void Visit(F&& f) {
    frame.Visit(f);
    f("min_length_m", min_length_m, 0.28, 0.60, "tile size along x, lower end, m");
    f("max_length_m", max_length_m, 0.28, 0.60, "tile size along x, upper end, m");
    f("column_width_m", column_width_m, 0.22, 0.35, "tile size along y, m");
    f("min_step_m", min_step_m, 0.0, 0.03, "top difference between touching tiles, lower end, m");
    f("max_step_m", max_step_m, 0.0, 0.03, "top difference between touching tiles, upper end, m");
    f("min_top_m", min_top_m, 0.04, 0.20, "lowest tile top, m");
    f("max_top_m", max_top_m, 0.04, 0.20, "highest tile top, m");
    f("goal_gap_m", goal_gap_m, 0.0, 0.10, "x gap before the goal platform, m");
  }
};

/// `sparse`: one small stone per footstep, alternating sides, each a few cm longer and
/// wider than the sole (0.26-0.29 x 0.19-0.22 m: 2-3.5 cm to spare at heel and toe before
/// the planner's 1 cm margin), 0.27-0.31 m apart along x: steps near the 0.3 m the
/// controller walks well and under the planner's 0.35 m reach.
struct SparseOptions {
  CourseFrameOptions frame;
  double min_step_m = 0.27, max_step_m = 0.31;  ///< x distance between consecutive stones, m
  double lateral_offset_m = 0.10;  ///< stone centres at y = +-this, m
  double lateral_jitter_m = 0.01;  ///< +- on y, m
  double min_length_m = 0.26, max_length_m = 0.29;  ///< stone size along x, m
  double min_width_m = 0.19, max_width_m = 0.22;    ///< along y, m
  double mid_top_m = 0.10, top_range_m = 0.01;  ///< tops in mid +- range, m
  double max_yaw_rad = 0.05;     ///< +- stone yaw, rad

  template <class F>
  void Visit(F&& f) {
    frame.Visit(f);
    f("min_step_m", min_step_m, 0.22, 0.31, "x distance between consecutive stones, lower end, m");
    f("max_step_m", max_step_m, 0.22, 0.31, "x distance between consecutive stones, upper end, m");
    f("lateral_offset_m", lateral_offset_m, 0.08, 0.14, "stone centres at y = +-this, m");
    f("lateral_jitter_m", lateral_jitter_m, 0.0, 0.03, "+- on y, m");
    f("min_length_m", min_length_m, 0.25, 0.40, "stone size along x, lower end, m");
    f("max_length_m", max_length_m, 0.25, 0.40, "stone size along x, upper end, m");
    f("min_width_m", min_width_m, 0.15, 0.30, "stone size along y, lower end, m");
    f("max_width_m", max_width_m, 0.15, 0.30, "stone size along y, upper end, m");
    f("mid_top_m", mid_top_m, 0.06, 0.20, "middle of the stone tops, m");
    f("top_range_m", top_range_m, 0.0, 0.03, "tops within +-this of mid_top_m, m");
    f("max_yaw_rad", max_yaw_rad, 0.0, 0.15, "+- stone yaw, rad");
  }
};

/// `kinked_beam`: a narrow beam (0.28-0.34 m wide, so the feet walk closer than the hips)
/// of 2-3 straight segments joined edge to edge at one height, each segment shifted
/// sideways by 4-8 cm against the one before (random side): a lateral kink that needs no
/// change of heading. (A kink in yaw would need the robot to turn; this family has none.)
/// Where two segments join, at least width - offset (>= 0.20 m) is common to both.
struct KinkedBeamOptions {
  CourseFrameOptions frame;
  double min_width_m = 0.28, max_width_m = 0.34;  ///< beam width, m
  int min_kinks = 1, max_kinks = 2;               ///< lateral kinks (segments - 1)
  double min_offset_m = 0.04, max_offset_m = 0.08;  ///< sideways shift per kink, m
  double min_segment_m = 0.8;    ///< shortest segment, m
  double top_m = 0.10;           ///< beam top, m

  template <class F>
  void Visit(F&& f) {
    frame.Visit(f);
    f("min_width_m", min_width_m, 0.26, 0.50, "beam width, lower end, m");
    f("max_width_m", max_width_m, 0.26, 0.50, "beam width, upper end, m");
    f("min_kinks", min_kinks, 0, 4, "lateral kinks, lower end");
    f("max_kinks", max_kinks, 0, 4, "lateral kinks, upper end");
    f("min_offset_m", min_offset_m, 0.0, 0.10, "sideways shift per kink, lower end, m");
    f("max_offset_m", max_offset_m, 0.0, 0.10, "sideways shift per kink, upper end, m");
    f("min_segment_m", min_segment_m, 0.4, 3.0, "shortest segment, m");
    f("top_m", top_m, 0.06, 0.20, "beam top, m");
  }
};

/// `moving`: regular stones one per footstep (like moving_stone.yaml) and 1-2 scripted
/// events, each pulling the stone of step k (k >= 3) by 4-8 cm along x (forward or back)
/// and up to +-3 cm along y, at 10-40% of the swing onto it, over 0.05-0.15 s. A move is
/// kept only when the moved stone overlaps no other and its back edge stays within
/// max_reach_gap_m (along x) of the stone before it, and its front edge of the stone
/// after: a foot 1 cm inside both edges then steps at most 0.24 + 0.09 = 0.33 m.
struct MovingStoneOptions {
  CourseFrameOptions frame;
  double min_step_m = 0.28, max_step_m = 0.30;  ///< x distance between consecutive stones, m
  double lateral_offset_m = 0.12;  ///< stone centres at y = +-this, m
  double min_length_m = 0.28, max_length_m = 0.32;  ///< stone size along x, m
  double min_width_m = 0.22, max_width_m = 0.24;    ///< along y, m
  double mid_top_m = 0.10, top_range_m = 0.015;   ///< tops in mid +- range, m
  int min_events = 1, max_events = 2;
  double min_move_m = 0.04, max_move_m = 0.08;  ///< |move along x|, m
  double max_lateral_move_m = 0.03;             ///< +- move along y, m
  double min_fraction = 0.1, max_fraction = 0.4;  ///< of the swing onto the stone
  double min_over_s = 0.05, max_over_s = 0.15;    ///< duration of the pull, s
  double max_reach_gap_m = 0.09;  ///< x gap to the stone before / after, after the move, m

  template <class F>
  void Visit(F&& f) {
    frame.Visit(f);
    f("min_step_m", min_step_m, 0.24, 0.31, "x distance between consecutive stones, lower end, m");
    f("max_step_m", max_step_m, 0.24, 0.31, "x distance between consecutive stones, upper end, m");
    f("lateral_offset_m", lateral_offset_m, 0.08, 0.14, "stone centres at y = +-this, m");
    f("min_length_m", min_length_m, 0.26, 0.40, "stone size along x, lower end, m");
    f("max_length_m", max_length_m, 0.26, 0.40, "stone size along x, upper end, m");
    f("min_width_m", min_width_m, 0.18, 0.30, "stone size along y, lower end, m");
    f("max_width_m", max_width_m, 0.18, 0.30, "stone size along y, upper end, m");
    f("mid_top_m", mid_top_m, 0.06, 0.20, "middle of the stone tops, m");
    f("top_range_m", top_range_m, 0.0, 0.03, "tops within +-this of mid_top_m, m");
    f("min_events", min_events, 1, 3, "scripted stone moves, lower end");
    f("max_events", max_events, 1, 3, "scripted stone moves, upper end");
    f("min_move_m", min_move_m, 0.0, 0.10, "|move along x|, lower end, m");
    f("max_move_m", max_move_m, 0.0, 0.10, "|move along x|, upper end, m");
    f("max_lateral_move_m", max_lateral_move_m, 0.0, 0.05, "+- move along y, m");
    f("min_fraction", min_fraction, 0.0, 0.6, "of the swing onto the stone, lower end");
    f("max_fraction", max_fraction, 0.0, 0.6, "of the swing onto the stone, upper end");
    f("min_over_s", min_over_s, 0.0, 0.3, "duration of the pull, lower end, s");
    f("max_over_s", max_over_s, 0.0, 0.3, "duration of the pull, upper end, s");
    f("max_reach_gap_m", max_reach_gap_m, 0.0, 0.10, "x gap to the neighbouring stones after the move, m");
  }
};

/// One course of each family from a seed. @throws std::invalid_argument naming the option
/// out of its range (ranges: each struct's Visit).
/// `family` names the course ("staggered"; "fast" for the 0.4 m/s spacing).
Scenario GenerateStaggered(const StaggeredOptions& options, std::uint64_t seed, const char* family = "staggered");
Scenario GenerateRotatedLine(const RotatedLineOptions& options, std::uint64_t seed);
Scenario GenerateTouching(const TouchingOptions& options, std::uint64_t seed);
Scenario GenerateSparse(const SparseOptions& options, std::uint64_t seed);
Scenario GenerateKinkedBeam(const KinkedBeamOptions& options, std::uint64_t seed);
Scenario GenerateMovingStones(const MovingStoneOptions& options, std::uint64_t seed);

/// The families by name, in the order `mixed` draws from; "mixed" last.
const std::vector<std::string>& CourseFamilyNames();

/// For `mixed`: the family a seed draws (uniformly among the others) and the seed it
/// hands that family (a different stream, so mixed courses are not the families' own).
struct MixedDraw {
  std::string family;
  std::uint64_t seed = 0;
};
MixedDraw DrawMixed(std::uint64_t seed);

/// A course of `family` (default options) named "course_<family>_<seed>", sensor seed =
/// `seed`. @throws std::invalid_argument for an unknown family, listing the families.
Scenario GenerateCourse(const std::string& family, std::uint64_t seed);

/// The course file: a comment header (family, seed, the command that makes it, every
/// parameter with its meaning) and ScenarioToYaml of GenerateCourse(family, seed).
/// @throws std::invalid_argument as GenerateCourse.
std::string CourseFileText(const std::string& family, std::uint64_t seed);

/// "course_<family>_<seed>.yaml".
std::string CourseFileName(const std::string& family, std::uint64_t seed);

}  // namespace footfall::sim
