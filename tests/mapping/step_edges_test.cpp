// StepEdgeDetector on synthetic voxel clouds: a 1 cm step between two level surfaces is
// found along its joint and nowhere else; steps one plane cannot hold, slopes and the
// option switched off give none.
#include "footfall/mapping/step_edges.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "footfall/mapping/voxel_downsampler.hpp"

#include "point_set_push.hpp"

namespace footfall::mapping {
namespace {

// A 0.6 x 0.6 m patch at x in [0.1, 0.7), y in [-0.3, 0.3), points every 2.5 mm at
// height(x, y) plus Gaussian noise (seeded), voxelized as the mapper does, every voxel
// labelled as one plane (one RANSAC plane holds both sides of a 1 to 3 cm step).
struct Patch {
  VoxelCloud cloud;
  std::vector<std::int16_t> label;
  MapperOptions options;
};

template <class Height>
Patch MakePatch(Height height, double noise_m = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m > 0 ? noise_m : 1.0);
  PointSet pts;
  for (double x = 0.10125; x < 0.7; x += 0.0025)
    for (double y = -0.29875; y < 0.3; y += 0.0025)
      Push(&pts, x, y, height(x, y) + (noise_m > 0 ? noise(rng) : 0.0));
  Patch p;
  p.options.roi.x_min = 0.1;
  p.options.roi.x_max = 0.7;
  p.options.roi.y_min = -0.3;
  p.options.roi.y_max = 0.3;
  VoxelDownsampler ds;
  ds.Run(pts, p.options.roi, p.options.voxel_size_m, &p.cloud);
  p.label.assign(p.cloud.points.size, 0);
  return p;
}

double CellX(const GridGeometry& g, int c) { return g.origin_x + (c % g.width + 0.5) * g.resolution; }
double CellY(const GridGeometry& g, int c) { return g.origin_y + (c / g.width + 0.5) * g.resolution; }

// Joint at x = 0.403 (inside a cell, as a real joint is), the far side `step` higher.
constexpr double kJoint = 0.403;
auto StepAt(double step) {
  return [step](double x, double) { return x < kJoint ? 0.1025 : 0.1025 + step; };
}

TEST(StepEdgeDetector, FindsACentimetreStepAlongItsJointAndNowhereElse) {
  Patch p = MakePatch(StepAt(0.01));
  StepEdgeDetector d;
  std::vector<std::uint8_t> step;
  const int n = d.Run(p.cloud, p.label, p.options, &step);
  const GridGeometry& g = p.cloud.grid;
  ASSERT_EQ(step.size(), g.cells());
  int off_joint = 0;
  for (int c = 0; c < static_cast<int>(g.cells()); ++c)
    if (step[c] && std::abs(CellX(g, c) - kJoint) > 0.02) ++off_joint;
  EXPECT_EQ(off_joint, 0);
  // Every row carries the joint: no path from one side to the other stays off step cells.
  for (int row = 0; row < g.height; ++row) {
    bool cut = false;
    for (int col = 0; col < g.width; ++col)
      if (step[static_cast<std::size_t>(row) * g.width + col] && std::abs(CellX(g, row * g.width + col) - kJoint) <= 0.02)
        cut = true;
    EXPECT_TRUE(cut) << "row " << row << " (y " << CellY(g, row * g.width) << ") has no step cell";
  }
  EXPECT_GT(n, 0);
}

TEST(StepEdgeDetector, UnderDepthNoiseTheJointIsStillCutAndFewCellsElsewhere) {
  // 3 mm of noise per point, about the camera's at 1 to 1.5 m, a 1 cm step.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Patch p = MakePatch(StepAt(0.01), 0.003, seed);
    StepEdgeDetector d;
    std::vector<std::uint8_t> step;
    d.Run(p.cloud, p.label, p.options, &step);
    const GridGeometry& g = p.cloud.grid;
    int off_joint = 0, far_cells = 0;
    for (int c = 0; c < static_cast<int>(g.cells()); ++c) {
      if (std::abs(CellX(g, c) - kJoint) <= 0.03) continue;
      ++far_cells;
      off_joint += step[c] != 0;
    }
    EXPECT_LT(off_joint, far_cells / 200) << "seed " << seed;  // < 0.5 % false step cells
    for (int row = 0; row < g.height; ++row) {
      bool cut = false;
      for (int col = 0; col < g.width; ++col)
        cut |= step[static_cast<std::size_t>(row) * g.width + col] &&
               std::abs(CellX(g, row * g.width + col) - kJoint) <= 0.02;
      EXPECT_TRUE(cut) << "seed " << seed << " row " << row;
    }
  }
}

TEST(StepEdgeDetector, StepsOnePlaneCannotHoldSlopesAndTheOptionOffGiveNone) {
  StepEdgeDetector d;
  std::vector<std::uint8_t> step;
  // 4 cm: beyond 2 plane_distance_m, two RANSAC planes' business.
  Patch high = MakePatch(StepAt(0.04));
  EXPECT_EQ(d.Run(high.cloud, high.label, high.options, &step), 0);
  // A 4 deg ramp along x: the same contrast at every link, no step.
  const double slope = std::tan(4.0 * M_PI / 180.0);
  Patch ramp = MakePatch([slope](double x, double) { return 0.1025 + slope * (x - 0.1); });
  EXPECT_EQ(d.Run(ramp.cloud, ramp.label, ramp.options, &step), 0);
  // A 1 cm step on that ramp is still a step.
  Patch ramp_step = MakePatch([slope](double x, double) {
    return 0.1025 + slope * (x - 0.1) + (x < kJoint ? 0.0 : 0.01);
  });
  EXPECT_GT(d.Run(ramp_step.cloud, ramp_step.label, ramp_step.options, &step), 0);
  // region_step_m = 0: off.
  Patch off = MakePatch(StepAt(0.01));
  off.options.region_step_m = 0.0;
  EXPECT_EQ(d.Run(off.cloud, off.label, off.options, &step), 0);
  for (std::uint8_t s : step) ASSERT_EQ(s, 0);
}

TEST(StepEdgeDetector, RegionStepIsValidatedNamingTheField) {
  MapperOptions o;
  o.region_step_m = -0.001;
  EXPECT_NE(o.Validate().find("region_step_m"), std::string::npos);
  o.region_step_m = o.plane_distance_m + 0.001;
  EXPECT_NE(o.Validate().find("region_step_m"), std::string::npos);
  o.region_step_m = 0.0;
  EXPECT_EQ(o.Validate(), "");
}

}  // namespace
}  // namespace footfall::mapping
