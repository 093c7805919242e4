#include "footfall/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "footfall/sim/robot_model.hpp"

namespace footfall::sim {
namespace {

std::string FormatError(const std::string& file, int line, int column, const std::string& key,
                        const std::string& reason) {
  std::ostringstream os;
  os << (file.empty() ? "<scenario>" : file) << ":" << line;
  if (column > 0) os << ":" << column;
  os << ": ";
  if (!key.empty()) os << "key '" << key << "': ";
  os << reason;
  return os.str();
}

// Reads one YAML document into a Scenario, naming file, line and key in every error.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& reason) const {
    const YAML::Mark mark = node.Mark();
    const int line = mark.line >= 0 ? mark.line + 1 : 0;
    const int column = mark.column >= 0 ? mark.column + 1 : 0;
    throw ScenarioError(file_, line, column, key, reason);
  }

  void ExpectMap(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) Fail(node, key, "expected a map");
  }

  // Unknown keys fail, so a typo never silently falls back to a default.
  void CheckKeys(const YAML::Node& map, const std::string& path,
                 const std::set<std::string>& allowed) const {
    for (auto it = map.begin(); it != map.end(); ++it) {
      // A list or map as a key ("{name: s2, [3.6, 0, 0.05]: ...}", a lost "center:") has no
      // name to check; as<std::string> would throw yaml-cpp's own error without the file's
      // key (fuzz_scenario found it).
      if (!it->first.IsScalar())
        Fail(it->first, path, "a key must be a name, got a " + std::string(it->first.IsSequence() ? "list" : "map") +
                                  " (a missing 'key:' before it?)");
      const std::string k = it->first.Scalar();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(it->first, Join(path, k), "unknown key (allowed: " + list + ")");
      }
    }
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  YAML::Node Required(const YAML::Node& map, const std::string& path, const std::string& k) const {
    const YAML::Node n = map[k];
    if (!n) Fail(map, Join(path, k), "required key is missing");
    return n;
  }

  double Double(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "expected a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) Fail(n, key, "expected a finite number, got '" + n.Scalar() + "'");
      return v;
    } catch (const YAML::Exception&) {
      Fail(n, key, "expected a number, got '" + n.Scalar() + "'");
    }
  }

  bool Bool(const YAML::Node& n, const std::string& key) const {
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(n, key, "expected true or false");
    }
  }

  std::string String(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "expected a string");
    return n.Scalar();
  }

  Eigen::VectorXd Vector(const YAML::Node& n, const std::string& key, int size) const {
    if (!n.IsSequence() || static_cast<int>(n.size()) != size)
      Fail(n, key, "expected a list of " + std::to_string(size) + " numbers");
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v[i] = Double(n[i], key + "[" + std::to_string(i) + "]");
    return v;
  }

  Scenario Read(const YAML::Node& root) const {
    Scenario s;
    s.source = file_;
    if (!root.IsMap()) Fail(root, "", "a scenario file must be a map of keys");
    CheckKeys(root, "", {"name", "description", "seed", "time_limit_s", "forbidden_ground",
                         "robot", "terrain", "events", "goal"});
    s.name = String(Required(root, "", "name"), "name");
    if (root["seed"]) {
      const double seed = Double(root["seed"], "seed");
      // 2^53: the largest integer a double holds exactly, and far inside uint64 (a larger
      // value converted to it is undefined behaviour; fuzz_scenario found 5.6e24).
      if (seed < 0 || seed != std::floor(seed) || seed > 9007199254740992.0)
        Fail(root["seed"], "seed", "must be a non-negative integer no larger than 2^53 (9007199254740992)");
      s.seed = static_cast<std::uint64_t>(seed);
    }
    if (root["time_limit_s"]) {
      s.time_limit_s = Double(root["time_limit_s"], "time_limit_s");
      if (s.time_limit_s <= 0) Fail(root["time_limit_s"], "time_limit_s", "must be > 0");
    }
    if (root["forbidden_ground"])
      s.forbidden_ground = Bool(root["forbidden_ground"], "forbidden_ground");

    const YAML::Node robot = Required(root, "", "robot");
    ExpectMap(robot, "robot");
    CheckKeys(robot, "robot", {"start", "speed"});
    const Eigen::VectorXd start = Vector(Required(robot, "robot", "start"), "robot.start", 3);
    s.robot.x = start[0], s.robot.y = start[1], s.robot.yaw = start[2];
    if (robot["speed"]) {
      s.robot.speed = Double(robot["speed"], "robot.speed");
      if (s.robot.speed <= 0) Fail(robot["speed"], "robot.speed", "must be > 0 m/s");
    }
    robot_line_ = robot.Mark().line + 1;

    if (const YAML::Node terrain = root["terrain"]) {
      if (!terrain.IsSequence() && !terrain.IsNull())
        Fail(terrain, "terrain", "expected a list of boxes");
      for (std::size_t i = 0; terrain.IsSequence() && i < terrain.size(); ++i)
        s.terrain.push_back(ReadBox(terrain[i], "terrain[" + std::to_string(i) + "]"));
    }
    if (const YAML::Node events = root["events"]) {
      if (!events.IsSequence() && !events.IsNull())
        Fail(events, "events", "expected a list of events");
      for (std::size_t i = 0; events.IsSequence() && i < events.size(); ++i)
        s.events.push_back(ReadEvent(events[i], "events[" + std::to_string(i) + "]"));
    }
    ReadGoal(Required(root, "", "goal"), &s);
    return s;
  }

  int robot_line() const { return robot_line_; }

 private:
  TerrainBoxSpec ReadBox(const YAML::Node& n, const std::string& path) const {
    ExpectMap(n, path);
    CheckKeys(n, path, {"name", "center", "size", "yaw", "forbidden"});
    TerrainBoxSpec b;
    b.line = n.Mark().line + 1;
    b.name = String(Required(n, path, "name"), path + ".name");
    b.center = Vector(Required(n, path, "center"), path + ".center", 3);
    const YAML::Node size = Required(n, path, "size");
    b.size = Vector(size, path + ".size", 3);
    for (int k = 0; k < 3; ++k)
      if (!(b.size[k] > 0)) {
        std::ostringstream os;
        os << "sizes must be > 0 m, got " << b.size[k] << " at index " << k;
        Fail(size, path + ".size", os.str());
      }
    if (n["yaw"]) b.yaw = Double(n["yaw"], path + ".yaw");
    if (n["forbidden"]) b.forbidden = Bool(n["forbidden"], path + ".forbidden");
    return b;
  }

  // `goal: {x: X}` (a line) or `goal: {x: X, y: Y[, radius: R]}` (a point).
  void ReadGoal(const YAML::Node& goal, Scenario* s) const {
    ExpectMap(goal, "goal");
    CheckKeys(goal, "goal", {"x", "y", "radius"});
    s->goal_line = goal.Mark().line + 1;
    s->goal_x = Double(Required(goal, "goal", "x"), "goal.x");
    if (goal["y"]) s->goal_y = Double(goal["y"], "goal.y");
    if (const YAML::Node r = goal["radius"]) {
      if (!s->goal_y) Fail(r, "goal.radius", "a radius needs a point goal: give goal.y too");
      s->goal_radius_m = Double(r, "goal.radius");
      if (!(s->goal_radius_m > 0)) Fail(r, "goal.radius", "must be > 0 m");
    }
  }

  ScenarioEvent ReadEvent(const YAML::Node& n, const std::string& path) const {
    ExpectMap(n, path);
    CheckKeys(n, path, {"when", "move", "by", "over_s"});
    ScenarioEvent e;
    e.line = n.Mark().line + 1;
    const YAML::Node when = Required(n, path, "when");
    const std::string wpath = path + ".when";
    ExpectMap(when, wpath);
    CheckKeys(when, wpath, {"time_s", "step", "phase", "fraction"});
    if (when["time_s"]) {
      if (when["step"] || when["phase"] || when["fraction"])
        Fail(when, wpath, "give either time_s or step/phase/fraction, not both");
      e.at_time_s = Double(when["time_s"], wpath + ".time_s");
      if (*e.at_time_s < 0) Fail(when["time_s"], wpath + ".time_s", "must be >= 0 s");
    } else {
      GaitTrigger g;
      const YAML::Node step = Required(when, wpath, "step");
      const double st = Double(step, wpath + ".step");
      // Bounded so that the conversion to int is defined (the seed's case, found by fuzzing).
      if (st < 0 || st != std::floor(st) || st > 1e6) Fail(step, wpath + ".step", "must be an integer in [0, 1000000]");
      g.step = static_cast<int>(st);
      if (when["phase"]) {
        g.phase = String(when["phase"], wpath + ".phase");
        if (g.phase != "swing" && g.phase != "double_support")
          Fail(when["phase"], wpath + ".phase",
               "must be 'swing' or 'double_support', got '" + g.phase + "'");
      }
      if (when["fraction"]) {
        g.fraction = Double(when["fraction"], wpath + ".fraction");
        if (g.fraction < 0 || g.fraction > 1)
          Fail(when["fraction"], wpath + ".fraction", "must be in [0, 1]");
      }
      e.at_gait = g;
    }
    e.stone = String(Required(n, path, "move"), path + ".move");
    e.by = Vector(Required(n, path, "by"), path + ".by", 3);
    if (n["over_s"]) {
      e.over_s = Double(n["over_s"], path + ".over_s");
      if (e.over_s < 0) Fail(n["over_s"], path + ".over_s", "must be >= 0 s");
    }
    return e;
  }

  std::string file_;
  mutable int robot_line_ = 0;
};

// Oriented rectangle in the x-y plane.
struct Rect2 {
  Eigen::Vector2d c;
  Eigen::Vector2d half;
  double yaw;
  Eigen::Vector2d Axis(int k) const {
    return k == 0 ? Eigen::Vector2d(std::cos(yaw), std::sin(yaw))
                  : Eigen::Vector2d(-std::sin(yaw), std::cos(yaw));
  }
  bool Contains(const Eigen::Vector2d& p, double tol) const {
    const Eigen::Vector2d d = p - c;
    return std::abs(d.dot(Axis(0))) <= half.x() + tol && std::abs(d.dot(Axis(1))) <= half.y() + tol;
  }
  double Radius(const Eigen::Vector2d& axis) const {
    return half.x() * std::abs(axis.dot(Axis(0))) + half.y() * std::abs(axis.dot(Axis(1)));
  }
};

// Separating-axis test of two oriented rectangles; `margin` > 0 shrinks the overlap.
bool Overlap(const Rect2& a, const Rect2& b, double margin) {
  const Eigen::Vector2d d = b.c - a.c;
  for (const Rect2* r : {&a, &b})
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d axis = r->Axis(k);
      if (std::abs(d.dot(axis)) >= a.Radius(axis) + b.Radius(axis) - margin) return false;
    }
  return true;
}

Rect2 Footprint(const TerrainBoxSpec& b) {
  return {b.center.head<2>(), 0.5 * b.size.head<2>(), b.yaw};
}

// Height of the highest surface under (x, y): a box's top, or the floor's 0 when allowed.
double SupportAt(const Scenario& s, const Eigen::Vector2d& p) {
  double z = s.forbidden_ground ? -std::numeric_limits<double>::infinity() : 0.0;
  for (const auto& b : s.terrain)
    if (Footprint(b).Contains(p, 1e-9)) z = std::max(z, b.TopZ());
  return z;
}

// The sole corners of both feet in the standing pose at the start.
std::vector<Eigen::Vector2d> StartFootCorners(const RobotStart& r) {
  std::vector<Eigen::Vector2d> corners;
  const Eigen::Rotation2Dd R(r.yaw);
  for (double side : {1.0, -1.0})
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        corners.push_back(Eigen::Vector2d(r.x, r.y) +
                          R * Eigen::Vector2d(sx * 0.5 * kFootLengthM,
                                              side * kHipHalfWidthM + sy * 0.5 * kFootWidthM));
  return corners;
}

bool ValidName(const std::string& n) {
  if (n.empty()) return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

void Validate(const Scenario& s, int robot_line) {
  const std::string& f = s.source;
  if (s.name.empty()) throw ScenarioError(f, 0, 0, "name", "must not be empty");
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.terrain.size(); ++i) {
    const auto& b = s.terrain[i];
    const std::string key = "terrain[" + std::to_string(i) + "]";
    if (!ValidName(b.name))
      throw ScenarioError(f, b.line, 0, key + ".name",
                          "'" + b.name + "' must be letters, digits, '_' or '-'");
    if (b.name == "floor")
      throw ScenarioError(f, b.line, 0, key + ".name", "'floor' is reserved for the ground plane");
    if (!names.insert(b.name).second)
      throw ScenarioError(f, b.line, 0, key + ".name", "duplicate box name '" + b.name + "'");
    for (int k = 0; k < 3; ++k)
      if (!(b.size[k] > 0) || !std::isfinite(b.size[k]))
        throw ScenarioError(f, b.line, 0, key + ".size", "sizes must be > 0 m");
  }
  // The start: nothing reaching into the robot above the lowest surface under its soles,
  // and both soles fully on that one level surface.
  const auto corners = StartFootCorners(s.robot);
  double support = std::numeric_limits<double>::infinity();
  for (const auto& c : corners) {
    const double z = SupportAt(s, c);
    if (!std::isfinite(z)) {
      std::ostringstream os;
      os << "the feet at the start are not over a box (sole corner (" << c.x() << ", " << c.y()
         << ") is over forbidden ground)";
      throw ScenarioError(f, robot_line, 0, "robot.start", os.str());
    }
    support = std::min(support, z);
  }
  const Rect2 robot_box{{s.robot.x, s.robot.y}, {0.15, 0.2}, s.robot.yaw};
  for (std::size_t i = 0; i < s.terrain.size(); ++i) {
    const auto& b = s.terrain[i];
    const double bottom = b.center.z() - 0.5 * b.size.z();
    if (b.TopZ() > support + 1e-3 && bottom < support + 1.3 && Overlap(robot_box, Footprint(b), 1e-3)) {
      std::ostringstream os;
      os << "box '" << b.name << "' (line " << b.line << ") interpenetrates the robot at its start "
         << "(top z = " << b.TopZ() << " above the support at " << support << ")";
      throw ScenarioError(f, robot_line, 0, "robot.start", os.str());
    }
  }
  for (const auto& c : corners) {
    const double z = SupportAt(s, c);
    if (std::abs(z - support) > 1e-3) {
      std::ostringstream os;
      os << "the feet at the start do not rest on one level surface (sole corner (" << c.x()
         << ", " << c.y() << ") is at z = " << z << ", another at " << support << ")";
      throw ScenarioError(f, robot_line, 0, "robot.start", os.str());
    }
  }
  if (!(s.goal_x > s.robot.x))
    throw ScenarioError(f, s.goal_line, 0, "goal.x", "must be ahead of robot.start x");
  if (s.goal_y) {
    if (!std::isfinite(*s.goal_y)) throw ScenarioError(f, s.goal_line, 0, "goal.y", "must be finite");
    if (!(s.goal_radius_m > 0) || !std::isfinite(s.goal_radius_m))
      throw ScenarioError(f, s.goal_line, 0, "goal.radius", "must be > 0 m");
    // Reached before the first step would not be a walk.
    const double d = std::hypot(s.goal_x - s.robot.x, *s.goal_y - s.robot.y);
    if (d <= s.goal_radius_m) {
      std::ostringstream os;
      os << "the start is already within the goal: " << d << " m from (" << s.goal_x << ", "
         << *s.goal_y << "), radius " << s.goal_radius_m << " m";
      throw ScenarioError(f, s.goal_line, 0, "goal", os.str());
    }
  }
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const auto& e = s.events[i];
    const std::string key = "events[" + std::to_string(i) + "]";
    if (s.FindBox(e.stone) < 0)
      throw ScenarioError(f, e.line, 0, key + ".move", "unknown stone '" + e.stone + "'");
    if (e.at_time_s.has_value() == e.at_gait.has_value())
      throw ScenarioError(f, e.line, 0, key + ".when", "needs exactly one trigger");
    if (e.over_s < 0) throw ScenarioError(f, e.line, 0, key + ".over_s", "must be >= 0 s");
  }
}

}  // namespace

ScenarioError::ScenarioError(const std::string& file, int line, int column, const std::string& key,
                             const std::string& reason)
    : std::invalid_argument(FormatError(file, line, column, key, reason)),
      file_(file), line_(line), key_(key) {}

int Scenario::FindBox(const std::string& box_name) const {
  for (std::size_t i = 0; i < terrain.size(); ++i)
    if (terrain[i].name == box_name) return static_cast<int>(i);
  return -1;
}

double Scenario::StartSupportZ() const {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& c : StartFootCorners(robot)) z = std::min(z, SupportAt(*this, c));
  return z;
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg);
  }
  Reader reader(source);
  Scenario s = reader.Read(root);
  // Events must refer to stones that exist: report them at the event's line.
  Validate(s, reader.robot_line());
  return s;
}

Scenario LoadScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path);
}

void ValidateScenario(const Scenario& scenario) { Validate(scenario, 0); }

bool FootprintsOverlap(const TerrainBoxSpec& a, const TerrainBoxSpec& b, double margin) {
  return Overlap(Footprint(a), Footprint(b), margin);
}

std::string ScenarioToYaml(const Scenario& s) {
  std::ostringstream os;
  os << std::setprecision(10);
  auto vec = [&os](const Eigen::Vector3d& v) {
    os << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  };
  os << "name: " << s.name << "\n";
  os << "seed: " << s.seed << "\n";
  os << "time_limit_s: " << s.time_limit_s << "\n";
  os << "forbidden_ground: " << (s.forbidden_ground ? "true" : "false") << "\n";
  os << "robot: {start: [" << s.robot.x << ", " << s.robot.y << ", " << s.robot.yaw
     << "], speed: " << s.robot.speed << "}\n";
  os << "terrain:" << (s.terrain.empty() ? " []" : "") << "\n";
  for (const auto& b : s.terrain) {
    os << "  - {name: " << b.name << ", center: ";
    vec(b.center);
    os << ", size: ";
    vec(b.size);
    if (b.yaw != 0) os << ", yaw: " << b.yaw;
    if (b.forbidden) os << ", forbidden: true";
    os << "}\n";
  }
  if (!s.events.empty()) os << "events:\n";
  for (const auto& e : s.events) {
    os << "  - {when: {";
    if (e.at_time_s) {
      os << "time_s: " << *e.at_time_s;
    } else {
      os << "step: " << e.at_gait->step << ", phase: " << e.at_gait->phase
         << ", fraction: " << e.at_gait->fraction;
    }
    os << "}, move: " << e.stone << ", by: ";
    vec(e.by);
    os << ", over_s: " << e.over_s << "}\n";
  }
  os << "goal: {x: " << s.goal_x;
  if (s.goal_y) os << ", y: " << *s.goal_y << ", radius: " << s.goal_radius_m;
  os << "}\n";
  return os.str();
}

}  // namespace footfall::sim
