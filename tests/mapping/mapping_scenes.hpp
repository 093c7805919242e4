// Scenes for the mapping tests and bench_mapping: boxes for footfall::sim::DepthCamera, the
// camera on the robot looking forward-down, and the frame view the mapper reads.
// World = the levelled base frame here (robot at the origin, yaw 0, floor top at z = 0).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "footfall/mapping/depth_frame.hpp"
#include "footfall/mapping/mapper_options.hpp"
#include "footfall/terrain/steppable_geometry.hpp"
#include "footfall/sim/depth_camera.hpp"

namespace footfall::mapping::scenes {

inline sim::Box MakeBox(const std::string& name, const Eigen::Vector3d& center,
                        const Eigen::Vector3d& size, double yaw = 0.0, bool forbidden = false) {
  sim::Box b;
  b.name = name;
  b.pose = Eigen::Isometry3d::Identity();
  b.pose.translation() = center;
  b.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.size = size;
  b.forbidden = forbidden;
  return b;
}

/// The floor: a slab whose top is at z = top_z, 8 x 6 m.
inline sim::Box Floor(double top_z = 0.0, bool forbidden = false) {
  return MakeBox("floor", {1.5, 0.0, top_z - 0.05}, {8.0, 6.0, 0.1}, 0.0, forbidden);
}

/// A stone standing on the floor (z = 0) with its top at top_z and its top centre at (x, y).
inline sim::Box Stone(const std::string& name, double x, double y, double top_z,
                      double sx = 0.3, double sy = 0.3, double yaw = 0.0) {
  return MakeBox(name, {x, y, 0.5 * top_z}, {sx, sy, top_z}, yaw);
}

/// world_T_optical of a camera at (x, 0, height) pitched down by pitch_deg, looking along +x
/// (optical z forward, x right, y down).
inline Eigen::Isometry3d CameraPose(double height = 1.3, double x = 0.1, double pitch_deg = 50.0,
                                    double y = 0.0) {
  const double p = pitch_deg * M_PI / 180.0;
  const Eigen::Vector3d z_opt(std::cos(p), 0.0, -std::sin(p));
  const Eigen::Vector3d x_opt(0.0, -1.0, 0.0);
  const Eigen::Vector3d y_opt = z_opt.cross(x_opt);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x_opt;
  T.linear().col(1) = y_opt;
  T.linear().col(2) = z_opt;
  T.translation() = Eigen::Vector3d(x, y, height);
  return T;
}

/// The mapper's view of a rendered image.
inline DepthFrame FrameOf(const std::vector<float>& depth, const sim::DepthCameraModel& m,
                          double stamp_s = 0.0) {
  DepthFrame f;
  f.depth_m = depth.data();
  f.size = depth.size();
  f.intrinsics = {m.width, m.height, m.fx, m.fy, m.cx, m.cy};
  f.stamp_s = stamp_s;
  return f;
}

/// A seeded stepping-stone field over x in [0.3, 1.9], |y| < 0.45: `count` stones 0.2 to
/// 0.35 m on a side, tops 5 to 25 cm high, random yaw, not overlapping.
inline std::vector<sim::Box> RandomSteppingStones(std::uint64_t seed, int count = 8,
                                                  bool forbidden_floor = true) {
  std::uint64_t s = seed * 0x9E3779B97F4A7C15ull + 1;
  auto uni = [&s](double lo, double hi) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  };
  std::vector<sim::Box> boxes{Floor(0.0, forbidden_floor)};
  std::vector<Eigen::Vector3d> placed;  // x, y, radius
  for (int tries = 0; static_cast<int>(placed.size()) < count && tries < 1000; ++tries) {
    const double size = uni(0.2, 0.35), x = uni(0.35, 1.8), y = uni(-0.35, 0.35);
    const double r = size * 0.75;
    bool clash = false;
    for (const auto& p : placed)
      if (std::hypot(p.x() - x, p.y() - y) < p.z() + r + 0.05) clash = true;
    if (clash) continue;
    placed.emplace_back(x, y, r);
    boxes.push_back(Stone("s" + std::to_string(placed.size()), x, y, uni(0.05, 0.25), size,
                          size * uni(0.8, 1.0), uni(-0.5, 0.5)));
  }
  return boxes;
}

/// The narrow path of Sec. VII-C: a beam 0.3 m wide along x, top at `top_z`, floor below.
inline std::vector<sim::Box> NarrowBeam(double top_z = 0.1, double width = 0.3,
                                        double y_center = 0.0) {
  return {Floor(0.0, true), MakeBox("beam", {1.5, y_center, 0.5 * top_z}, {3.0, width, top_z})};
}

/// One of bench_mapping's frames: a seeded scene, rendered, and the camera pose.
struct BenchmarkFrame {
  std::vector<float> depth;
  Eigen::Isometry3d base_T_optical;
  std::vector<sim::Box> boxes;  ///< boxes[0] is the floor
};

/// bench_mapping's frames (and the backend cross-check's): frame i is a field of 8 seeded
/// stones (seed 1000 + i) or the narrow beam, seen from a camera 1.2 to 1.5 m high pitched
/// 45 to 55 deg, sensor noise seed 77 + i.
inline std::vector<BenchmarkFrame> BenchmarkFrames(int n, bool narrow, sim::DepthCameraModel* model_out) {
  sim::DepthCameraModel model;
  sim::DepthCamera camera(model);
  *model_out = camera.model();
  std::vector<BenchmarkFrame> frames(n);
  for (int i = 0; i < n; ++i) {
    const double u = (i % 7) / 6.0, w = (i % 5) / 4.0;
    frames[i].base_T_optical = CameraPose(1.2 + 0.3 * u, 0.1, 45.0 + 10.0 * w);
    frames[i].boxes = narrow ? NarrowBeam(0.08 + 0.02 * w, 0.3, -0.05 + 0.1 * u)
                             : RandomSteppingStones(1000 + i, 8);
    camera.Reseed(77 + i);
    camera.Render(frames[i].boxes, frames[i].base_T_optical, &frames[i].depth);
  }
  return frames;
}

/// True when the top face of `b` lies wholly inside the roi in x and y.
inline bool TopInside(const sim::Box& b, const RegionOfInterest& roi) {
  for (int cx : {-1, 1})
    for (int cy : {-1, 1}) {
      const Eigen::Vector3d c = b.pose * Eigen::Vector3d(0.5 * cx * b.size.x(), 0.5 * cy * b.size.y(), 0);
      if (!(c.x() > roi.x_min && c.x() < roi.x_max && c.y() > roi.y_min && c.y() < roi.y_max)) return false;
    }
  return true;
}

/// The index of the first region whose centroid is within `tol` of the centre of b's top
/// in x, y and z, or -1: "the stone was found".
inline int RegionOfStone(const sim::Box& b, const std::vector<terrain::PlanarRegion>& regions, double tol = 0.02) {
  const Eigen::Vector3d top = b.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * b.size.z());
  for (std::size_t k = 0; k < regions.size(); ++k)
    if ((regions[k].centroid - top).cwiseAbs().maxCoeff() < tol) return static_cast<int>(k);
  return -1;
}

}  // namespace footfall::mapping::scenes
