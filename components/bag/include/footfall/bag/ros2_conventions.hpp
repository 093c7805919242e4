// How a bag names and describes what it records, the ROS 2 way (MCAP's "ros2" profile), so
// Foxglove and `ros2 bag` read it: ROS 2 type names (footfall/msg/FootstepPlan) for the
// DDS types rosidl's mapping gives (footfall::msg::dds_::FootstepPlan_), schemas in the
// "ros2idl" encoding generated from the IDL Footfall ships (idl/), and each channel's
// publishers' QoS in the "offered_qos_profiles" metadata.
#pragma once

#include <string>
#include <vector>

#include "footfall/runtime/idl_schema.hpp"

namespace footfall::bag {

/// "footfall::msg::dds_::FootstepPlan_" -> "footfall/msg/FootstepPlan". A name outside
/// the rosidl mapping keeps its parts, joined by '/' ("a::B" -> "a/B").
std::string RosTypeName(const std::string& dds_type);
/// The inverse: "footfall/msg/FootstepPlan" -> "footfall::msg::dds_::FootstepPlan_".
/// Throws std::invalid_argument for a name that is not pkg/msg/Name.
std::string DdsTypeName(const std::string& ros_type);

/// The schema data of `dds_type` in the "ros2idl" encoding: the type and every type it
/// uses, each as its own "IDL: pkg/msg/Name" section in plain ROS 2 IDL (no dds_ module,
/// no trailing '_'), so a reader finds the type its schema name names. Throws
/// runtime::IdlError when the type, or a type it uses, is not in `schema`.
std::string Ros2IdlSchema(const runtime::IdlSchema& schema, const std::string& dds_type);

/// One publisher's QoS as rosbag2 records it.
struct OfferedQos {
  bool reliable = true;
  bool transient_local = false;
  int depth = 10;
};
/// The "offered_qos_profiles" YAML for these publishers.
std::string OfferedQosYaml(const std::vector<OfferedQos>& publishers);
/// The QoS a player offers to stand in for them: reliable / transient-local only when
/// every recorded publisher was (an empty or unreadable text gives reliable, volatile).
OfferedQos PlaybackQos(const std::string& offered_qos_yaml);

}  // namespace footfall::bag
