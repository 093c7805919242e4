// The bridge's 3D scene for Foxglove: foxglove.SceneUpdate JSON on /footfall/scene made
// from the maps and plans. First the builder alone (entities, frames, poses, the plan and
// revision lifecycle), every message checked against the JSON Schema the channel carries;
// then through the DDS bridge, with a plain Beast client: the channel is advertised with
// its schema, and a map and a plan published over DDS (domain 69) arrive as entities.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "footfall/bridge/dds_bridge.hpp"
#include "footfall/bridge/scene_update.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/context.hpp"
#include "footfall_msgs/types.hpp"
#include "json_schema_check.hpp"
#include "scene_client.hpp"

namespace fb = footfall::bridge;
namespace fr = footfall::runtime;
using nlohmann::json;
using footfall::test::Check;

namespace {

footfall::msg::TerrainMap MakeMap(double yaw) {
  footfall::msg::TerrainMap m;
  m.header().frame_id("base_level");
  m.header().stamp().sec(7);
  m.header().stamp().nanosec(250000000);
  m.frame_seq(31);
  m.base_pose().position().x(1.5);
  m.base_pose().position().z(0.8);
  // A base pitched 0.1 rad and turned `yaw`: the map's frame keeps the yaw only.
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2), cp = std::cos(0.05), sp = std::sin(0.05);
  m.base_pose().orientation().w(cy * cp);
  m.base_pose().orientation().x(-sy * sp);
  m.base_pose().orientation().y(cy * sp);
  m.base_pose().orientation().z(sy * cp);
  for (int r = 0; r < 2; ++r) {
    footfall::msg::PlanarRegion region;
    region.id(r);
    for (int k = 0; k < 4 + r; ++k) {
      geometry_msgs::msg::Point p;
      p.x(0.3 * r + 0.1 * std::cos(k * 1.2));
      p.y(0.1 * std::sin(k * 1.2));
      p.z(-0.75);
      region.boundary().push_back(p);
    }
    m.regions().push_back(region);
  }
  return m;
}

footfall::msg::FootstepPlan MakePlan(std::uint32_t seq, std::uint32_t revision, bool unsolicited, int stamp_s, int steps,
                                     std::uint8_t side = 1) {
  footfall::msg::FootstepPlan p;
  p.header().frame_id("stance_foot");
  p.header().stamp().sec(stamp_s);
  p.request_seq(seq);
  p.revision(revision);
  p.unsolicited(unsolicited);
  p.stance().side(side);
  p.stance().pose().orientation().w(1);
  for (int i = 0; i < steps; ++i) {
    footfall::msg::Footstep s;
    s.side(static_cast<std::uint8_t>((side + 1 + i) % 2));
    s.pose().position().x(0.3 * (i + 1));
    s.pose().position().y(i % 2 == 0 ? 0.2 : 0.0);
    s.pose().orientation().z(std::sin(0.05 * i));
    s.pose().orientation().w(std::cos(0.05 * i));
    p.steps().push_back(s);
  }
  return p;
}

}  // namespace

TEST(SceneUpdate, SchemaIsFoxglovesShape) {
  const json schema = json::parse(fb::SceneUpdateJsonSchema());
  EXPECT_EQ(schema["title"], "foxglove.SceneUpdate");
  const json& entity = schema["properties"]["entities"]["items"];
  EXPECT_EQ(entity["title"], "foxglove.SceneEntity");
  EXPECT_EQ(entity["properties"]["timestamp"]["title"], "time");  // Foxglove's {sec, nsec}
  EXPECT_EQ(entity["properties"]["lines"]["items"]["title"], "foxglove.LinePrimitive");
  EXPECT_EQ(entity["properties"]["cubes"]["items"]["title"], "foxglove.CubePrimitive");
  // The checker used below does refuse what breaks the schema.
  EXPECT_NE(Check(schema, json{{"entities", json::array({{{"id", "x"}}})}, {"deletions", json::array()}}), "");
  EXPECT_NE(Check(schema, json{{"entities", json::array()}}), "");
}

TEST(SceneUpdate, MapRegionsAreOutlinesInTheVioFrame) {
  const json schema = json::parse(fb::SceneUpdateJsonSchema());
  fb::SceneBuilder b;
  const double yaw = 0.7;
  const json u = json::parse(b.OnMap(MakeMap(yaw)));
  EXPECT_EQ(Check(schema, u), "") << u.dump(1);
  ASSERT_EQ(u["entities"].size(), 1u);
  const json& e = u["entities"][0];
  EXPECT_EQ(e["id"], "terrain_regions");
  EXPECT_EQ(e["frame_id"], "vio_odom");
  EXPECT_EQ(e["timestamp"]["sec"], 7);
  EXPECT_EQ(e["timestamp"]["nsec"], 250000000);
  ASSERT_EQ(e["lines"].size(), 2u);
  for (int r = 0; r < 2; ++r) {
    const json& l = e["lines"][r];
    EXPECT_EQ(l["type"], 1);  // LINE_LOOP
    ASSERT_EQ(l["points"].size(), static_cast<std::size_t>(4 + r));
    EXPECT_DOUBLE_EQ(l["points"][0]["x"].get<double>(), 0.3 * r + 0.1);
    EXPECT_DOUBLE_EQ(l["points"][0]["z"].get<double>(), -0.75);
    // The line's pose is the levelled base: the base's position, its yaw and no pitch.
    const json& q = l["pose"]["orientation"];
    EXPECT_DOUBLE_EQ(l["pose"]["position"]["x"].get<double>(), 1.5);
    EXPECT_DOUBLE_EQ(l["pose"]["position"]["z"].get<double>(), 0.8);
    EXPECT_NEAR(q["z"].get<double>(), std::sin(yaw / 2), 1e-12);
    EXPECT_NEAR(q["w"].get<double>(), std::cos(yaw / 2), 1e-12);
    EXPECT_NEAR(q["x"].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(q["y"].get<double>(), 0.0, 1e-12);
  }
  // An empty map clears the outlines (the entity is replaced with none).
  footfall::msg::TerrainMap empty = MakeMap(0);
  empty.empty(true);
  empty.empty_reason("bad frame");
  const json v = json::parse(b.OnMap(empty));
  EXPECT_EQ(Check(schema, v), "");
  EXPECT_EQ(v["entities"][0]["lines"].size(), 0u);
}

TEST(SceneUpdate, PlansAndRevisionsAreSolesInTheStanceFootFrame) {
  const json schema = json::parse(fb::SceneUpdateJsonSchema());
  fb::SceneBuilder b;
  const json plan = json::parse(b.OnPlan(MakePlan(5, 0, false, 20, 3)));
  EXPECT_EQ(Check(schema, plan), "") << plan.dump(1);
  ASSERT_EQ(plan["entities"].size(), 1u);
  const json& e = plan["entities"][0];
  EXPECT_EQ(e["id"], "plan");
  EXPECT_EQ(e["frame_id"], "right_foot");  // stance side 1
  EXPECT_EQ(e["timestamp"]["sec"], 20);
  EXPECT_EQ(e["frame_locked"], false);
  ASSERT_EQ(e["cubes"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const json& c = e["cubes"][i];
    EXPECT_DOUBLE_EQ(c["pose"]["position"]["x"].get<double>(), 0.3 * (i + 1));
    EXPECT_DOUBLE_EQ(c["pose"]["orientation"]["z"].get<double>(), std::sin(0.05 * i));
    EXPECT_DOUBLE_EQ(c["size"]["x"].get<double>(), 0.22);
    EXPECT_DOUBLE_EQ(c["size"]["y"].get<double>(), 0.12);
    EXPECT_GT(c["color"]["b"].get<double>(), c["color"]["r"].get<double>());  // blue
  }
  // The answer removes the previous request's revision.
  ASSERT_EQ(plan["deletions"].size(), 1u);
  EXPECT_EQ(plan["deletions"][0]["id"], "revision");

  // A revision of request 5, sent later: orange, stamped with the answer's stamp (the
  // stance foot was down then), in the same stance frame.
  const json rev = json::parse(b.OnPlan(MakePlan(5, 1, true, 21, 2)));
  EXPECT_EQ(Check(schema, rev), "");
  ASSERT_EQ(rev["entities"].size(), 1u);
  EXPECT_EQ(rev["entities"][0]["id"], "revision");
  EXPECT_EQ(rev["entities"][0]["frame_id"], "right_foot");
  EXPECT_EQ(rev["entities"][0]["timestamp"]["sec"], 20);
  EXPECT_EQ(rev["entities"][0]["cubes"].size(), 2u);
  EXPECT_GT(rev["entities"][0]["cubes"][0]["color"]["r"].get<double>(), rev["entities"][0]["cubes"][0]["color"]["b"].get<double>());
  EXPECT_TRUE(rev["deletions"].empty());

  // A failed answer to the next request: nothing to walk, both go.
  auto failed = MakePlan(6, 0, false, 22, 0, 0);
  failed.status(2);
  const json f = json::parse(b.OnPlan(failed));
  EXPECT_EQ(Check(schema, f), "");
  EXPECT_TRUE(f["entities"].empty());
  ASSERT_EQ(f["deletions"].size(), 2u);
  EXPECT_EQ(f["deletions"][1]["id"], "plan");
  EXPECT_EQ(f["deletions"][1]["timestamp"]["sec"], 22);
}

namespace {

class Publisher : public fr::Component {
 public:
  explicit Publisher(const fr::ComponentOptions& o) : Component(o) {
    maps = create_publisher<footfall::msg::TerrainMap>("/terrain/map", fr::QosProfile::Reliable(2));
    plans = create_publisher<footfall::msg::FootstepPlan>("/planning/footsteps", fr::QosProfile::Reliable(4));
  }
  std::shared_ptr<fr::Publisher<footfall::msg::TerrainMap>> maps;
  std::shared_ptr<fr::Publisher<footfall::msg::FootstepPlan>> plans;
};


}  // namespace

TEST(SceneUpdate, TheBridgeAdvertisesAndSendsTheScene) {
  fr::ContextOptions co;
  co.dds.domain_id = 69;
  fr::Context ctx(co);
  fr::ComponentOptions po;
  po.context = &ctx;
  po.name = "graph";
  Publisher pub(po);
  ctx.Start();
  fb::DdsBridgeOptions bo;
  bo.dds.domain_id = 69;
  bo.server.address = "127.0.0.1";
  bo.server.port = 0;
  fb::DdsBridge bridge(bo);

  fb::test::SceneClient client(bridge.port());

  std::atomic<bool> done{false};
  std::thread publisher([&] {
    const auto map = MakeMap(0.3);
    const auto plan = MakePlan(9, 0, false, 30, 4);
    while (!done) {
      pub.maps->Publish(map);
      pub.plans->Publish(plan);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  // Advertisements until /footfall/scene appears; then subscribe and read entities.
  bool got_map = false, got_plan = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((!got_map || !got_plan) && std::chrono::steady_clock::now() < until) {
    const std::string text = client.NextMessageData();
    // Message Data: opcode 1, subscription id (4), timestamp (8), payload.
    ASSERT_GE(text.size(), 13u);
    ASSERT_EQ(static_cast<std::uint8_t>(text[0]), 1);
    const json u = json::parse(text.substr(13));
    for (const auto& e : u["entities"]) {
      if (e["id"] == "terrain_regions") {
        got_map = true;
        EXPECT_EQ(e["frame_id"], "vio_odom");
        EXPECT_EQ(e["lines"].size(), 2u);
      }
      if (e["id"] == "plan") {
        got_plan = true;
        EXPECT_EQ(e["frame_id"], "right_foot");
        EXPECT_EQ(e["cubes"].size(), 4u);
        EXPECT_DOUBLE_EQ(e["cubes"][3]["pose"]["position"]["x"].get<double>(), 1.2);
      }
    }
  }
  done = true;
  publisher.join();
  const json& scene_channel = client.scene_channel();
  ASSERT_FALSE(scene_channel.is_null()) << "no /footfall/scene advertised";
  EXPECT_EQ(scene_channel["encoding"], "json");
  EXPECT_EQ(scene_channel["schemaName"], "foxglove.SceneUpdate");
  EXPECT_EQ(scene_channel["schemaEncoding"], "jsonschema");
  EXPECT_EQ(json::parse(scene_channel["schema"].get<std::string>())["title"], "foxglove.SceneUpdate");
  EXPECT_TRUE(got_map);
  EXPECT_TRUE(got_plan);
}
