// A scenario: the terrain, the robot's start, scripted terrain events and the goal, as the
// YAML files in launch_configs/scenarios/ describe them (DESIGN.md "Scenario files").
//
// Loading rejects, with "FILE:LINE[:COLUMN]: key 'K': reason": unknown keys, missing
// required keys, wrong types, negative or zero sizes, duplicate names, a start not
// supported by a box (or by the floor when the floor is allowed), a box interpenetrating
// the robot at its start, events naming an unknown stone, and a goal not ahead of the start
// (a point goal: the start pelvis already within its radius, or a radius <= 0).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace footfall::sim {

/// A terrain box as written in the file.
struct TerrainBoxSpec {
  std::string name;                                 ///< unique, [A-Za-z0-9_-]+
  Eigen::Vector3d center = Eigen::Vector3d::Zero(); ///< world, m; z is the centre
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   ///< full extents, m, each > 0
  double yaw = 0.0;                                 ///< rad, about world z
  bool forbidden = false;  ///< optional key: touching this box is a misstep
  int line = 0;            ///< 1-based line in the file (0 when built in code)

  double TopZ() const { return center.z() + 0.5 * size.z(); }
};

/// The gait moment an event waits for, supplied by the caller (the controller's status).
struct GaitTrigger {
  int step = 0;                  ///< step index as the controller counts it, >= 0
  std::string phase = "swing";   ///< "swing" or "double_support"
  double fraction = 0.0;         ///< of that phase, in [0, 1]
};

/// Moves a stone by `by` (world, m) linearly over `over_s` seconds once triggered.
struct ScenarioEvent {
  std::optional<double> at_time_s;     ///< `when: {time_s: T}`: sim time, s, >= 0
  std::optional<GaitTrigger> at_gait;  ///< `when: {step:, phase:, fraction:}`
  std::string stone;                   ///< `move:` a terrain box name
  Eigen::Vector3d by = Eigen::Vector3d::Zero();  ///< m
  double over_s = 0.0;                 ///< s, >= 0 (0 = a jump)
  int line = 0;
};

struct RobotStart {
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< `start: [x, y, yaw]`, m, m, rad
  double speed = 0.3;                  ///< commanded forward speed, m/s, > 0
};

/// Radius of a point goal when the file gives none, m: about one step and a half around
/// the point, so walking through it always has a double support inside.
inline constexpr double kDefaultGoalRadiusM = 0.3;

struct Scenario {
  std::string name;             ///< required
  std::uint64_t seed = 1;       ///< sensor noise seed (trial i uses seed + i)
  double time_limit_s = 30.0;   ///< > 0
  bool forbidden_ground = false;  ///< the floor (z = 0) is forbidden: touching it fails
  RobotStart robot;
  std::vector<TerrainBoxSpec> terrain;
  std::vector<ScenarioEvent> events;
  /// The goal, with both feet on terrain: `goal: {x: X}` is a line (the pelvis past x = X);
  /// `goal: {x: X, y: Y, radius: R}` a point (the pelvis within R of (X, Y) in the x-y plane).
  double goal_x = 3.0;              ///< m; the line's x, or the point's x
  std::optional<double> goal_y;     ///< m; set: the goal is a point
  double goal_radius_m = kDefaultGoalRadiusM;  ///< m, > 0; point goals only
  int goal_line = 0;                ///< 1-based line of `goal:` in the file (0 when built in code)
  std::string source;           ///< file it came from ("" when built in code)

  /// The index of the box named `name`, or -1.
  int FindBox(const std::string& name) const;
  /// Height of the surface the robot starts on (the floor is z = 0).
  double StartSupportZ() const;
  /// True when the goal is a point (`goal: {x, y}`), false for a line (`goal: {x}`).
  bool GoalIsPoint() const { return goal_y.has_value(); }
};

/// A scenario file's mistake: what() is "FILE:LINE:COLUMN: key 'K': reason" (":COLUMN"
/// is left out when unknown; LINE is 0 when the scenario was built in code).
class ScenarioError : public std::invalid_argument {
 public:
  ScenarioError(const std::string& file, int line, int column, const std::string& key,
                const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

/// Reads and validates a scenario file. @throws ScenarioError.
Scenario LoadScenario(const std::string& path);

/// Parses and validates YAML text; `source` names it in errors. @throws ScenarioError.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

/// The physical checks alone (sizes, names, start support and clearance, events), for
/// scenarios built in code. @throws ScenarioError (line = the item's line, 0 if unknown).
void ValidateScenario(const Scenario& scenario);

/// Writes a scenario as YAML in the file format (round-trips through ParseScenario).
std::string ScenarioToYaml(const Scenario& scenario);

/// True when the footprints (x-y rectangles, yaw included) of two boxes overlap by more
/// than `margin` m along every separating axis (margin > 0: touching is not overlapping).
bool FootprintsOverlap(const TerrainBoxSpec& a, const TerrainBoxSpec& b, double margin);

}  // namespace footfall::sim
