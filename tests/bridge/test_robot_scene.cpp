// The robot's links in the bridge's 3D scene: entity "robot" of /footfall/scene made from
// RobotState with the controller's forward kinematics. The builder alone (the standing
// pose: joint centres where LegIk::Forward puts them, the soles 0.768 m below the pelvis as
// docs/robot_model.md says; each leg read from its own six joints; refusals; throttling),
// every message checked against the schema the channel carries; then through the DDS
// bridge (domain 70) with a plain Beast client.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "footfall/bridge/dds_bridge.hpp"
#include "footfall/bridge/robot_scene.hpp"
#include "footfall/bridge/scene_update.hpp"
#include "footfall/control/leg_ik.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/context.hpp"
#include "footfall_msgs/types.hpp"
#include "json_schema_check.hpp"
#include "scene_client.hpp"

namespace fb = footfall::bridge;
namespace fc = footfall::control;
namespace fr = footfall::runtime;
using footfall::test::Check;
using nlohmann::json;

namespace {

footfall::msg::RobotState MakeState(const fc::JointVector& q, int sec, std::uint32_t nsec, const std::string& frame = "pelvis") {
  footfall::msg::RobotState s;
  s.header().frame_id(frame);
  s.header().stamp().sec(sec);
  s.header().stamp().nanosec(nsec);
  s.tick(77);
  for (int i = 0; i < fc::kNumJoints; ++i) s.joint_position()[static_cast<std::size_t>(i)] = q[i];
  return s;
}

fc::JointVector Standing() {
  const fc::RobotModel m;
  fc::JointVector q;
  q << m.q_stand, m.q_stand;
  return q;
}

Eigen::Vector3d V(const json& j) { return {j["x"].get<double>(), j["y"].get<double>(), j["z"].get<double>()}; }
Eigen::Quaterniond Q(const json& j) {
  return Eigen::Quaterniond(j["w"].get<double>(), j["x"].get<double>(), j["y"].get<double>(), j["z"].get<double>());
}

// The two ends of a Foxglove cylinder: its centre -/+ half its height along its z axis.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Ends(const json& c) {
  const Eigen::Vector3d centre = V(c["pose"]["position"]);
  const Eigen::Vector3d axis = Q(c["pose"]["orientation"]) * Eigen::Vector3d::UnitZ();
  const double h = c["size"]["z"].get<double>();
  return {centre - 0.5 * h * axis, centre + 0.5 * h * axis};
}

void ExpectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol, const std::string& what) {
  EXPECT_LT((a - b).norm(), tol) << what << ": " << a.transpose() << " vs " << b.transpose();
}

// Checks the entity's geometry against LegIk::Forward for joint vector q.
void ExpectRobotDrawn(const json& e, const fc::JointVector& q) {
  const fc::LegIk ik;
  const fc::RobotModel& m = ik.model();
  ASSERT_EQ(e["cubes"].size(), 3u);      // torso, left foot, right foot
  ASSERT_EQ(e["cylinders"].size(), 4u);  // left thigh, shank, right thigh, shank
  ASSERT_EQ(e["lines"].size(), 2u);      // one skeleton per leg
  for (int i = 0; i < 2; ++i) {
    const auto side = static_cast<fc::Side>(i);
    const fc::LegPoints p = ik.Forward(side, q.segment<6>(6 * i), Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    const std::string leg = fc::Name(side);
    const json& pts = e["lines"][i]["points"];
    ASSERT_EQ(pts.size(), 4u);
    ExpectNear(V(pts[0]), p.hip, 1e-12, leg + " hip");
    ExpectNear(V(pts[1]), p.knee, 1e-12, leg + " knee");
    ExpectNear(V(pts[2]), p.ankle, 1e-12, leg + " ankle");
    ExpectNear(V(pts[3]), p.sole, 1e-12, leg + " sole");
    const auto [thigh_low, thigh_up] = Ends(e["cylinders"][2 * i]);
    ExpectNear(thigh_low, p.knee, 1e-9, leg + " thigh lower end");
    ExpectNear(thigh_up, p.hip, 1e-9, leg + " thigh upper end");
    const auto [shank_low, shank_up] = Ends(e["cylinders"][2 * i + 1]);
    ExpectNear(shank_low, p.ankle, 1e-9, leg + " shank lower end");
    ExpectNear(shank_up, p.knee, 1e-9, leg + " shank upper end");
    EXPECT_NEAR(e["cylinders"][2 * i]["size"]["z"].get<double>(), m.thigh_length, 1e-12);
    EXPECT_NEAR(e["cylinders"][2 * i + 1]["size"]["z"].get<double>(), m.shank_length, 1e-12);
    // The foot box: centred foot_com_below_ankle below the ankle along the foot's z axis,
    // oriented as the foot, its bottom face the sole.
    const json& foot = e["cubes"][1 + i];
    const Eigen::Quaterniond qf = Q(foot["pose"]["orientation"]);
    EXPECT_LT((qf.toRotationMatrix() - p.foot_rotation).norm(), 1e-9) << leg;
    ExpectNear(V(foot["pose"]["position"]), p.ankle + p.foot_rotation * Eigen::Vector3d(0, 0, -m.foot_com_below_ankle), 1e-12,
               leg + " foot centre");
    ExpectNear(V(foot["size"]), Eigen::Vector3d(0.22, 0.12, 0.03), 1e-12, leg + " foot size");
    ExpectNear(V(foot["pose"]["position"]) - 0.5 * foot["size"]["z"].get<double>() * (p.foot_rotation * Eigen::Vector3d::UnitZ()),
               p.sole, 1e-12, leg + " foot bottom at the sole");
  }
}

}  // namespace

TEST(RobotScene, StandingPoseIsDrawnWhereTheControllersKinematicsPutIt) {
  const json schema = json::parse(fb::SceneUpdateJsonSchema());
  EXPECT_EQ(schema["properties"]["entities"]["items"]["properties"]["cylinders"]["items"]["title"], "foxglove.CylinderPrimitive");
  fb::RobotSceneBuilder b;
  const fc::JointVector q = Standing();
  const std::string text = b.OnRobotState(MakeState(q, 3, 500000000));
  ASSERT_FALSE(text.empty());
  const json u = json::parse(text);
  EXPECT_EQ(Check(schema, u), "") << u.dump(1);
  EXPECT_TRUE(u["deletions"].empty());
  ASSERT_EQ(u["entities"].size(), 1u);
  const json& e = u["entities"][0];
  EXPECT_EQ(e["id"], "robot");
  EXPECT_EQ(e["frame_id"], "pelvis");  // /tf's pelvis frame places it in the world
  EXPECT_EQ(e["frame_locked"], true);   // it moves with the pelvis
  EXPECT_EQ(e["timestamp"]["sec"], 3);
  EXPECT_EQ(e["timestamp"]["nsec"], 500000000);
  ExpectRobotDrawn(e, q);
  // docs/robot_model.md's standing pose: the pelvis 0.768 m above the soles (hip-to-ankle
  // (0.40 + 0.40) cos 0.4575 = 0.7177 m, plus the 0.05 m ankle height), each sole under
  // its hip (the thigh's lean forward undone by the shank's), feet level.
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d sole = V(e["lines"][i]["points"][3]);
    EXPECT_NEAR(sole.z(), -(0.8 * std::cos(0.4575) + 0.05), 1e-12);
    EXPECT_NEAR(sole.z(), -0.768, 5e-4);
    EXPECT_NEAR(sole.x(), 0.0, 1e-12);
    EXPECT_NEAR(sole.y(), i == 0 ? 0.10 : -0.10, 1e-12);
    const Eigen::Vector3d knee = V(e["lines"][i]["points"][1]);
    EXPECT_NEAR(knee.x(), 0.40 * std::sin(0.4575), 1e-12);  // hip pitch -0.4575: the knee ahead
    EXPECT_NEAR(e["cubes"][1 + i]["pose"]["orientation"]["w"].get<double>(), 1.0, 1e-12);
  }
  // The torso box of biped.xml, in the pelvis frame.
  ExpectNear(V(e["cubes"][0]["pose"]["position"]), Eigen::Vector3d(0, 0, 0.20), 1e-12, "torso centre");
  ExpectNear(V(e["cubes"][0]["size"]), Eigen::Vector3d(0.20, 0.30, 0.50), 1e-12, "torso size");
  EXPECT_EQ(b.stats().drawn, 1u);
  EXPECT_EQ(b.stats().refused, 0u);
}

TEST(RobotScene, EachLegIsDrawnFromItsOwnSixJoints) {
  // Left leg rolled out and yawed, right knee bent far: a swapped or shifted joint range
  // draws a different leg.
  fc::JointVector q = Standing();
  q[0] = 0.3;   // left hip yaw
  q[1] = 0.2;   // left hip roll
  q[5] = -0.1;  // left ankle roll
  q[8] = -1.0;  // right hip pitch
  q[9] = 1.6;   // right knee
  fb::RobotSceneBuilder b;
  const json u = json::parse(b.OnRobotState(MakeState(q, 1, 0)));
  EXPECT_EQ(Check(json::parse(fb::SceneUpdateJsonSchema()), u), "");
  ExpectRobotDrawn(u["entities"][0], q);
  const fc::LegIk ik;
  const Eigen::Vector3d left_knee = V(u["entities"][0]["lines"][0]["points"][1]);
  const Eigen::Vector3d right_knee = V(u["entities"][0]["lines"][1]["points"][1]);
  EXPECT_GT(left_knee.y(), 0.10 + 0.05);  // rolled outward (to +y)
  EXPECT_GT(right_knee.x(), 0.30);        // hip pitch -1.0: the thigh far forward
  // The check above can fail: a swap of the legs' joints is told apart.
  fc::JointVector swapped;
  swapped << q.segment<6>(6), q.segment<6>(0);
  const auto wrong = ik.Forward(fc::Side::kLeft, swapped.segment<6>(0), Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  EXPECT_GT((wrong.knee - left_knee).norm(), 0.1);
}

TEST(RobotScene, InvalidStatesAreRefusedAndCounted) {
  fb::RobotSceneBuilder b;
  fc::JointVector q = Standing();
  q[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.OnRobotState(MakeState(q, 1, 0)), "");
  EXPECT_EQ(b.stats().refused, 1u);
  EXPECT_EQ(b.stats().last_refusal, "joint_position is not finite");
  q = Standing();
  q[10] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(b.OnRobotState(MakeState(q, 1, 0)), "");
  EXPECT_EQ(b.stats().refused, 2u);
  EXPECT_EQ(b.OnRobotState(MakeState(Standing(), 1, 0, "world")), "");
  EXPECT_EQ(b.stats().refused, 3u);
  EXPECT_NE(b.stats().last_refusal.find("'world'"), std::string::npos) << b.stats().last_refusal;
  EXPECT_EQ(b.stats().drawn, 0u);
  // A refused state does not count as drawn for the throttle: the next good one is drawn.
  EXPECT_NE(b.OnRobotState(MakeState(Standing(), 1, 0)), "");
  EXPECT_EQ(b.stats().drawn, 1u);
}

TEST(RobotScene, StatesAreDrawnAtMostOncePerPeriodOfTheirStamps) {
  fb::RobotSceneBuilder b(fc::RobotModel(), 0.02);
  EXPECT_NE(b.OnRobotState(MakeState(Standing(), 10, 0)), "");
  EXPECT_EQ(b.OnRobotState(MakeState(Standing(), 10, 2000000)), "");   // 2 ms later: the 500 Hz controller's next
  EXPECT_EQ(b.OnRobotState(MakeState(Standing(), 10, 18000000)), "");  // 18 ms
  EXPECT_NE(b.OnRobotState(MakeState(Standing(), 10, 20000000)), "");  // 20 ms
  EXPECT_NE(b.OnRobotState(MakeState(Standing(), 2, 0)), "");          // back in time: a replay restarted
  EXPECT_EQ(b.stats().drawn, 3u);
  EXPECT_EQ(b.stats().throttled, 2u);
  // Period 0 draws every state.
  fb::RobotSceneBuilder every(fc::RobotModel(), 0.0);
  EXPECT_NE(every.OnRobotState(MakeState(Standing(), 10, 0)), "");
  EXPECT_NE(every.OnRobotState(MakeState(Standing(), 10, 0)), "");
}

TEST(RobotScene, BadOptionsAreRefused) {
  EXPECT_THROW(fb::RobotSceneBuilder(fc::RobotModel(), -0.01), std::invalid_argument);
  EXPECT_THROW(fb::RobotSceneBuilder(fc::RobotModel(), std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  fc::RobotModel m;
  m.thigh_length = 0.0;
  EXPECT_THROW(fb::RobotSceneBuilder{m}, std::invalid_argument);
  m = fc::RobotModel();
  m.foot_com_below_ankle = m.ankle_height;  // a foot box of no thickness
  EXPECT_THROW(fb::RobotSceneBuilder{m}, std::invalid_argument);
}

namespace {

class StatePublisher : public fr::Component {
 public:
  explicit StatePublisher(const fr::ComponentOptions& o) : Component(o) {
    states = create_publisher<footfall::msg::RobotState>(fb::kRobotStateTopic, fr::QosProfile::BestEffort(4));
  }
  std::shared_ptr<fr::Publisher<footfall::msg::RobotState>> states;
};


}  // namespace

TEST(RobotScene, TheBridgeDrawsTheRobotFromRobotState) {
  fr::ContextOptions co;
  co.dds.domain_id = 70;
  fr::Context ctx(co);
  fr::ComponentOptions po;
  po.context = &ctx;
  po.name = "robot";
  StatePublisher pub(po);
  ctx.Start();
  fb::DdsBridgeOptions bo;
  bo.dds.domain_id = 70;
  bo.server.address = "127.0.0.1";
  bo.server.port = 0;
  fb::DdsBridge bridge(bo);

  fb::test::SceneClient client(bridge.port());

  // Good states 100 ms apart (stamps), each followed by one in the wrong frame.
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    int k = 0;
    while (!done) {
      pub.states->Publish(MakeState(Standing(), 1 + k / 10, static_cast<std::uint32_t>((k % 10) * 100000000)));
      pub.states->Publish(MakeState(Standing(), 1 + k / 10, static_cast<std::uint32_t>((k % 10) * 100000000), "world"));
      ++k;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const json schema = json::parse(fb::SceneUpdateJsonSchema());
  json robot;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (robot.is_null() && std::chrono::steady_clock::now() < until) {
    const std::string text = client.NextMessageData();
    // Message Data: opcode 1, subscription id (4), timestamp (8), payload.
    ASSERT_GE(text.size(), 13u);
    const json u = json::parse(text.substr(13));
    EXPECT_EQ(Check(schema, u), "");
    for (const auto& e : u["entities"])
      if (e["id"] == "robot") robot = e;
  }
  // The wrong-frame twin of a drawn state may still be on its way.
  const auto refused_by = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (bridge.robot_states_refused() == 0 && std::chrono::steady_clock::now() < refused_by)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  done = true;
  publisher.join();
  const json& scene_channel = client.scene_channel();
  ASSERT_FALSE(scene_channel.is_null()) << "no /footfall/scene advertised for /robot/state";
  ASSERT_FALSE(robot.is_null()) << "no robot entity";
  EXPECT_EQ(robot["frame_id"], "pelvis");
  ExpectRobotDrawn(robot, Standing());
  EXPECT_GT(bridge.robot_states_refused(), 0u);  // the "world" ones
}
