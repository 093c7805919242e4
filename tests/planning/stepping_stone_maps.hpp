// Seeded terrain for the planner's tests and benchmark: random stepping-stone fields and
// narrow beams (the paper's Sec. VI-A and VI-C scenes), rasterized by the ground-truth
// box rasterizer, with a stance foot placed on them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "footfall/planning/footstep.hpp"
#include "footfall/planning/random.hpp"
#include "footfall/terrain/box_rasterizer.hpp"
#include "footfall/terrain/terrain_box.hpp"

namespace footfall::planning::testing {

struct TestScene {
  std::vector<terrain::TerrainBox> boxes;
  terrain::SteppableGeometry map;
  Footstep stance;
};

inline terrain::TerrainBox Box(const std::string& name, double x, double y, double top_z,
                               double sx, double sy, double yaw = 0.0) {
  terrain::TerrainBox b;
  b.name = name;
  b.size = Eigen::Vector3d(sx, sy, top_z);
  b.center = Eigen::Vector3d(x, y, 0.5 * top_z);
  b.yaw = yaw;
  return b;
}

inline void Rasterize(TestScene* s, double resolution = 0.01, double stamp_s = 0.0) {
  terrain::BoxRasterizerOptions o;
  o.resolution = resolution;
  o.stamp_s = stamp_s;
  s->map = terrain::RasterizeBoxes(s->boxes, o);
}

/// True when the top faces of `a` and `b`, each grown by `gap`/2, overlap (separating axes).
inline bool BoxesOverlap(const terrain::TerrainBox& a, const terrain::TerrainBox& b, double gap) {
  const terrain::TerrainBox* boxes[2] = {&a, &b};
  for (const terrain::TerrainBox* axis_box : boxes) {
    for (int k = 0; k < 2; ++k) {
      const double ux = k == 0 ? std::cos(axis_box->yaw) : -std::sin(axis_box->yaw);
      const double uy = k == 0 ? std::sin(axis_box->yaw) : std::cos(axis_box->yaw);
      double r = 0.0;
      for (const terrain::TerrainBox* bx : boxes) {
        const double c = std::cos(bx->yaw), s = std::sin(bx->yaw);
        r += (0.5 * bx->size.x() + 0.5 * gap) * std::abs(c * ux + s * uy) +
             (0.5 * bx->size.y() + 0.5 * gap) * std::abs(-s * ux + c * uy);
      }
      const double d = std::abs((b.center.x() - a.center.x()) * ux + (b.center.y() - a.center.y()) * uy);
      if (d > r) return false;
    }
  }
  return true;
}

/// Stone 0 carries the stance foot (right foot); stones 1..num_stones alternate left and
/// right going forward 0.20-0.30 m apart (the paper: "displaced up to 0.3 m apart"), 0.10-0.17
/// m off the centre line, each 0.28-0.36 x 0.24-0.32 m (the paper's sole covers about half a
/// stone's width), yaw +-0.25 rad, tops 0.04-0.16 m; plus `distractors` stones scattered
/// around. Stones never touch (3 cm apart at least; a draw that would is redrawn), the
/// floor is forbidden. Not every map is feasible: benchmarks decide with a reference.
inline TestScene MakeSteppingStones(std::uint64_t seed, int num_stones = 6, int distractors = 3) {
  Rng rng(seed * 7919 + 17);
  TestScene s;
  constexpr double kGap = 0.03;
  auto fits = [&](const terrain::TerrainBox& b) {
    for (const terrain::TerrainBox& o : s.boxes) {
      if (BoxesOverlap(o, b, kGap)) return false;
    }
    return true;
  };
  double x = 0.0;
  s.boxes.push_back(Box("s0", x, -0.13, 0.10, 0.32, 0.28, rng.Uniform(-0.2, 0.2)));
  for (int i = 1; i <= num_stones; ++i) {
    const double side = i % 2 == 1 ? 1.0 : -1.0;
    terrain::TerrainBox b;
    bool placed = false;
    for (int attempt = 0; attempt < 60 && !placed; ++attempt) {
      // Crowded draws move the stone a little farther along the row each time.
      const double spread = 0.01 * (attempt / 10);
      b = Box("s" + std::to_string(i), x + rng.Uniform(0.20, 0.30) + spread,
              side * rng.Uniform(0.10, 0.17), rng.Uniform(0.04, 0.16), rng.Uniform(0.28, 0.36),
              rng.Uniform(0.24, 0.32), rng.Uniform(-0.25, 0.25));
      placed = fits(b);
    }
    if (!placed) continue;
    x = b.center.x();
    s.boxes.push_back(b);
  }
  for (int i = 0; i < distractors; ++i) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      terrain::TerrainBox b = Box("d" + std::to_string(i), rng.Uniform(0.2, x), rng.Uniform(-0.6, 0.6),
                                  rng.Uniform(0.04, 0.16), rng.Uniform(0.15, 0.30),
                                  rng.Uniform(0.15, 0.30), rng.Uniform(-0.8, 0.8));
      if (fits(b)) {
        s.boxes.push_back(b);
        break;
      }
    }
  }
  Rasterize(&s);
  const terrain::TerrainBox& s0 = s.boxes[0];
  s.stance.side = Side::kRight;
  s.stance.yaw = s0.yaw + rng.Uniform(-0.05, 0.05);
  const double c = std::cos(s0.yaw), sn = std::sin(s0.yaw);
  const double lx = rng.Uniform(-0.02, 0.02), ly = rng.Uniform(-0.03, 0.03);
  s.stance.x = s0.center.x() + c * lx - sn * ly;
  s.stance.y = s0.center.y() + sn * lx + c * ly;
  s.stance.z = s0.TopZ();
  s.stance.region = 0;
  return s;
}

/// A start platform behind a beam `width` wide and 3 m long (the paper's Sec. VI-C uses
/// 0.3 m), yaw +-0.2 rad, top 0.1 m, at 5 mm resolution (the paper's narrow-path map).
/// The stance foot stands on the beam 0.3 m in, on its own half 4-7.5 cm off the centre
/// line (nearer the centre, min_step_width leaves the other foot no room on a 0.3 m beam).
inline TestScene MakeNarrowPath(std::uint64_t seed, double width = 0.30) {
  Rng rng(seed * 104729 + 3);
  TestScene s;
  const double yaw = rng.Uniform(-0.2, 0.2);
  const double c = std::cos(yaw), sn = std::sin(yaw);
  s.boxes.push_back(Box("beam", 1.5 * c, 1.5 * sn, 0.10, 3.0, width, yaw));
  s.boxes.push_back(Box("start", -0.4 * c, -0.4 * sn, 0.10, 0.8, 0.8, yaw));
  Rasterize(&s, 0.005);
  s.stance.side = rng.Uniform() < 0.5 ? Side::kLeft : Side::kRight;
  const double sign = s.stance.side == Side::kLeft ? 1.0 : -1.0;
  const double lx = 0.3, ly = sign * rng.Uniform(0.04, 0.075);
  s.stance.x = c * lx - sn * ly;
  s.stance.y = sn * lx + c * ly;
  s.stance.z = 0.10;
  s.stance.yaw = yaw + rng.Uniform(-0.05, 0.05);
  s.stance.region = 0;
  return s;
}

/// The exact test the issue asks for: every corner and every given test point of `step`'s
/// sole inside box `b`'s top face (ground truth, not the raster).
inline bool SoleInsideBox(const Footstep& step, const terrain::TerrainBox& b, double length,
                          double width) {
  const double c = std::cos(step.yaw), s = std::sin(step.yaw);
  for (double ix : {-0.5, 0.5}) {
    for (double iy : {-0.5, 0.5}) {
      const double px = ix * length, py = iy * width;
      if (!b.ContainsXY(step.x + c * px - s * py, step.y + s * px + c * py)) return false;
    }
  }
  return true;
}

/// The least ground-truth clearance of `step`'s sole corners inside box `b`'s top face, m:
/// negative when a corner hangs outside it, by that much.
inline double SoleClearanceInBox(const Footstep& step, const terrain::TerrainBox& b, double length,
                                 double width) {
  const double c = std::cos(step.yaw), s = std::sin(step.yaw);
  double least = 1e9;
  for (double ix : {-0.5, 0.5}) {
    for (double iy : {-0.5, 0.5}) {
      const double px = ix * length, py = iy * width;
      least = std::min(least, b.SignedDistanceXY(step.x + c * px - s * py, step.y + s * px + c * py));
    }
  }
  return least;
}

}  // namespace footfall::planning::testing
