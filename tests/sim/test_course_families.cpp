#include "footfall/sim/course_families.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <set>

#include "footfall/sim/sim_robot.hpp"

namespace footfall::sim {
namespace {

constexpr int kSeeds = 50;
constexpr double kTol = 1.5e-3;  // files carry millimetres

std::vector<const TerrainBoxSpec*> Stones(const Scenario& s, const std::string& prefix = "s") {
  std::vector<const TerrainBoxSpec*> v;
  for (int k = 1;; ++k) {
    const int i = s.FindBox(prefix + std::to_string(k));
    if (i < 0) return v;
    v.push_back(&s.terrain[i]);
  }
}

bool Contains(const TerrainBoxSpec& b, double x, double y) {
  const double dx = x - b.center.x(), dy = y - b.center.y();
  const double u = std::cos(b.yaw) * dx + std::sin(b.yaw) * dy, v = -std::sin(b.yaw) * dx + std::cos(b.yaw) * dy;
  return std::abs(u) <= 0.5 * b.size.x() + 1e-9 && std::abs(v) <= 0.5 * b.size.y() + 1e-9;
}

// The x range a box covers along y = c, by a 0.5 mm scan (independent of the generator's
// closed form); false when the line misses it.
bool ScanX(const TerrainBoxSpec& b, double c, double* lo, double* hi) {
  bool any = false;
  for (double x = b.center.x() - 0.6; x <= b.center.x() + 0.6; x += 5e-4) {
    if (!Contains(b, x, c)) continue;
    if (!any) *lo = x;
    *hi = x;
    any = true;
  }
  return any;
}

// Every pair of boxes overlaps by at most a millimetre (touching is fine).
void ExpectNoOverlap(const Scenario& s) {
  for (std::size_t i = 0; i < s.terrain.size(); ++i)
    for (std::size_t j = i + 1; j < s.terrain.size(); ++j)
      EXPECT_FALSE(FootprintsOverlap(s.terrain[i], s.terrain[j], 1.1e-3))
          << s.name << ": " << s.terrain[i].name << " overlaps " << s.terrain[j].name;
}

// What every course shares: the frame of course_families.hpp.
void ExpectCourseFrame(const Scenario& s, const std::string& family, std::uint64_t seed) {
  EXPECT_EQ(s.name, "course_" + family + "_" + std::to_string(seed));
  EXPECT_EQ(s.seed, seed);
  EXPECT_TRUE(s.forbidden_ground);
  EXPECT_EQ(s.terrain.front().name, "start");
  EXPECT_EQ(s.terrain.back().name, "goal");
  ASSERT_TRUE(s.GoalIsPoint());
  EXPECT_NEAR(s.goal_x, s.terrain.back().center.x(), 1e-12);
  EXPECT_NEAR(*s.goal_y, s.terrain.back().center.y(), 1e-12);
  EXPECT_DOUBLE_EQ(s.goal_radius_m, 0.3);
  EXPECT_GT(s.goal_x, 2.9);  // about 3 m of terrain, then the goal platform
  EXPECT_LT(s.goal_x, 4.2);
  EXPECT_NEAR(s.robot.speed, family == "fast" ? 0.4 : 0.3, 1e-12);
  ExpectNoOverlap(s);
}

TEST(CourseFamilies, FamiliesAreListedMixedLast) {
  const std::vector<std::string> expected = {"staggered", "rotated_line", "touching", "sparse",
                                             "kinked_beam", "moving", "fast", "mixed"};
  EXPECT_EQ(CourseFamilyNames(), expected);
  EXPECT_EQ(CourseFileName("sparse", 7), "course_sparse_7.yaml");
}

TEST(CourseFamilies, SameSeedSameFileTextAndTheFileLoads) {
  for (const auto& family : CourseFamilyNames()) {
    SCOPED_TRACE(family);
    for (std::uint64_t seed : {1u, 2u, 17u}) {
      const std::string text = CourseFileText(family, seed);
      EXPECT_EQ(text, CourseFileText(family, seed));
      EXPECT_NE(text, CourseFileText(family, seed + 1));
      // The header names family, seed and parameters; the rest is the scenario.
      EXPECT_EQ(text.rfind("# Course family '" + family + "', seed " + std::to_string(seed) + ":", 0), 0u) << text;
      EXPECT_NE(text.find("# Parameters"), std::string::npos);
      EXPECT_NE(text.find("#   length_m = 3"), std::string::npos);
      const Scenario loaded = ParseScenario(text, CourseFileName(family, seed));
      EXPECT_EQ(ScenarioToYaml(loaded), ScenarioToYaml(GenerateCourse(family, seed)));
      ExpectCourseFrame(loaded, family, seed);
    }
  }
}

// `fast` is staggered spaced for 0.4 m/s: stones 0.31 m apart, commanded at 0.4 m/s; mixed
// never draws it (its draws stay those of the six families measured before).
TEST(CourseFamilies, FastIsStaggeredSpacedForPointFourMetresASecond) {
  const Scenario s = GenerateCourse("fast", 3);
  EXPECT_NEAR(s.robot.speed, 0.4, 1e-12);
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 2; k + 1 < s.terrain.size(); ++k, ++n) sum += s.terrain[k].center.x() - s.terrain[k - 1].center.x();
  ASSERT_GT(n, 5);
  EXPECT_NEAR(sum / n, 0.31, 0.012);
  for (std::uint64_t seed = 1; seed <= 200; ++seed) EXPECT_NE(DrawMixed(seed).family, "fast") << seed;
}

TEST(CourseFamilies, UnknownFamilyListsTheFamilies) {
  try {
    GenerateCourse("lava", 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown course family 'lava' (families: staggered, rotated_line, touching, sparse, kinked_beam, "
              "moving, fast, mixed)");
  }
  EXPECT_THROW(CourseFileText("", 1), std::invalid_argument);
}

TEST(CourseFamilies, OptionsOutsideTheirRangesAreRejected) {
  StaggeredOptions s;
  s.top_range_m = 0.08;
  try {
    GenerateStaggered(s, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "StaggeredOptions.top_range_m = 0.08: must be in [0, 0.05]");
  }
  SparseOptions p;
  p.min_step_m = 0.30;
  p.max_step_m = 0.28;
  try {
    GenerateSparse(p, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "SparseOptions.max_step_m = 0.28: must be >= min_step_m = 0.3");
  }
  TouchingOptions t;
  t.min_step_m = 0.011;
  t.max_step_m = 0.014;  // no multiple of the 5 mm top lattice in between
  EXPECT_THROW(GenerateTouching(t, 1), std::invalid_argument);
  t.max_step_m = 0.015;  // a lattice value, but three tiles touching each other cannot all differ by 1.1-1.5 cm
  EXPECT_THROW(GenerateTouching(t, 1), std::invalid_argument);
  KinkedBeamOptions k;
  k.frame.length_m = 0.5;
  EXPECT_THROW(GenerateKinkedBeam(k, 1), std::invalid_argument);
}

TEST(CourseFamilies, StaggeredRespectsItsRanges) {
  const StaggeredOptions o;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario s = GenerateCourse("staggered", seed);
    ExpectCourseFrame(s, "staggered", seed);
    const auto stones = Stones(s);
    ASSERT_GE(stones.size(), 9u);
    EXPECT_EQ(stones.size() + 2, s.terrain.size());
    std::vector<double> tops = {0.10, 0.10};  // the start platform stands for stones -1, 0
    double prev_x = 0.0;
    for (std::size_t k = 0; k < stones.size(); ++k) {
      const auto& b = *stones[k];
      EXPECT_GE(b.size.x(), o.min_length_m - kTol);
      EXPECT_LE(b.size.x(), o.max_length_m + kTol);
      EXPECT_GE(b.size.y(), o.min_width_m - kTol);
      EXPECT_LE(b.size.y(), o.max_width_m + kTol);
      EXPECT_NEAR(b.TopZ(), 0.12, 0.04 + kTol) << b.name;  // tops +-4 cm
      EXPECT_LE(std::abs(b.yaw), o.max_yaw_rad + 1e-3);
      EXPECT_NEAR(b.center.y(), (k % 2 == 0 ? 1 : -1) * o.lateral_offset_m, o.lateral_jitter_m + kTol) << b.name;  // left first
      if (k > 0) {
        EXPECT_GE(b.center.x() - prev_x, 0.25 - kTol) << b.name;
        EXPECT_LE(b.center.x() - prev_x, 0.29 + kTol) << b.name;
      }
      prev_x = b.center.x();
      tops.push_back(b.TopZ());
    }
    tops.push_back(s.terrain.back().TopZ());  // the goal platform
    // The stance stone never stands more than max_rise above the swing's higher foothold.
    for (std::size_t k = 2; k < tops.size(); ++k)
      EXPECT_LE(tops[k - 1], std::max(tops[k - 2], tops[k]) + o.max_rise_m + kTol) << k;
  }
}

// Every family gives a course for every seed: a rotated line whose stones stopped fitting
// threw for seeds 56, 69 and 257 (and `--family mixed --seed 51 --count 50` with it).
TEST(CourseFamilies, EverySeedGivesACourse) {
  for (const std::string family : {"staggered", "rotated_line", "touching", "sparse", "kinked_beam", "moving", "fast", "mixed"})
    for (std::uint64_t seed = 1; seed <= 300; ++seed)
      EXPECT_NO_THROW(GenerateCourse(family, seed)) << family << " seed " << seed;
}

TEST(CourseFamilies, RotatedLineRespectsItsRanges) {
  const RotatedLineOptions o;
  double largest_yaw = 0;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) seeds.push_back(seed);
  for (std::uint64_t seed : {56u, 69u, 257u}) seeds.push_back(seed);  // drawn again (EverySeedGivesACourse)
  for (std::uint64_t seed : seeds) {
    SCOPED_TRACE(seed);
    const Scenario s = GenerateCourse("rotated_line", seed);
    ExpectCourseFrame(s, "rotated_line", seed);
    const auto stones = Stones(s);
    ASSERT_GE(stones.size(), 5u);
    std::vector<const TerrainBoxSpec*> chain = {&s.terrain.front()};
    for (const auto* b : stones) {
      EXPECT_GE(b->size.x(), o.min_length_m - kTol);
      EXPECT_LE(b->size.x(), o.max_length_m + kTol);
      EXPECT_GE(b->size.y(), o.min_width_m - kTol);
      EXPECT_LE(b->size.y(), o.max_width_m + kTol);
      EXPECT_LE(std::abs(b->yaw), o.max_yaw_rad + 1e-3);
      EXPECT_NEAR(b->TopZ(), 0.10, 0.015 + kTol);
      largest_yaw = std::max(largest_yaw, std::abs(b->yaw));
      chain.push_back(b);
    }
    chain.push_back(&s.terrain.back());
    // Along every line the feet use, consecutive boxes (start, stones, goal) are 2-6 cm
    // apart: both feet fit on each stone and a 0.3 m step crosses each gap.
    for (std::size_t i = 1; i < chain.size(); ++i)
      for (double c = -o.feet_band_m; c <= o.feet_band_m + 1e-9; c += 0.005) {
        double lo0, hi0, lo1, hi1;
        ASSERT_TRUE(ScanX(*chain[i - 1], c, &lo0, &hi0)) << chain[i - 1]->name << " y " << c;
        ASSERT_TRUE(ScanX(*chain[i], c, &lo1, &hi1)) << chain[i]->name << " y " << c;
        EXPECT_GE(lo1 - hi0, o.min_gap_m - 2e-3) << chain[i]->name << " y " << c;
        EXPECT_LE(lo1 - hi0, o.max_gap_m + 2e-3) << chain[i]->name << " y " << c;
        // Both feet side by side (0.32 m across the band) and a sole length fit on a stone.
        if (i + 1 < chain.size()) EXPECT_GE(hi1 - lo1, 0.30) << chain[i]->name;
      }
  }
  EXPECT_GT(largest_yaw, 0.30);  // the range is used, not just allowed
}

TEST(CourseFamilies, TouchingTilesDifferByOneToTwoCentimetres) {
  const TouchingOptions o;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario s = GenerateCourse("touching", seed);
    ExpectCourseFrame(s, "touching", seed);
    std::vector<const TerrainBoxSpec*> tiles;
    for (const auto* t : Stones(s, "l")) tiles.push_back(t);
    for (const auto* t : Stones(s, "r")) tiles.push_back(t);
    ASSERT_GE(tiles.size(), 14u);
    EXPECT_EQ(tiles.size() + 2, s.terrain.size());
    const TerrainBoxSpec& start = s.terrain.front();
    int touching_pairs = 0;
    for (const auto* a : tiles) {
      EXPECT_GE(a->size.x(), o.min_length_m - kTol) << a->name;
      EXPECT_LE(a->size.x(), o.max_length_m + kTol) << a->name;
      EXPECT_NEAR(a->size.y(), o.column_width_m, 1e-9);
      EXPECT_NEAR(std::abs(a->center.y()), 0.5 * o.column_width_m, 1e-9);
      EXPECT_GE(a->TopZ(), o.min_top_m - kTol);
      EXPECT_LE(a->TopZ(), o.max_top_m + kTol);
      // Touching: the start platform's front edge, or another tile's edge.
      std::vector<const TerrainBoxSpec*> others = tiles;
      others.push_back(&start);
      for (const auto* b : others) {
        if (a == b) continue;
        const double ax0 = a->center.x() - 0.5 * a->size.x(), ax1 = a->center.x() + 0.5 * a->size.x();
        const double bx0 = b->center.x() - 0.5 * b->size.x(), bx1 = b->center.x() + 0.5 * b->size.x();
        const double ay0 = a->center.y() - 0.5 * a->size.y(), ay1 = a->center.y() + 0.5 * a->size.y();
        const double by0 = b->center.y() - 0.5 * b->size.y(), by1 = b->center.y() + 0.5 * b->size.y();
        const double x_overlap = std::min(ax1, bx1) - std::max(ax0, bx0);
        const double y_overlap = std::min(ay1, by1) - std::max(ay0, by0);
        const bool touch = (std::abs(x_overlap) < 1e-6 && y_overlap > 1e-6) || (std::abs(y_overlap) < 1e-6 && x_overlap > 1e-6);
        if (!touch) continue;
        ++touching_pairs;
        const double d = std::abs(a->TopZ() - b->TopZ());
        EXPECT_GE(d, 0.01 - 1e-6) << a->name << " / " << b->name;
        EXPECT_LE(d, 0.02 + 1e-6) << a->name << " / " << b->name;
      }
    }
    EXPECT_GE(touching_pairs, 2 * static_cast<int>(tiles.size()));  // each tile touches 2+
    // Both columns end 3 m past the start platform; the goal platform stands 5 cm further.
    double far[2] = {0, 0};
    for (const auto* t : tiles) far[t->center.y() < 0] = std::max(far[t->center.y() < 0], t->center.x() + 0.5 * t->size.x());
    EXPECT_NEAR(far[0], 0.15 + 3.0, 1e-6);
    EXPECT_NEAR(far[1], 0.15 + 3.0, 1e-6);
    const TerrainBoxSpec& goal = s.terrain.back();
    EXPECT_NEAR(goal.center.x() - 0.5 * goal.size.x() - far[0], o.goal_gap_m, kTol);
  }
}

TEST(CourseFamilies, SparseStonesAreAFewCentimetresLongerThanTheSoleNearTheReachLimit) {
  const SparseOptions o;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario s = GenerateCourse("sparse", seed);
    ExpectCourseFrame(s, "sparse", seed);
    const auto stones = Stones(s);
    ASSERT_GE(stones.size(), 9u);
    for (std::size_t k = 0; k < stones.size(); ++k) {
      const auto& b = *stones[k];
      EXPECT_GE(b.size.x() - 0.22, 0.04 - kTol) << b.name;  // a few cm longer than the sole
      EXPECT_LE(b.size.x() - 0.22, 0.07 + kTol) << b.name;
      EXPECT_GE(b.size.y(), o.min_width_m - kTol);
      EXPECT_LE(b.size.y(), o.max_width_m + kTol);
      EXPECT_NEAR(b.TopZ(), 0.10, 0.01 + kTol);
      EXPECT_LE(std::abs(b.yaw), o.max_yaw_rad + 1e-3);
      EXPECT_NEAR(b.center.y(), (k % 2 == 0 ? 1 : -1) * 0.10, 0.01 + kTol);
      const double dx = b.center.x() - (k == 0 ? 0.0 : stones[k - 1]->center.x());
      EXPECT_GE(dx, o.min_step_m - kTol) << b.name;
      EXPECT_LE(dx, o.max_step_m + kTol) << b.name;  // and so under the planner's 0.35 m
    }
    // The step onto the goal platform: its back edge within reach of the last stone.
    const TerrainBoxSpec& goal = s.terrain.back();
    EXPECT_LE(goal.center.x() - 0.5 * goal.size.x() + 0.12 - stones.back()->center.x(), 0.34);
  }
}

TEST(CourseFamilies, KinkedBeamShiftsSidewaysWithoutTurning) {
  const KinkedBeamOptions o;
  std::set<std::size_t> segment_counts;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario s = GenerateCourse("kinked_beam", seed);
    ExpectCourseFrame(s, "kinked_beam", seed);
    const auto beams = Stones(s, "beam");
    ASSERT_GE(beams.size(), 2u);
    ASSERT_LE(beams.size(), 3u);
    segment_counts.insert(beams.size());
    double x = 0.13;
    for (std::size_t i = 0; i < beams.size(); ++i) {
      const auto& b = *beams[i];
      EXPECT_DOUBLE_EQ(b.yaw, 0.0);  // no turning
      EXPECT_NEAR(b.size.y(), beams[0]->size.y(), 1e-12);
      EXPECT_GE(b.size.y(), o.min_width_m - kTol);
      EXPECT_LE(b.size.y(), o.max_width_m + kTol);
      EXPECT_GE(b.size.x(), o.min_segment_m - kTol);
      EXPECT_NEAR(b.TopZ(), 0.10, 1e-9);
      EXPECT_NEAR(b.center.x() - 0.5 * b.size.x(), x, 1e-6) << b.name;  // joined edge to edge
      x = b.center.x() + 0.5 * b.size.x();
      if (i == 0) {
        EXPECT_DOUBLE_EQ(b.center.y(), 0.0);
      } else {
        const double off = std::abs(b.center.y() - beams[i - 1]->center.y());
        EXPECT_GE(off, o.min_offset_m - kTol) << b.name;
        EXPECT_LE(off, o.max_offset_m + kTol) << b.name;
        EXPECT_GE(b.size.y() - off, 0.20 - kTol);  // common width at the kink
      }
      EXPECT_LE(std::abs(b.center.y()) + 0.5 * b.size.y(), 0.35 + 1e-9);  // on the platforms' width
    }
    EXPECT_NEAR(x, 3.13, 1e-6);
    EXPECT_NEAR(s.terrain.back().center.x() - 0.5 * s.terrain.back().size.x(), x, 1e-6);
  }
  EXPECT_EQ(segment_counts.size(), 2u);  // one and two kinks both occur
}

TEST(CourseFamilies, MovingStonesArePulledDuringTheSwingOntoThem) {
  const MovingStoneOptions o;
  std::set<int> event_counts;
  bool forward = false, backward = false;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario s = GenerateCourse("moving", seed);
    ExpectCourseFrame(s, "moving", seed);
    const auto stones = Stones(s);
    ASSERT_GE(stones.size(), 9u);
    for (std::size_t k = 0; k < stones.size(); ++k) {
      EXPECT_NEAR(stones[k]->center.y(), (k % 2 == 0 ? 1 : -1) * o.lateral_offset_m, 1e-9);
      if (k > 0) {
        EXPECT_GE(stones[k]->center.x() - stones[k - 1]->center.x(), o.min_step_m - kTol);
        EXPECT_LE(stones[k]->center.x() - stones[k - 1]->center.x(), o.max_step_m + kTol);
      }
    }
    ASSERT_GE(s.events.size(), 1u);
    ASSERT_LE(s.events.size(), 2u);
    event_counts.insert(static_cast<int>(s.events.size()));
    int last_step = 0;
    for (const auto& e : s.events) {
      ASSERT_TRUE(e.at_gait.has_value());
      const int k = e.at_gait->step;
      EXPECT_GE(k, 3);
      EXPECT_GE(k, last_step + 3);
      last_step = k;
      EXPECT_EQ(e.stone, "s" + std::to_string(k));  // the stone of that step
      EXPECT_EQ(e.at_gait->phase, "swing");
      EXPECT_GE(e.at_gait->fraction, o.min_fraction - 1e-9);
      EXPECT_LE(e.at_gait->fraction, o.max_fraction + 1e-9);
      EXPECT_GE(std::abs(e.by.x()), o.min_move_m - kTol);
      EXPECT_LE(std::abs(e.by.x()), o.max_move_m + kTol);
      EXPECT_LE(std::abs(e.by.y()), o.max_lateral_move_m + kTol);
      EXPECT_DOUBLE_EQ(e.by.z(), 0.0);
      EXPECT_GE(e.over_s, o.min_over_s - 1e-9);
      EXPECT_LE(e.over_s, o.max_over_s + 1e-9);
      (e.by.x() > 0 ? forward : backward) = true;
      // After the move: no overlap, and within reach of the stones before and after.
      Scenario moved = s;
      auto& b = moved.terrain[moved.FindBox(e.stone)];
      b.center += e.by;
      ExpectNoOverlap(moved);
      const auto& before = *stones[k - 2];
      const auto& after = *stones[k];
      EXPECT_LE((b.center.x() - 0.5 * b.size.x()) - (before.center.x() + 0.5 * before.size.x()), o.max_reach_gap_m + kTol);
      EXPECT_LE((after.center.x() - 0.5 * after.size.x()) - (b.center.x() + 0.5 * b.size.x()), o.max_reach_gap_m + kTol);
    }
  }
  EXPECT_EQ(event_counts.size(), 2u);
  EXPECT_TRUE(forward && backward);
}

TEST(CourseFamilies, MixedDrawsEveryFamilyFromItsOwnStream) {
  std::map<std::string, int> drawn;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const MixedDraw d = DrawMixed(seed);
    ++drawn[d.family];
    EXPECT_NE(d.seed, seed);
    Scenario own = GenerateCourse(d.family, d.seed);
    own.name = "course_mixed_" + std::to_string(seed);
    own.seed = seed;
    EXPECT_EQ(ScenarioToYaml(GenerateCourse("mixed", seed)), ScenarioToYaml(own)) << seed;
    const std::string text = CourseFileText("mixed", seed);
    EXPECT_NE(text.find("this is family '" + d.family + "', seed " + std::to_string(d.seed)), std::string::npos);
  }
  EXPECT_EQ(drawn.size(), 6u);
  for (const auto& [family, n] : drawn) EXPECT_GE(n, 4) << family;
}

// The examples shipped in launch_configs/courses are exactly what the generator writes now
// (regenerate them with `footfall scenario generate` when a family changes), and load.
TEST(CourseFamilies, ShippedExamplesAreWhatTheGeneratorWrites) {
  const std::filesystem::path dir = std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/courses";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const std::string stem = entry.path().stem().string();  // course_<family>_<seed>
    ASSERT_EQ(stem.rfind("course_", 0), 0u);
    const auto cut = stem.rfind('_');
    const std::string family = stem.substr(7, cut - 7);
    const std::uint64_t seed = std::stoull(stem.substr(cut + 1));
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), CourseFileText(family, seed));
    EXPECT_EQ(LoadScenario(entry.path().string()).name, stem);
    ++n;
  }
  EXPECT_GE(n, 6);
}

TEST(CourseFamilies, TheRobotStandsAtTheStartOfEveryFamily) {
  for (const auto& family : CourseFamilyNames()) {
    SCOPED_TRACE(family);
    SimRobot robot(GenerateCourse(family, 3));
    for (int i = 0; i < 250; ++i) robot.Step();
    EXPECT_TRUE(robot.contacts().foot_on_terrain[0] && robot.contacts().foot_on_terrain[1]);
    EXPECT_FALSE(robot.contacts().foot_on_forbidden[0] || robot.contacts().foot_on_forbidden[1]);
    EXPECT_EQ(robot.physics_warning(), nullptr);
  }
}

}  // namespace
}  // namespace footfall::sim
