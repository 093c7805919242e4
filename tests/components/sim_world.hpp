// A hand-made WorldState for the vision-side simulators' adapters: the floor box (its top
// at z = 0), the pelvis 0.8 m up, the depth camera 1 m up at x = 0.5 looking straight down.
#pragma once

#include "footfall/msg_conversion/geometry.hpp"
#include "footfall_msgs/types.hpp"

namespace footfall::components_test {

inline Eigen::Isometry3d PelvisTruth() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.0, 0.0, 0.8);
  return T;
}

/// Optical frame (z forward, x right, y down) looking straight down from 1 m at x = 0.5.
inline Eigen::Isometry3d CameraTruth() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  T.linear().col(1) = Eigen::Vector3d(-1, 0, 0);
  T.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  T.translation() = Eigen::Vector3d(0.5, 0.0, 1.0);
  return T;
}

inline footfall::msg::WorldState World(double stamp) {
  namespace mc = footfall::msg_conversion;
  footfall::msg::WorldState w;
  w.header().stamp(mc::ToTimeMsg(stamp));
  w.header().frame_id("world");
  footfall::msg::dds_::TerrainBox_ floor;
  floor.name("floor");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, -0.05);
  floor.pose(mc::ToPoseMsg(T));
  floor.size(mc::ToVector3Msg({20.0, 20.0, 0.1}));
  floor.forbidden(false);
  w.boxes().push_back(floor);
  w.pelvis(mc::ToPoseMsg(PelvisTruth()));
  w.camera(mc::ToPoseMsg(CameraTruth()));
  w.left_foot(mc::ToPoseMsg(Eigen::Isometry3d::Identity()));
  w.right_foot(mc::ToPoseMsg(Eigen::Isometry3d::Identity()));
  w.com(mc::ToPointMsg({0, 0, 0.75}));
  return w;
}

}  // namespace footfall::components_test
