// `footfall bridge` spoken to by a client nobody here wrote: @foxglove/ws-protocol's
// FoxgloveClient from the npm registry (with Foxglove's ros2idl parser and CDR reader),
// installed into a scratch folder of the build tree. It lists the channels with their
// schemas, subscribes to /planning/footsteps and receives a plan whose bytes decode to what
// was published, and /tf made from /sim/world, decoded by the same reader. Skipped, with
// the reason, where node or npm is missing or the registry cannot be reached. DDS domain 67.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "footfall/bridge/dds_bridge.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/context.hpp"
#include "footfall_msgs/types.hpp"
#include "npm_scratch.hpp"
#include "plan_fixture.hpp"

namespace fr = footfall::runtime;
namespace fb = footfall::bridge;

namespace {

// The scratch folder with the reference client installed, or "" with *why set.
std::string ClientFolder(std::string* why) {
  const std::string dir = footfall::test::NpmScratchFolder(std::string(FOOTFALL_BINARY_DIR) + "/bridge_npm",
                                                           {"@foxglove/ws-protocol@0.8", "ws@8", "@foxglove/ros2idl-parser", "@foxglove/rosmsg2-serialization"}, why);
  if (dir.empty()) return dir;
  std::filesystem::copy_file(std::string(FOOTFALL_SOURCE_DIR) + "/tests/bridge/foxglove_client.mjs", dir + "/foxglove_client.mjs",
                             std::filesystem::copy_options::overwrite_existing);
  return dir;
}

class Planner : public fr::Component {
 public:
  explicit Planner(const fr::ComponentOptions& o) : Component(o) {
    plans = create_publisher<footfall::msg::FootstepPlan>("/planning/footsteps", fr::QosProfile::Reliable(10));
    world = create_publisher<footfall::msg::WorldState>("/sim/world", fr::QosProfile::Reliable(4));
  }
  std::shared_ptr<fr::Publisher<footfall::msg::FootstepPlan>> plans;
  std::shared_ptr<fr::Publisher<footfall::msg::WorldState>> world;
};

}  // namespace

TEST(FoxgloveClient, ListsChannelsSubscribesAndDecodesAPlan) {
  std::string why;
  const std::string npm = ClientFolder(&why);
  if (npm.empty()) GTEST_SKIP() << why;

  fr::ContextOptions co;
  co.dds.domain_id = 67;
  fr::Context ctx(co);
  fr::ComponentOptions po;
  po.context = &ctx;
  po.name = "planner";
  Planner planner(po);
  ctx.Start();

  fb::DdsBridgeOptions bo;
  bo.dds.domain_id = 67;
  bo.server.address = "127.0.0.1";
  bo.server.port = 0;
  fb::DdsBridge bridge(bo);

  // The same plan over and over, until the client has one (it connects, discovers and
  // subscribes in its own time).
  const footfall::msg::FootstepPlan plan = footfall::test::MakePlan(42);
  footfall::msg::WorldState world;
  world.header().frame_id("world");
  world.header().stamp().sec(12);
  world.header().stamp().nanosec(500);
  world.pelvis().position().x(1.25);
  world.pelvis().position().z(0.77);
  world.pelvis().orientation().z(std::sin(0.25));
  world.pelvis().orientation().w(std::cos(0.25));
  world.left_foot().position().y(0.1);
  world.left_foot().orientation().w(1);
  world.right_foot().position().y(-0.1);
  world.right_foot().orientation().w(1);
  world.camera().orientation().w(1);
  world.outcome("running");
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    while (!done) {
      planner.plans->Publish(plan);
      planner.world->Publish(world);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  int code = 0;
  const std::string out = footfall::test::Shell("cd '" + npm + "' && node foxglove_client.mjs ws://127.0.0.1:" + std::to_string(bridge.port()) +
                                    " /planning/footsteps /tf /footfall/scene 2>&1",
                                &code);
  done = true;
  publisher.join();
  ASSERT_EQ(code, 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["serverInfo"]["capabilities"], nlohmann::json::array()) << "no client publishing unless asked for";
  bool found = false;
  for (const auto& c : j["channels"]) {
    if (c["topic"] != "/planning/footsteps") continue;
    found = true;
    EXPECT_EQ(c["encoding"], "cdr");
    EXPECT_EQ(c["schemaName"], "footfall/msg/FootstepPlan");
    EXPECT_EQ(c["schemaEncoding"], "ros2idl");
    EXPECT_GT(c["schemaLength"].get<int>(), 100);
  }
  EXPECT_TRUE(found) << out;
  const auto tf_channel = std::find_if(j["channels"].begin(), j["channels"].end(), [](const auto& c) { return c["topic"] == "/tf"; });
  ASSERT_NE(tf_channel, j["channels"].end()) << out;
  EXPECT_EQ((*tf_channel)["schemaName"], "tf2_msgs/msg/TFMessage");

  // The bytes are the CDR of the plan (encapsulation header included), and Foxglove's
  // reader decodes them to its fields.
  footfall::msg::dds_::FootstepPlan_PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(const_cast<footfall::msg::FootstepPlan*>(&plan), &payload));
  std::string hex;
  for (std::uint32_t i = 0; i < payload.length; ++i) hex += fmt::format("{:02x}", payload.data[i]);
  EXPECT_EQ(j["messages"]["/planning/footsteps"]["hex"], hex);
  const auto& d = j["messages"]["/planning/footsteps"]["decoded"];
  EXPECT_EQ(d["request_seq"], 42);
  EXPECT_EQ(d["reason"], "plan 42");
  EXPECT_EQ(d["header"]["frame_id"], "stance_foot");
  EXPECT_EQ(d["steps"].size(), plan.steps().size());

  // /tf: world -> pelvis, left_foot, right_foot, camera_optical, vio_odom, at the world's stamp.
  const auto& tf = j["messages"]["/tf"]["decoded"]["transforms"];
  ASSERT_EQ(tf.size(), 5u) << out;
  EXPECT_EQ(tf[0]["header"]["frame_id"], "world");
  EXPECT_EQ(tf[0]["header"]["stamp"]["sec"], 12);
  EXPECT_EQ(tf[0]["header"]["stamp"]["nsec"], 500);  // Foxglove reads builtin_interfaces/Time as {sec, nsec}
  EXPECT_EQ(tf[0]["child_frame_id"], "pelvis");
  EXPECT_EQ(tf[0]["transform"]["translation"]["x"], 1.25);
  EXPECT_EQ(tf[0]["transform"]["translation"]["z"], 0.77);
  EXPECT_EQ(tf[0]["transform"]["rotation"]["z"], std::sin(0.25));
  EXPECT_EQ(tf[0]["transform"]["rotation"]["w"], std::cos(0.25));
  EXPECT_EQ(tf[1]["child_frame_id"], "left_foot");
  EXPECT_EQ(tf[1]["transform"]["translation"]["y"], 0.1);
  EXPECT_EQ(tf[2]["child_frame_id"], "right_foot");
  EXPECT_EQ(tf[3]["child_frame_id"], "camera_optical");
  EXPECT_EQ(tf[4]["child_frame_id"], "vio_odom");
  EXPECT_EQ(tf[4]["transform"]["rotation"]["w"], 1.0);

  // /footfall/scene: the plan as Foxglove's 3D panel gets it, JSON with its JSON Schema.
  const auto scene = std::find_if(j["channels"].begin(), j["channels"].end(),
                                  [](const auto& c) { return c["topic"] == "/footfall/scene"; });
  ASSERT_NE(scene, j["channels"].end()) << out;
  EXPECT_EQ((*scene)["encoding"], "json");
  EXPECT_EQ((*scene)["schemaName"], "foxglove.SceneUpdate");
  EXPECT_EQ((*scene)["schemaEncoding"], "jsonschema");
  const auto& entities = j["messages"]["/footfall/scene"]["decoded"]["entities"];
  ASSERT_EQ(entities.size(), 1u) << out;
  EXPECT_EQ(entities[0]["id"], "plan");
  EXPECT_EQ(entities[0]["frame_id"], plan.stance().side() == 1 ? "right_foot" : "left_foot");
  EXPECT_EQ(entities[0]["cubes"].size(), plan.steps().size());
}
