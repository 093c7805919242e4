#include "footfall/sim/course_families.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace footfall::sim {
namespace {

// The common frame of every course (course_families.hpp): the start platform of
// moving_stone.yaml, the robot at the origin.
constexpr double kStartFrontX = 0.13;   // m, front edge of the start platform
constexpr double kPlatformTop = 0.10;   // m
constexpr double kFirstStoneBackX = 0.15;  // m, 2 cm clear of the start platform
constexpr double kGoalLength = 0.7, kGoalWidth = 0.8;  // m
constexpr double kMm = 1e-3;

// A uniform draw in [lo, hi] from the raw 64-bit stream (as GenerateSteppingStones):
// std::uniform_real_distribution's output differs between standard libraries, this does not.
double Uniform(std::mt19937_64* rng, double lo, double hi) {
  const double u = static_cast<double>((*rng)() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

// A uniform integer in [lo, hi].
int UniformInt(std::mt19937_64* rng, int lo, int hi) {
  if (hi <= lo) return lo;
  return lo + static_cast<int>((*rng)() % static_cast<std::uint64_t>(hi - lo + 1));
}

double Sign(std::mt19937_64* rng) { return ((*rng)() >> 63) ? 1.0 : -1.0; }

// Files carry millimetres and milliradians: readable, and what the tests check is what the
// file says.
double Round(double v, double q = kMm) { return std::round(v / q) * q; }

// One course per (family, seed): the seed's own stream, decorrelated from the seed's value.
std::mt19937_64 Rng(std::uint64_t seed, std::uint64_t family_salt) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(family_salt)};
  return std::mt19937_64(seq);
}

template <class Options>
void CheckRanges(Options o, const char* type) {
  o.Visit([type](const char* name, auto& v, auto lo, auto hi, const char*) {
    if (!(v >= lo && v <= hi)) {
      std::ostringstream os;
      os << type << "." << name << " = " << v << ": must be in [" << lo << ", " << hi << "]";
      throw std::invalid_argument(os.str());
    }
  });
}

template <class T>
void CheckOrder(const char* type, const char* lo_name, T lo, const char* hi_name, T hi) {
  if (!(lo <= hi)) {
    std::ostringstream os;
    os << type << "." << hi_name << " = " << hi << ": must be >= " << lo_name << " = " << lo;
    throw std::invalid_argument(os.str());
  }
}

TerrainBoxSpec Box(const std::string& name, double cx, double cy, double top, double sx, double sy,
                   double yaw = 0.0) {
  TerrainBoxSpec b;
  b.name = name;
  // The edges on the millimetre grid (so boxes laid edge to edge still touch in the file).
  const double x0 = Round(cx - 0.5 * sx), x1 = Round(cx + 0.5 * sx);
  const double y0 = Round(cy - 0.5 * sy), y1 = Round(cy + 0.5 * sy);
  b.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * Round(top)};
  b.size = {x1 - x0, y1 - y0, Round(top)};
  b.yaw = Round(yaw);
  return b;
}

// Overlap with any placed box by more than a millimetre (touching is allowed).
bool OverlapsAny(const TerrainBoxSpec& b, const std::vector<TerrainBoxSpec>& placed) {
  for (const auto& p : placed)
    if (FootprintsOverlap(b, p, kMm)) return true;
  return false;
}

// A stone's |y| for a drawn |y| and its width: its inner edge on its own side of the
// walking line (y = 0), so stones of the two sides never overlap, whatever x they get.
// The foot at |y| = 0.10 m (inner edge 0.04 m) still lands inside.
double OwnSide(double abs_y, double width) { return std::max(abs_y, 0.5 * width); }

// The largest x of a box's footprint.
double MaxX(const TerrainBoxSpec& b) {
  return b.center.x() + 0.5 * (std::abs(std::cos(b.yaw)) * b.size.x() + std::abs(std::sin(b.yaw)) * b.size.y());
}

// The scenario around a family's terrain: start platform, then (Finish) the goal platform.
class CourseBuilder {
 public:
  /// `start_front`: the start platform's front edge, m (>= 0.13: the feet's toes are at
  /// 0.11); `start_top`: its top, m.
  CourseBuilder(const char* family, const CourseFrameOptions& frame, std::uint64_t seed,
                double start_front = kStartFrontX, double start_top = kPlatformTop)
      : frame_(frame), start_front_(start_front) {
    s_.name = std::string("course_") + family + "_" + std::to_string(seed);
    s_.seed = seed;
    s_.time_limit_s = frame.time_limit_s;
    s_.forbidden_ground = true;
    s_.robot.speed = frame.speed_mps;
    const double back = -0.45;
    s_.terrain.push_back(Box("start", 0.5 * (back + start_front), 0.0, start_top, start_front - back, 0.7));
    // The loader's keep-out around the standing robot (0.3 x 0.4 m): a higher box there
    // would interpenetrate it.
    keep_out_.name = "keep_out";
    keep_out_.size = {0.30, 0.40, 1.0};
  }

  double start_front() const { return start_front_; }
  double field_end() const { return start_front_ + frame_.length_m; }
  std::vector<TerrainBoxSpec>& terrain() { return s_.terrain; }
  Scenario& scenario() { return s_; }

  /// True when `b` overlaps no placed box and stays out of the robot's start volume.
  bool Clear(const TerrainBoxSpec& b) const {
    return !OverlapsAny(b, s_.terrain) && !FootprintsOverlap(b, keep_out_, kMm);
  }

  /// Draws a stone until it is Clear; after 200 draws the last draw is moved forward in
  /// 5 mm steps until clear (not reached over the tested seeds; it keeps the generator total).
  template <class Draw>
  TerrainBoxSpec PlaceClear(Draw&& draw) const {
    TerrainBoxSpec b;
    for (int i = 0; i < 200; ++i) {
      b = draw();
      if (Clear(b)) return b;
    }
    while (!Clear(b)) b.center.x() = Round(b.center.x() + 0.005);
    return b;
  }

  /// The goal platform (0.7 x 0.8 m, yaw 0) with its back edge at back_x.
  static TerrainBoxSpec GoalBox(double back_x, double top = kPlatformTop) {
    return Box("goal", Round(back_x) + 0.5 * kGoalLength, 0.0, top, kGoalLength, kGoalWidth);
  }

  /// Adds the goal platform; its centre is the point goal. Validates the scenario.
  Scenario Finish(const TerrainBoxSpec& goal) {
    s_.terrain.push_back(goal);
    s_.goal_x = goal.center.x();
    s_.goal_y = goal.center.y();
    s_.goal_radius_m = frame_.goal_radius_m;
    ValidateScenario(s_);
    return s_;
  }

 private:
  CourseFrameOptions frame_;
  double start_front_;
  TerrainBoxSpec keep_out_;
  Scenario s_;
};

// --- rotated_line geometry -------------------------------------------------------------
// The x interval a box's footprint covers along the line y = c, if the line crosses it.
bool XInterval(const TerrainBoxSpec& b, double c, double* lo, double* hi) {
  // Points (x, c): local u = cos(yaw) (x - cx) + sin(yaw) (c - cy), v = -sin(yaw) (x - cx) +
  // cos(yaw) (c - cy); |u| <= sx / 2 and |v| <= sy / 2 are two slabs in x.
  const double cs = std::cos(b.yaw), sn = std::sin(b.yaw), dy = c - b.center.y();
  double a = -std::numeric_limits<double>::infinity(), z = std::numeric_limits<double>::infinity();
  auto slab = [&](double k, double offset, double half) {  // |k dx + offset| <= half
    if (std::abs(k) < 1e-12) {
      if (std::abs(offset) > half) a = z + 1;  // empty
      return;
    }
    double t0 = (-half - offset) / k, t1 = (half - offset) / k;
    if (t0 > t1) std::swap(t0, t1);
    a = std::max(a, t0);
    z = std::min(z, t1);
  };
  slab(cs, sn * dy, 0.5 * b.size.x());
  slab(-sn, cs * dy, 0.5 * b.size.y());
  if (!(a <= z)) return false;
  *lo = b.center.x() + a;
  *hi = b.center.x() + z;
  return true;
}

// Lines across the feet band, 1 cm apart.
std::vector<double> BandLines(double band) {
  std::vector<double> c;
  const int n = static_cast<int>(std::ceil(2 * band / 0.01));
  for (int i = 0; i <= n; ++i) c.push_back(-band + 2 * band * i / n);
  return c;
}

// --- touching: heights by backtracking on a 5 mm lattice ---------------------------------
struct Tile {
  int column;  // 0 left (+y), 1 right
  double x0, x1;
};

constexpr double kTopLattice = 0.005;  // m

bool Touch(const Tile& a, const Tile& b) {
  if (a.column == b.column) return std::abs(a.x1 - b.x0) < 1e-9 || std::abs(b.x1 - a.x0) < 1e-9;
  return std::min(a.x1, b.x1) - std::max(a.x0, b.x0) > 1e-9;  // along y = 0, with length
}

}  // namespace

// --- staggered -----------------------------------------------------------------------
Scenario GenerateStaggered(const StaggeredOptions& o, std::uint64_t seed, const char* family) {
  const char* T = "StaggeredOptions";
  CheckRanges(o, T);
  CheckOrder(T, "min_length_m", o.min_length_m, "max_length_m", o.max_length_m);
  CheckOrder(T, "min_width_m", o.min_width_m, "max_width_m", o.max_width_m);
  std::mt19937_64 rng = Rng(seed, 1);
  CourseBuilder course(family, o.frame, seed);
  const double lo = o.mid_top_m - o.top_range_m, hi = o.mid_top_m + o.top_range_m;
  // tops[k]: stone k's top; tops of "stones" -1 and 0 are the start platform.
  std::vector<double> tops = {kPlatformTop, kPlatformTop};
  double prev_x = 0.0;
  for (int k = 1;; ++k) {
    const double side = (k % 2) ? 1.0 : -1.0;  // left first
    // The stance stone k-1 may stand at most max_rise above the higher of k-2 and k.
    const double before = tops[tops.size() - 2], stance = tops.back();
    const double floor_top = stance - o.max_rise_m > before ? stance - o.max_rise_m : lo;
    const double top = Round(Uniform(&rng, std::max(lo, floor_top), hi));
    const double step = o.step_length_m + Uniform(&rng, -o.step_jitter_m, o.step_jitter_m);
    const TerrainBoxSpec b = course.PlaceClear([&] {
      const double sx = Uniform(&rng, o.min_length_m, o.max_length_m);
      const double x = k == 1 ? kFirstStoneBackX + 0.5 * sx + Uniform(&rng, 0.0, 0.02) : prev_x + step;
      const double sy = Uniform(&rng, o.min_width_m, o.max_width_m);
      const double y = OwnSide(o.lateral_offset_m + Uniform(&rng, -o.lateral_jitter_m, o.lateral_jitter_m), sy);
      return Box("s" + std::to_string(k), x, side * y, top, sx, sy, Uniform(&rng, -o.max_yaw_rad, o.max_yaw_rad));
    });
    if (b.center.x() + 0.5 * b.size.x() > course.field_end() && k > 2) break;
    course.terrain().push_back(b);
    tops.push_back(top);
    prev_x = b.center.x();
  }
  // The goal platform 2 cm past the last two stones, at the last stone's height: the last
  // swing onto it passes that stone, which then is no higher than the goal.
  const auto& t = course.terrain();
  const double back = std::max(MaxX(t[t.size() - 1]), MaxX(t[t.size() - 2])) + 0.02;
  return course.Finish(CourseBuilder::GoalBox(back, tops.back()));
}

// --- rotated_line --------------------------------------------------------------------
namespace {
// A draw of stones that stopped fitting: the course is drawn again from another stream.
struct CourseDoesNotFit : std::logic_error {
  using std::logic_error::logic_error;
};

Scenario GenerateRotatedLineFrom(const RotatedLineOptions& o, std::uint64_t seed, std::uint64_t salt) {
  std::mt19937_64 rng = Rng(seed, salt);
  CourseBuilder course("rotated_line", o.frame, seed);
  const std::vector<double> lines = BandLines(o.feet_band_m);
  // front[i]: the previous box's front along lines[i] (the start platform: a straight edge).
  std::vector<double> front(lines.size(), kStartFrontX);
  // Places a box of the given shape behind the previous one so that the gap along every
  // band line is within [min_gap, max_gap]; false when this shape and yaw cannot.
  int not_covered = 0, gap_out = 0, overlaps = 0;  // why draws failed, for the error
  auto place = [&](TerrainBoxSpec* b) {
    const double cx0 = b->center.x();
    double need = -std::numeric_limits<double>::infinity();
    std::vector<double> los(lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      double lo, hi;
      if (!XInterval(*b, lines[i], &lo, &hi)) return ++not_covered, false;  // the band is not covered
      los[i] = lo - cx0;
      need = std::max(need, front[i] - los[i]);
    }
    b->center.x() = Round(need + Uniform(&rng, o.min_gap_m, o.max_gap_m));
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double gap = b->center.x() + los[i] - front[i];
      if (gap < o.min_gap_m - 1e-9 || gap > o.max_gap_m + 1e-9) return ++gap_out, false;
    }
    if (!course.Clear(*b)) return ++overlaps, false;
    return true;
  };
  auto why = [&] {
    return " (" + std::to_string(not_covered) + " draws did not cover the feet band, " + std::to_string(gap_out) +
           " broke the gap rule, " + std::to_string(overlaps) + " overlapped a placed box or the start volume)";
  };
  auto advance_front = [&](const TerrainBoxSpec& b) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
      double lo, hi;
      XInterval(b, lines[i], &lo, &hi);
      front[i] = hi;
    }
  };
  // The gap rule lets the yaw change by about 0.1 rad from stone to stone, so a uniform
  // draw would stay near the start platform's 0; the yaw drifts instead, in one direction
  // until it reaches +-max_yaw, then back.
  double prev_yaw = 0.0, drift = Sign(&rng);
  for (int k = 1;; ++k) {
    TerrainBoxSpec b;
    bool ok = false;
    for (int attempt = 0; attempt < 400 && !ok; ++attempt) {
      // Drift first, then any yaw, and after many misses the previous yaw (parallel edges
      // always fit).
      double yaw = attempt < 100   ? std::clamp(prev_yaw + drift * Uniform(&rng, 0.04, 0.12), -o.max_yaw_rad, o.max_yaw_rad)
                   : attempt < 300 ? Uniform(&rng, -o.max_yaw_rad, o.max_yaw_rad)
                                   : prev_yaw;
      b = Box("s" + std::to_string(k), 0.0, Uniform(&rng, -o.lateral_jitter_m, o.lateral_jitter_m),
              o.mid_top_m + Uniform(&rng, -o.top_range_m, o.top_range_m), Uniform(&rng, o.min_length_m, o.max_length_m),
              Uniform(&rng, o.min_width_m, o.max_width_m), yaw);
      ok = place(&b);
    }
    if (!ok)
      throw CourseDoesNotFit("GenerateRotatedLine: no stone fits after 400 draws (seed " + std::to_string(seed) + ")" + why());
    double far = -1e9;
    for (double c : lines) {
      double lo, hi;
      XInterval(b, c, &lo, &hi);
      far = std::max(far, hi);
    }
    if (far > course.field_end() && k > 2) break;
    course.terrain().push_back(b);
    advance_front(b);
    prev_yaw = b.yaw;
    if (std::abs(prev_yaw) >= o.max_yaw_rad - 1e-3) drift = prev_yaw > 0 ? -1.0 : 1.0;
  }
  // The goal platform, yawed like a stone so its back edge keeps the gap rule too.
  for (int attempt = 0; attempt < 400; ++attempt) {
    TerrainBoxSpec g = Box("goal", 0.0, 0.0, kPlatformTop, kGoalLength, kGoalWidth,
                           attempt < 300 ? Uniform(&rng, -o.max_yaw_rad, o.max_yaw_rad) : prev_yaw);
    if (place(&g)) return course.Finish(g);
  }
  throw CourseDoesNotFit("GenerateRotatedLine: the goal platform does not fit (seed " + std::to_string(seed) + ")" + why());
}
}  // namespace

Scenario GenerateRotatedLine(const RotatedLineOptions& o, std::uint64_t seed) {
  const char* T = "RotatedLineOptions";
  CheckRanges(o, T);
  CheckOrder(T, "min_length_m", o.min_length_m, "max_length_m", o.max_length_m);
  CheckOrder(T, "min_width_m", o.min_width_m, "max_width_m", o.max_width_m);
  CheckOrder(T, "min_gap_m", o.min_gap_m, "max_gap_m", o.max_gap_m);
  // A narrow stone yawed far enough lets the feet band's lines leave it through its sides,
  // and then no next stone keeps the gap rule on every line (seeds 56, 69 and 257 of 1-300,
  // and 100072, course 72 of `--family mixed`): such a course is drawn again from the
  // seed's next stream, so every seed gives a course and the others stay as they were.
  std::string why;
  for (std::uint64_t k = 0; k < 8; ++k) {
    try {
      return GenerateRotatedLineFrom(o, seed, 2 + 1000 * k);
    } catch (const CourseDoesNotFit& e) {
      why = e.what();
    }
  }
  throw std::logic_error(why + "; 8 streams tried");
}

// --- touching ------------------------------------------------------------------------
Scenario GenerateTouching(const TouchingOptions& o, std::uint64_t seed) {
  const char* T = "TouchingOptions";
  CheckRanges(o, T);
  CheckOrder(T, "min_length_m", o.min_length_m, "max_length_m", o.max_length_m);
  CheckOrder(T, "min_step_m", o.min_step_m, "max_step_m", o.max_step_m);
  CheckOrder(T, "min_top_m", o.min_top_m, "max_top_m", o.max_top_m);
  CheckOrder(T, "1.5 min_length_m", 1.5 * o.min_length_m, "max_length_m", o.max_length_m);  // columns can end together
  // Tops sit on a 5 mm lattice, so some multiple of 5 mm must be an allowed difference.
  if (std::ceil(o.min_step_m / kTopLattice - 1e-9) * kTopLattice > o.max_step_m + 1e-9)
    throw std::invalid_argument("TouchingOptions.min_step_m..max_step_m must hold a multiple of 5 mm");
  std::mt19937_64 rng = Rng(seed, 3);
  // The tiles touch the start platform: its front at 0.15 m, clear of the robot's start
  // volume (a tile 1-2 cm higher must not reach into it).
  CourseBuilder course("touching", o.frame, seed, 0.15);
  const double start = course.start_front(), end = Round(course.field_end());
  for (int layout = 0;; ++layout) {
    // Tiles of both columns, always extending the shorter column (staggered joints), both
    // ending exactly at the field's end, so the step onto the goal is like the others. A
    // length is kept only if what remains of the column can still be tiled: nothing, one
    // tile, or at least two minimum tiles (with max >= 1.5 min every length from 2 min up
    // splits into allowed tiles).
    auto tileable = [&](double r) {
      return std::abs(r) < 1e-9 || (r >= o.min_length_m - 1e-9 && r <= o.max_length_m + 1e-9) || r >= 2 * o.min_length_m - 1e-9;
    };
    std::vector<Tile> tiles;
    double reach[2] = {start, start};
    while (reach[0] < end - 1e-9 || reach[1] < end - 1e-9) {
      const int c = reach[0] <= reach[1] ? 0 : 1;
      const double left = end - reach[c];
      double len = Round(Uniform(&rng, o.min_length_m, o.max_length_m));
      for (int attempt = 0; attempt < 50 && !tileable(left - len); ++attempt)
        len = Round(Uniform(&rng, o.min_length_m, o.max_length_m));
      // The deterministic way out: the shortest length that leaves a tileable rest.
      for (double l = o.min_length_m; !tileable(left - len) && l <= o.max_length_m + 1e-9; l += kMm) len = Round(l);
      if (!tileable(left - len)) len = left;  // only when the options make the end untileable
      tiles.push_back({c, reach[c], reach[c] + len});
      reach[c] = Round(reach[c] + len);
    }
    // Heights: node 0 is the start platform (fixed), tiles in order; each tile's top on the
    // lattice within [min_top, max_top], differing from every touching tile placed before
    // it (and the platform) by [min_step, max_step]. Depth-first with shuffled candidates.
    std::vector<double> candidates;
    for (double z = Round(o.min_top_m, kTopLattice); z <= o.max_top_m + 1e-9; z += kTopLattice)
      if (z >= o.min_top_m - 1e-9) candidates.push_back(Round(z, kTopLattice));
    const int n = static_cast<int>(tiles.size());
    std::vector<std::vector<int>> earlier(n);  // touching tiles placed before
    std::vector<bool> on_start(n);
    for (int i = 0; i < n; ++i) {
      on_start[i] = std::abs(tiles[i].x0 - start) < 1e-9;
      for (int j = 0; j < i; ++j)
        if (Touch(tiles[i], tiles[j])) earlier[i].push_back(j);
    }
    std::vector<double> top(n, 0.0);
    long budget = 50000;  // node visits before trying a new layout
    auto fits = [&](int i, double z) {
      auto ok = [&](double other) {
        const double d = std::abs(z - other);
        return d >= o.min_step_m - 1e-9 && d <= o.max_step_m + 1e-9;
      };
      if (on_start[i] && !ok(kPlatformTop)) return false;
      for (int j : earlier[i])
        if (!ok(top[j])) return false;
      return true;
    };
    std::function<bool(int)> assign = [&](int i) {
      if (i == n) return true;
      if (--budget < 0) return false;
      std::vector<double> order = candidates;
      for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng() % k]);
      for (double z : order) {
        if (!fits(i, z)) continue;
        top[i] = z;
        if (assign(i + 1)) return true;
      }
      return false;
    };
    if (!assign(0)) {
      // Three tiles touching each other must differ pairwise: with the defaults (1-2 cm)
      // this always fits; a narrower step range may never.
      if (layout > 50)
        throw std::invalid_argument("TouchingOptions: no tops fit min_step_m..max_step_m over 50 layouts (seed " +
                                    std::to_string(seed) + "); widen the step range");
      continue;  // a new layout
    }
    int count[2] = {0, 0};
    for (int i = 0; i < n; ++i) {
      const Tile& t = tiles[i];
      const double side = t.column == 0 ? 1.0 : -1.0;
      course.terrain().push_back(Box((t.column == 0 ? "l" : "r") + std::to_string(++count[t.column]), 0.5 * (t.x0 + t.x1),
                                     side * 0.5 * o.column_width_m, top[i], t.x1 - t.x0, o.column_width_m));
    }
    return course.Finish(CourseBuilder::GoalBox(end + o.goal_gap_m));
  }
}

// --- sparse --------------------------------------------------------------------------
Scenario GenerateSparse(const SparseOptions& o, std::uint64_t seed) {
  const char* T = "SparseOptions";
  CheckRanges(o, T);
  CheckOrder(T, "min_step_m", o.min_step_m, "max_step_m", o.max_step_m);
  CheckOrder(T, "min_length_m", o.min_length_m, "max_length_m", o.max_length_m);
  CheckOrder(T, "min_width_m", o.min_width_m, "max_width_m", o.max_width_m);
  std::mt19937_64 rng = Rng(seed, 4);
  CourseBuilder course("sparse", o.frame, seed);
  double prev_x = 0.0;
  for (int k = 1;; ++k) {
    const double side = (k % 2) ? 1.0 : -1.0;
    const double step = Uniform(&rng, o.min_step_m, o.max_step_m);
    const TerrainBoxSpec b = course.PlaceClear([&] {
      const double sx = Uniform(&rng, o.min_length_m, o.max_length_m);
      // The first stone: its centre one step (min_step) ahead of the standing feet.
      const double x = k == 1 ? std::max(o.min_step_m, kFirstStoneBackX + 0.5 * sx) : prev_x + step;
      const double sy = Uniform(&rng, o.min_width_m, o.max_width_m);
      const double y = OwnSide(o.lateral_offset_m + Uniform(&rng, -o.lateral_jitter_m, o.lateral_jitter_m), sy);
      return Box("s" + std::to_string(k), x, side * y, o.mid_top_m + Uniform(&rng, -o.top_range_m, o.top_range_m), sx, sy,
                 Uniform(&rng, -o.max_yaw_rad, o.max_yaw_rad));
    });
    if (b.center.x() + 0.5 * b.size.x() > course.field_end() && k > 2) break;
    course.terrain().push_back(b);
    prev_x = b.center.x();
  }
  // The goal platform 2 cm past the last two stones: the step onto it is about as long as
  // the others (its back edge is where the next stone's back edge would be, or nearer).
  const auto& t = course.terrain();
  return course.Finish(CourseBuilder::GoalBox(std::max(MaxX(t[t.size() - 1]), MaxX(t[t.size() - 2])) + 0.02));
}

// --- kinked_beam ---------------------------------------------------------------------
Scenario GenerateKinkedBeam(const KinkedBeamOptions& o, std::uint64_t seed) {
  const char* T = "KinkedBeamOptions";
  CheckRanges(o, T);
  CheckOrder(T, "min_width_m", o.min_width_m, "max_width_m", o.max_width_m);
  CheckOrder(T, "min_kinks", o.min_kinks, "max_kinks", o.max_kinks);
  CheckOrder(T, "min_offset_m", o.min_offset_m, "max_offset_m", o.max_offset_m);
  std::mt19937_64 rng = Rng(seed, 5);
  // The beam starts at the start platform's front edge, at the platform's height.
  CourseBuilder course("kinked_beam", o.frame, seed, kStartFrontX, o.top_m);
  const double length = Round(o.frame.length_m);
  const int fit = static_cast<int>(std::floor(length / o.min_segment_m + 1e-9));
  const int segments = std::max(1, std::min(UniformInt(&rng, o.min_kinks, o.max_kinks) + 1, fit));
  // Segment lengths: the minimum each, the rest split at sorted uniform cuts.
  std::vector<double> cuts = {0.0, 1.0};
  for (int i = 1; i < segments; ++i) cuts.push_back(Uniform(&rng, 0.0, 1.0));
  std::sort(cuts.begin(), cuts.end());
  const double width = Round(Uniform(&rng, o.min_width_m, o.max_width_m), 2 * kMm);  // edges on the mm grid
  const double spare = length - segments * o.min_segment_m;
  double x = kStartFrontX, y = 0.0;
  // Lateral room: the beam stays on the platforms (0.7 m wide) with 5 cm to spare.
  const double max_y = 0.35 - 0.5 * width - 0.05;
  for (int i = 0; i < segments; ++i) {
    double seg = o.min_segment_m + spare * (cuts[i + 1] - cuts[i]);
    if (i + 1 == segments) seg = kStartFrontX + length - x;  // exact end
    if (i > 0) {
      const double off = Uniform(&rng, o.min_offset_m, o.max_offset_m);
      double s = Sign(&rng);
      if (std::abs(y + s * off) > max_y) s = -s;
      y = Round(y + s * off);
    }
    const double x1 = Round(x + seg);
    course.terrain().push_back(Box("beam" + std::to_string(i + 1), 0.5 * (x + x1), y, o.top_m, x1 - x, width));
    x = x1;
  }
  return course.Finish(CourseBuilder::GoalBox(x, o.top_m));
}

// --- moving --------------------------------------------------------------------------
Scenario GenerateMovingStones(const MovingStoneOptions& o, std::uint64_t seed) {
  const char* T = "MovingStoneOptions";
  CheckRanges(o, T);
  CheckOrder(T, "min_step_m", o.min_step_m, "max_step_m", o.max_step_m);
  CheckOrder(T, "min_length_m", o.min_length_m, "max_length_m", o.max_length_m);
  CheckOrder(T, "min_width_m", o.min_width_m, "max_width_m", o.max_width_m);
  CheckOrder(T, "min_events", o.min_events, "max_events", o.max_events);
  CheckOrder(T, "min_move_m", o.min_move_m, "max_move_m", o.max_move_m);
  CheckOrder(T, "min_fraction", o.min_fraction, "max_fraction", o.max_fraction);
  CheckOrder(T, "min_over_s", o.min_over_s, "max_over_s", o.max_over_s);
  std::mt19937_64 rng = Rng(seed, 6);
  CourseBuilder course("moving", o.frame, seed);
  double prev_x = 0.0;
  std::vector<int> stone_index;  // terrain index of s<k> at [k - 1]
  for (int k = 1;; ++k) {
    const double side = (k % 2) ? 1.0 : -1.0;
    const double sx = Uniform(&rng, o.min_length_m, o.max_length_m);
    const double x = k == 1 ? kFirstStoneBackX + 0.5 * sx : prev_x + Uniform(&rng, o.min_step_m, o.max_step_m);
    TerrainBoxSpec b = Box("s" + std::to_string(k), x, side * o.lateral_offset_m,
                           o.mid_top_m + Uniform(&rng, -o.top_range_m, o.top_range_m), sx,
                           Uniform(&rng, o.min_width_m, o.max_width_m));
    if (b.center.x() + 0.5 * b.size.x() > course.field_end() && k > 2) break;
    while (!course.Clear(b)) b.center.x() = Round(b.center.x() + 0.005);  // columns never overlap at the defaults
    stone_index.push_back(static_cast<int>(course.terrain().size()));
    course.terrain().push_back(b);
    prev_x = b.center.x();
  }
  const int n = static_cast<int>(stone_index.size());
  auto& terrain = course.terrain();
  auto back = [](const TerrainBoxSpec& b) { return b.center.x() - 0.5 * b.size.x(); };
  auto front = [](const TerrainBoxSpec& b) { return b.center.x() + 0.5 * b.size.x(); };
  const int events = UniformInt(&rng, o.min_events, o.max_events);
  int first = 3;
  for (int e = 0; e < events; ++e) {
    const int last = n - 1 - 3 * (events - 1 - e);  // room for the later events, 3 steps apart
    if (last < first) break;
    const int k = UniformInt(&rng, first, last);
    const TerrainBoxSpec& stone = terrain[stone_index[k - 1]];
    const TerrainBoxSpec& before = terrain[stone_index[k - 2]];
    const TerrainBoxSpec& after = terrain[stone_index[k]];
    for (int attempt = 0; attempt < 100; ++attempt) {
      ScenarioEvent ev;
      ev.stone = stone.name;
      ev.by = {Round(Sign(&rng) * Uniform(&rng, o.min_move_m, o.max_move_m)),
               Round(Uniform(&rng, -o.max_lateral_move_m, o.max_lateral_move_m)), 0.0};
      TerrainBoxSpec moved = stone;
      moved.center += ev.by;
      if (back(moved) - front(before) > o.max_reach_gap_m + 1e-9) continue;
      if (back(after) - front(moved) > o.max_reach_gap_m + 1e-9) continue;
      std::vector<TerrainBoxSpec> others;
      for (const auto& b : terrain)
        if (b.name != stone.name) others.push_back(b);
      if (OverlapsAny(moved, others)) continue;
      GaitTrigger g;
      g.step = k;
      g.phase = "swing";
      g.fraction = Round(Uniform(&rng, o.min_fraction, o.max_fraction), 0.01);
      ev.at_gait = g;
      ev.over_s = Round(Uniform(&rng, o.min_over_s, o.max_over_s), 0.01);
      course.scenario().events.push_back(ev);
      break;
    }
    first = k + 3;
  }
  return course.Finish(CourseBuilder::GoalBox(std::max(MaxX(terrain[terrain.size() - 1]), MaxX(terrain[terrain.size() - 2])) + 0.02));
}

// --- the registry --------------------------------------------------------------------
namespace {

struct Family {
  const char* name;
  const char* summary;
  std::function<Scenario(std::uint64_t)> generate;
  std::function<std::string()> parameters;  // "#   name = value  (meaning)" lines
  bool in_mixed = true;  // mixed draws from these (the first ones, in this order)
};

// `fast` (beyond the paper): the staggered family spaced for 0.4 m/s. The cadence is the
// planner's (0.5 s single + 0.2 s double support), so 0.4 m/s takes 0.28 m a step; the
// pelvis lags the feet at the end and some steps land short of the stone's centre, so the
// stones are 0.31 m apart (+-1 cm; 0.30 gave 0.395 m/s), the robot commanded at 0.4 m/s.
StaggeredOptions FastOptions() {
  StaggeredOptions o;
  o.frame.speed_mps = 0.4;
  o.step_length_m = 0.31;
  o.step_jitter_m = 0.01;
  return o;
}

template <class Options>
std::string ParameterLines(Options o) {
  std::ostringstream os;
  os << std::setprecision(6);
  o.Visit([&os](const char* name, auto& v, auto lo, auto hi, const char* doc) {
    os << "#   " << name << " = " << v << "  (" << doc << "; allowed " << lo << " .. " << hi << ")\n";
  });
  return os.str();
}

const std::vector<Family>& Families() {
  static const std::vector<Family> families = {
      {"staggered", "one stone per footstep, left and right, tops 0.08-0.16 m (+-4 cm)",
       [](std::uint64_t s) { return GenerateStaggered({}, s); }, [] { return ParameterLines(StaggeredOptions{}); }},
      {"rotated_line", "one line of large stones, both feet on one, yawed up to +-0.35 rad",
       [](std::uint64_t s) { return GenerateRotatedLine({}, s); }, [] { return ParameterLines(RotatedLineOptions{}); }},
      {"touching", "two columns of touching tiles whose tops differ by 1-2 cm",
       [](std::uint64_t s) { return GenerateTouching({}, s); }, [] { return ParameterLines(TouchingOptions{}); }},
      {"sparse", "small stones a few cm longer than the sole, 0.27-0.31 m apart",
       [](std::uint64_t s) { return GenerateSparse({}, s); }, [] { return ParameterLines(SparseOptions{}); }},
      {"kinked_beam", "a 0.28-0.34 m beam with 1-2 sideways kinks of 4-8 cm (no turning)",
       [](std::uint64_t s) { return GenerateKinkedBeam({}, s); }, [] { return ParameterLines(KinkedBeamOptions{}); }},
      {"moving", "regular stones, 1-2 pulled 4-8 cm during the swing onto them",
       [](std::uint64_t s) { return GenerateMovingStones({}, s); }, [] { return ParameterLines(MovingStoneOptions{}); }},
      // Not in mixed: a speed test, and mixed's draws stay those measured before it came.
      {"fast", "staggered stones 0.31 m apart, walked at 0.4 m/s",
       [](std::uint64_t s) { return GenerateStaggered(FastOptions(), s, "fast"); },
       [] { return ParameterLines(FastOptions()); }, false},
  };
  return families;
}

const Family* FindFamily(const std::string& name) {
  for (const auto& f : Families())
    if (name == f.name) return &f;
  return nullptr;
}

[[noreturn]] void UnknownFamily(const std::string& name) {
  std::string list;
  for (const auto& f : CourseFamilyNames()) list += (list.empty() ? "" : ", ") + f;
  throw std::invalid_argument("unknown course family '" + name + "' (families: " + list + ")");
}

}  // namespace

const std::vector<std::string>& CourseFamilyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& f : Families()) v.push_back(f.name);
    v.push_back("mixed");
    return v;
  }();
  return names;
}

MixedDraw DrawMixed(std::uint64_t seed) {
  std::mt19937_64 rng = Rng(seed, 7);
  const auto& f = Families();
  int n = 0;
  while (n < static_cast<int>(f.size()) && f[static_cast<std::size_t>(n)].in_mixed) ++n;
  MixedDraw d;
  d.family = f[static_cast<std::size_t>(UniformInt(&rng, 0, n - 1))].name;
  d.seed = 100000 + seed;  // a stream of its own: mixed course k is not the family's course k
  return d;
}

std::string CourseFileName(const std::string& family, std::uint64_t seed) {
  return "course_" + family + "_" + std::to_string(seed) + ".yaml";
}

Scenario GenerateCourse(const std::string& family, std::uint64_t seed) {
  const bool mixed = family == "mixed";
  const MixedDraw draw = mixed ? DrawMixed(seed) : MixedDraw{family, seed};
  const Family* f = FindFamily(draw.family);
  if (!f) UnknownFamily(family);
  Scenario s = f->generate(draw.seed);
  s.name = "course_" + family + "_" + std::to_string(seed);
  s.seed = seed;
  return s;
}

std::string CourseFileText(const std::string& family, std::uint64_t seed) {
  const Scenario s = GenerateCourse(family, seed);  // throws for an unknown family
  const MixedDraw draw = family == "mixed" ? DrawMixed(seed) : MixedDraw{family, seed};
  const Family* f = FindFamily(draw.family);
  std::ostringstream os;
  os << "# Course family '" << family << "', seed " << seed << ": footfall scenario generate --family " << family
     << " --seed " << seed << " --out DIR\n";
  if (family == "mixed")
    os << "# mixed draws one family per seed: this is family '" << draw.family << "', seed " << draw.seed << ".\n";
  os << "# " << draw.family << ": " << f->summary << ".\n"
     << "# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'\n"
     << "# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot\n"
     << "# first; the floor is forbidden; the goal is the goal platform's centre.\n"
     << "# Parameters (defaults of the family):\n"
     << f->parameters();
  os << ScenarioToYaml(s);
  return os.str();
}

}  // namespace footfall::sim
