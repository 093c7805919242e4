// The IDL reader and CDR decoder behind `footfall topic echo`: a sample serialised by
// fastddsgen's code decodes to the same field values.
#include <gtest/gtest.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "footfall/runtime/idl_schema.hpp"
#include "footfall/runtime/message_traits.hpp"
#include "plan_fixture.hpp"

namespace fr = footfall::runtime;

namespace {
template <class T>
std::vector<std::uint8_t> Serialize(T& msg) {
  typename fr::MessageTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  EXPECT_TRUE(type.serialize(&msg, &payload));
  return {payload.data, payload.data + payload.length};
}
}  // namespace

TEST(IdlSchema, BuiltInKnowsEveryTopicType) {
  const auto s = fr::IdlSchema::BuiltIn();
#define CHECK_TYPE(pkg, Name) EXPECT_TRUE(s.Has(#pkg "::msg::dds_::" #Name "_")) << #Name;
  FOOTFALL_FOR_EACH_MSG_TYPE(CHECK_TYPE)
#undef CHECK_TYPE
}

TEST(IdlSchema, DecodesAFootstepPlanFieldByField) {
  auto plan = footfall::test::MakePlan(7);
  const auto bytes = Serialize(plan);
  const std::string y = fr::IdlSchema::BuiltIn().DecodeToYaml("footfall::msg::dds_::FootstepPlan_", bytes.data(),
                                                               bytes.size());
  EXPECT_NE(y.find("header:\n  stamp:\n    sec: 1007\n    nanosec: 7000\n  frame_id: 'stance_foot'\n"),
            std::string::npos)
      << y;
  EXPECT_NE(y.find("request_seq: 7\n"), std::string::npos) << y;
  EXPECT_NE(y.find("unsolicited: true\n"), std::string::npos) << y;
  EXPECT_NE(y.find("reason: 'plan 7'\n"), std::string::npos) << y;
  EXPECT_NE(y.find("steps:\n- side: 1\n  pose:\n    position:\n      x: 0.257\n"), std::string::npos) << y;
  EXPECT_NE(y.find("samples: 507\n"), std::string::npos) << y;
}

TEST(IdlSchema, LongPrimitiveSequencesAreCut) {
  sensor_msgs::msg::Image img;
  img.data().assign(1000, 9);
  img.encoding("32FC1");
  const auto bytes = Serialize(img);
  const std::string y = fr::IdlSchema::BuiltIn().DecodeToYaml("sensor_msgs::msg::dds_::Image_", bytes.data(),
                                                               bytes.size(), 4);
  EXPECT_NE(y.find("data: [9, 9, 9, 9, ...]  # 1000 items, first 4 shown"), std::string::npos) << y;
}

TEST(IdlSchema, FixedArraysDecode) {
  footfall::msg::RobotState s;
  s.joint_position()[11] = 0.5;
  s.tick(3);
  const auto bytes = Serialize(s);
  const std::string y = fr::IdlSchema::BuiltIn().DecodeToYaml("footfall::msg::dds_::RobotState_", bytes.data(),
                                                               bytes.size());
  EXPECT_NE(y.find("joint_position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.5]"), std::string::npos) << y;
  EXPECT_NE(y.find("tick: 3"), std::string::npos) << y;
}

TEST(IdlSchema, BoundsAreCheckedOnThePayload) {
  const auto schema = fr::IdlSchema::BuiltIn();
  EXPECT_TRUE(schema.HasBounds("footfall::msg::dds_::FootstepPlan_"));
  EXPECT_TRUE(schema.HasBounds("footfall::msg::dds_::FootstepRequest_"));
  EXPECT_FALSE(schema.HasBounds("sensor_msgs::msg::dds_::Image_"));
  auto plan = footfall::test::MakePlan(7);
  plan.steps().resize(8);
  auto bytes = Serialize(plan);
  EXPECT_EQ(schema.CheckBounds("footfall::msg::dds_::FootstepPlan_", bytes.data(), bytes.size()), "");
  plan.steps().resize(10000);
  bytes = Serialize(plan);
  EXPECT_EQ(schema.CheckBounds("footfall::msg::dds_::FootstepPlan_", bytes.data(), bytes.size()),
            "steps: 10000 elements (IDL bound 8)");
  // A count that claims more than the payload holds is malformed, not a huge allocation.
  plan.steps().resize(2);
  bytes = Serialize(plan);
  bytes.resize(bytes.size() - 40);
  EXPECT_THROW(schema.CheckBounds("footfall::msg::dds_::FootstepPlan_", bytes.data(), bytes.size()), fr::IdlError);
  // Unbounded primitive runs are skipped whole: a 1 MB image is checked without reading it.
  sensor_msgs::msg::Image img;
  img.data().assign(1 << 20, 1);
  const auto ib = Serialize(img);
  EXPECT_EQ(schema.CheckBounds("sensor_msgs::msg::dds_::Image_", ib.data(), ib.size()), "");
}

TEST(IdlSchema, TruncatedPayloadIsAnError) {
  auto plan = footfall::test::MakePlan(3);
  auto bytes = Serialize(plan);
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(fr::IdlSchema::BuiltIn().DecodeToYaml("footfall::msg::dds_::FootstepPlan_", bytes.data(), bytes.size()),
               fr::IdlError);
}

TEST(IdlSchema, SyntaxErrorNamesFileAndLine) {
  fr::IdlSchema s;
  try {
    s.AddFile("module a {\n struct B { int32 x; \n}; };\n union U {};", "x.idl");
    FAIL();
  } catch (const fr::IdlError& e) {
    EXPECT_NE(std::string(e.what()).find("x.idl:4: unsupported definition 'union'"), std::string::npos) << e.what();
  }
}
