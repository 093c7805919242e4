// ROS 2 names, ros2idl schemas generated from idl/, and the QoS metadata of channels.
#include <gtest/gtest.h>

#include <set>

#include "footfall/bag/ros2_conventions.hpp"
#include "footfall_msgs/types.hpp"
#include "plan_fixture.hpp"

namespace fb = footfall::bag;
namespace fr = footfall::runtime;

TEST(Ros2Conventions, TypeNamesMapBothWays) {
  EXPECT_EQ(fb::RosTypeName("footfall::msg::dds_::FootstepPlan_"), "footfall/msg/FootstepPlan");
  EXPECT_EQ(fb::RosTypeName("rosgraph_msgs::msg::dds_::Clock_"), "rosgraph_msgs/msg/Clock");
  EXPECT_EQ(fb::RosTypeName("vendor::Thing"), "vendor/Thing");
  EXPECT_EQ(fb::DdsTypeName("sensor_msgs/msg/Image"), "sensor_msgs::msg::dds_::Image_");
  EXPECT_THROW(fb::DdsTypeName("Image"), std::invalid_argument);
  EXPECT_THROW(fb::DdsTypeName("a//b"), std::invalid_argument);
}

// Splits ros2idl data into its sections: (package resource name, IDL text).
std::vector<std::pair<std::string, std::string>> Sections(const std::string& data) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::string delimiter = std::string(80, '=') + "\nIDL: ";
  std::size_t at = 0;
  while ((at = data.find(delimiter, at)) != std::string::npos) {
    at += delimiter.size();
    const std::size_t eol = data.find('\n', at);
    const std::size_t next = data.find(delimiter, eol);
    out.emplace_back(data.substr(at, eol - at), data.substr(eol + 1, next == std::string::npos ? next : next - eol - 1));
  }
  return out;
}

TEST(Ros2Conventions, TheSchemaHoldsTheTypeFirstThenEveryTypeItUses) {
  const auto schema = fr::IdlSchema::BuiltIn();
  const std::string data = fb::Ros2IdlSchema(schema, "footfall::msg::dds_::FootstepPlan_");
  const auto sections = Sections(data);
  ASSERT_FALSE(sections.empty());
  EXPECT_EQ(sections[0].first, "footfall/msg/FootstepPlan");
  std::set<std::string> names;
  for (const auto& [n, text] : sections) names.insert(n);
  for (const char* dep : {"std_msgs/msg/Header", "builtin_interfaces/msg/Time", "footfall/msg/Footstep",
                          "geometry_msgs/msg/Pose", "geometry_msgs/msg/Point", "geometry_msgs/msg/Quaternion"})
    EXPECT_EQ(names.count(dep), 1u) << dep << " missing from\n" << data;
  EXPECT_EQ(names.size(), sections.size()) << "a section twice";
  EXPECT_EQ(data.find("dds_"), std::string::npos) << data;
  EXPECT_NE(sections[0].second.find("#include \"std_msgs/msg/Header.idl\""), std::string::npos);
  EXPECT_NE(sections[0].second.find("sequence<footfall::msg::Footstep, 8> steps;"), std::string::npos) << data;
  EXPECT_THROW(fb::Ros2IdlSchema(schema, "nobody::msg::dds_::Nothing_"), fr::IdlError);
}

// The generated IDL describes the same bytes: a sample decodes to the same YAML with it
// as with the IDL the graph was built from.
TEST(Ros2Conventions, TheGeneratedIdlDecodesTheWireBytesLikeTheOriginal) {
  const auto builtin = fr::IdlSchema::BuiltIn();
  fr::IdlSchema generated;
  for (const auto& [name, text] : Sections(fb::Ros2IdlSchema(builtin, "footfall::msg::dds_::FootstepPlan_")))
    generated.AddFile(text, name);
  const auto plan = footfall::test::MakePlan(7);
  footfall::msg::dds_::FootstepPlan_PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(const_cast<footfall::msg::FootstepPlan*>(&plan), &payload));
  const std::string a = builtin.DecodeToYaml("footfall::msg::dds_::FootstepPlan_", payload.data, payload.length, 1000);
  const std::string b = generated.DecodeToYaml("footfall::msg::FootstepPlan", payload.data, payload.length, 1000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("request_seq: 7"), std::string::npos) << a;
}

TEST(Ros2Conventions, EveryShippedTypeHasASchema) {
  const auto schema = fr::IdlSchema::BuiltIn();
  std::vector<std::string> types;
#define FOOTFALL_LIST_TYPE(pkg, Name) types.push_back(#pkg "::msg::dds_::" #Name "_");
  FOOTFALL_FOR_EACH_MSG_TYPE(FOOTFALL_LIST_TYPE)
#undef FOOTFALL_LIST_TYPE
  for (const auto& t : types) {
    EXPECT_NO_THROW(fb::Ros2IdlSchema(schema, t)) << t;
    EXPECT_EQ(fb::DdsTypeName(fb::RosTypeName(t)), t);
  }
  const std::size_t n = types.size();
  EXPECT_GT(n, 20u);
}

TEST(Ros2Conventions, PlaybackQosIsWhatEveryPublisherOffered) {
  const auto latched = fb::PlaybackQos(fb::OfferedQosYaml({{true, true, 1}, {true, true, 1}}));
  EXPECT_TRUE(latched.reliable);
  EXPECT_TRUE(latched.transient_local);
  const auto mixed = fb::PlaybackQos(fb::OfferedQosYaml({{true, true, 1}, {false, false, 5}}));
  EXPECT_FALSE(mixed.reliable);
  EXPECT_FALSE(mixed.transient_local);
  const auto none = fb::PlaybackQos("");
  EXPECT_TRUE(none.reliable);
  EXPECT_FALSE(none.transient_local);
  // rosbag2 of Humble writes numbers.
  EXPECT_TRUE(fb::PlaybackQos("- history: 3\n  depth: 0\n  reliability: 1\n  durability: 1\n").transient_local);
}
