// /tf for Foxglove's 3D panel: tf2_msgs/msg/TFMessage, serialized as ROS 2 CDR by hand
// (little-endian, XCDR1 alignment), with its ros2idl schema. Footfall's graph publishes no
// /tf of its own; the bridge makes one from the simulator's truth (/sim/world) so the
// panel can place the pelvis and the feet. Written here rather than generated from idl/
// because nothing else in the graph uses these types.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace footfall::bridge {

/// One geometry_msgs/msg/TransformStamped.
struct StampedTransform {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string parent;  ///< header.frame_id
  std::string child;   ///< child_frame_id
  std::array<double, 3> translation{};
  std::array<double, 4> rotation{0, 0, 0, 1};  ///< x, y, z, w (the ROS order)
};

/// The CDR of a TFMessage holding `transforms`, encapsulation header (CDR_LE) first.
std::vector<std::uint8_t> TfMessageCdr(const std::vector<StampedTransform>& transforms);

/// "tf2_msgs/msg/TFMessage" and its ros2idl schema (every type it uses, one section each).
const char* TfMessageSchemaName();
const std::string& TfMessageRos2Idl();

}  // namespace footfall::bridge
