#include "footfall/bridge/dds_bridge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

#include "footfall/bag/raw_dds.hpp"
#include "footfall/bridge/tf_message.hpp"
#include "footfall_msgs/types.hpp"
#include "footfall/bag/ros2_conventions.hpp"
#include "footfall/runtime/logger.hpp"
#include "footfall/bag/typed_cdr.hpp"
#ifdef FOOTFALL_BRIDGE_DRAWS_ROBOT
#include "footfall/bridge/robot_scene.hpp"
#endif

namespace footfall::bridge {

namespace bag = footfall::bag;

namespace {

constexpr const char* kWorldType = "footfall::msg::dds_::WorldState_";
constexpr const char* kMapType = "footfall::msg::dds_::TerrainMap_";
constexpr const char* kPlanType = "footfall::msg::dds_::FootstepPlan_";
#ifdef FOOTFALL_BRIDGE_DRAWS_ROBOT
constexpr const char* kRobotStateType = "footfall::msg::dds_::RobotState_";
#endif


StampedTransform FromPose(const footfall::msg::WorldState& w, const std::string& child, const geometry_msgs::msg::Pose& p) {
  StampedTransform t;
  t.sec = w.header().stamp().sec();
  t.nanosec = w.header().stamp().nanosec();
  t.parent = w.header().frame_id().empty() ? "world" : w.header().frame_id();
  t.child = child;
  t.translation = {p.position().x(), p.position().y(), p.position().z()};
  t.rotation = {p.orientation().x(), p.orientation().y(), p.orientation().z(), p.orientation().w()};
  return t;
}

}  // namespace

std::vector<std::uint8_t> WorldTfCdr(const std::uint8_t* data, std::size_t size) {
  footfall::msg::WorldState w;
  if (!bag::FromCdr(data, size, &w)) return {};
  // The maps are placed by the VIO's estimate, in its odometry frame; the simulated VIO
  // starts at the world frame (its drift then separates the two, as on a robot).
  geometry_msgs::msg::Pose identity;
  identity.orientation().w(1.0);
  return TfMessageCdr({FromPose(w, "pelvis", w.pelvis()), FromPose(w, "left_foot", w.left_foot()),
                       FromPose(w, "right_foot", w.right_foot()), FromPose(w, "camera_optical", w.camera()),
                       FromPose(w, "vio_odom", identity)});
}

DdsBridge::DdsBridge(const DdsBridgeOptions& options) : options_(options), schema_(runtime::IdlSchema::BuiltIn()) {
  if (!(options_.discovery_period_s > 0)) throw std::invalid_argument("bridge: discovery period must be > 0 s");
  if (options_.reader_depth < 1) throw std::invalid_argument("bridge: reader depth must be >= 1");
  server_ = std::make_unique<FoxgloveServer>(
      options_.server, [this](const ClientChannel& c, const std::uint8_t* data, std::size_t size) { OnClientMessage(c, data, size); });
  runtime::DdsOptions dds = options_.dds;
  dds.participant_name = "footfall_bridge";
  participant_ = std::make_unique<runtime::DdsParticipant>(dds);
  inspector_ = std::make_unique<runtime::DdsInspector>(options_.dds);
#ifdef FOOTFALL_BRIDGE_DRAWS_ROBOT
  robot_scene_ = std::make_shared<RobotSceneBuilder>();
#endif
  discover_thread_ = std::thread([this] { DiscoverLoop(); });
}

DdsBridge::~DdsBridge() {
  stop_ = true;
  discover_thread_.join();
  // Readers first: no sample may reach the server once it is gone.
  std::lock_guard<std::mutex> lock(mutex_);
  readers_.clear();
  writers_.clear();
}

std::vector<std::string> DdsBridge::topics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> t;
  for (const auto& [name, r] : readers_) t.push_back(name);
  return t;
}

std::vector<std::string> DdsBridge::skipped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return skipped_;
}

std::uint64_t DdsBridge::robot_states_refused() const {
#ifdef FOOTFALL_BRIDGE_DRAWS_ROBOT
  std::lock_guard<std::mutex> lock(scene_mutex_);
  return robot_scene_->stats().refused;
#else
  return 0;
#endif
}

void DdsBridge::DiscoverLoop() {
  while (!stop_) {
    for (const auto& t : inspector_->Topics()) {
      if (t.writers == 0 || t.ros_name.empty() || t.ros_name[0] != '/') continue;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (readers_.count(t.ros_name)) continue;
        if (t.ros_name == "/tf" && tf_channel_ != 0) {
          skipped_.push_back("/tf: a DDS /tf appeared; the bridge serves its own, made from /sim/world");
          continue;
        }
        if (std::any_of(skipped_.begin(), skipped_.end(), [&](const std::string& s) { return s.rfind(t.ros_name + ":", 0) == 0; }))
          continue;
      }
      Bridge(t);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.discovery_period_s));
  }
}

void DdsBridge::Bridge(const runtime::DiscoveredTopic& t) {
  ServerChannel c;
  c.topic = t.ros_name;
  c.schema_name = bag::RosTypeName(t.type_name);
  try {
    c.schema = bag::Ros2IdlSchema(schema_, t.type_name);
  } catch (const std::exception& e) {
    // Foxglove cannot decode CDR without a schema: say why instead of advertising noise.
    std::lock_guard<std::mutex> lock(mutex_);
    skipped_.push_back(fmt::format("{}: type '{}' has no IDL here ({})", t.ros_name, t.type_name, e.what()));
    return;
  }
  // As the recorder does: ask for what every publisher offers, so the reader matches them
  // all and a latched sample published before the bridge started arrives too.
  bool all_reliable = true, all_transient = true;
  for (const auto& e : t.endpoints) {
    if (!e.writer) continue;
    all_reliable = all_reliable && e.reliable;
    all_transient = all_transient && e.transient_local;
  }
  runtime::QosProfile qos;
  qos.reliability = all_reliable ? runtime::Reliability::kReliable : runtime::Reliability::kBestEffort;
  qos.durability = all_reliable && all_transient ? runtime::Durability::kTransientLocal : runtime::Durability::kVolatile;
  qos.depth = options_.reader_depth;
  try {
    const std::uint32_t channel = server_->AddChannel(c);
    // The simulator's truth also becomes /tf (world -> pelvis, feet, camera), for the 3D
    // panel, unless the graph publishes a /tf of its own.
    std::uint32_t tf = 0;
    if (t.type_name == kWorldType) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!readers_.count("/tf")) {
        ServerChannel tc;
        tc.topic = "/tf";
        tc.schema_name = TfMessageSchemaName();
        tc.schema = TfMessageRos2Idl();
        tf = tf_channel_ = server_->AddChannel(tc);
      }
    }
    // Maps, plans and (with the controller's kinematics) the robot are also drawn, on
    // /footfall/scene. Only /robot/state draws the robot: one entity, one source.
    SceneInput scene = t.type_name == kMapType ? SceneInput::kMap : t.type_name == kPlanType ? SceneInput::kPlan : SceneInput::kNone;
#ifdef FOOTFALL_BRIDGE_DRAWS_ROBOT
    if (t.type_name == kRobotStateType && t.ros_name == kRobotStateTopic) scene = SceneInput::kRobot;
#endif
    std::uint32_t scene_channel = 0;
    if (scene != SceneInput::kNone) {
      std::lock_guard<std::mutex> lock(mutex_);
      scene_channel = SceneChannel();
    }
    FoxgloveServer* server = server_.get();
    auto reader = participant_->CreateReader(
        t.ros_name, t.type_name, bag::RawTypeFactory(t.type_name), qos, [] { return std::make_shared<bag::RawSample>(); },
        [this, server, channel, tf, scene, scene_channel](std::shared_ptr<void> sample, const runtime::MessageInfo& info) {
          const auto& raw = *std::static_pointer_cast<bag::RawSample>(sample);
          const auto stamp = static_cast<std::uint64_t>(info.reception_timestamp_ns);
          server->Publish(channel, stamp, raw.data(), raw.size());
          if (scene != SceneInput::kNone) PublishScene(scene_channel, scene, stamp, raw.data(), raw.size());
          if (tf == 0) return;
          const auto cdr = WorldTfCdr(raw.data(), raw.size());
          if (!cdr.empty()) server->Publish(tf, stamp, cdr.data(), cdr.size());
        });
    std::lock_guard<std::mutex> lock(mutex_);
    readers_[t.ros_name] = std::move(reader);
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    skipped_.push_back(fmt::format("{}: {}", t.ros_name, e.what()));
  }
}

std::uint32_t DdsBridge::SceneChannel() {
  if (scene_channel_ != 0) return scene_channel_;
  ServerChannel c;
  c.topic = kSceneTopic;
  c.encoding = "json";
  c.schema_name = kSceneSchemaName;
  c.schema_encoding = "jsonschema";
  c.schema = SceneUpdateJsonSchema();
  scene_channel_ = server_->AddChannel(c);
  return scene_channel_;
}

void DdsBridge::PublishScene(std::uint32_t channel, SceneInput input, std::uint64_t stamp, const std::uint8_t* data,
                             std::size_t size) {
  std::string json;
  {
    std::lock_guard<std::mutex> lock(scene_mutex_);
    if (input == SceneInput::kMap) {
      footfall::msg::TerrainMap m;
      if (!bag::FromCdr(data, size, &m)) return;
      json = scene_.OnMap(m);
    } else if (input == SceneInput::kPlan) {
      footfall::msg::FootstepPlan p;
      if (!bag::FromCdr(data, size, &p)) return;
      json = scene_.OnPlan(p);
    } else {
#ifdef FOOTFALL_BRIDGE_DRAWS_ROBOT
      footfall::msg::RobotState s;
      if (!bag::FromCdr(data, size, &s)) return;
      const std::uint64_t refused = robot_scene_->stats().refused;
      json = robot_scene_->OnRobotState(s);
      const auto& st = robot_scene_->stats();
      if (st.refused != refused && (st.refused == 1 || st.refused % 1000 == 0))
        runtime::GetLogger("bridge")->warn("RobotState not drawn: {} ({} so far)", st.last_refusal, st.refused);
#endif
    }
  }
  if (json.empty()) return;  // refused or throttled
  // Not under mutex_: the destructor holds it while it removes the readers, which waits
  // for this callback.
  server_->Publish(channel, stamp, reinterpret_cast<const std::uint8_t*>(json.data()), json.size());
}

void DdsBridge::OnClientMessage(const ClientChannel& channel, const std::uint8_t* data, std::size_t size) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = writers_.find(channel.topic);
  if (it == writers_.end()) {
    std::string dds_type;
    try {
      dds_type = bag::DdsTypeName(channel.schema_name);
    } catch (const std::invalid_argument& e) {
      runtime::GetLogger("bridge")->warn("client message on {} not published: {}", channel.topic, e.what());
      return;
    }
    it = writers_.emplace(channel.topic, participant_->CreateWriter(channel.topic, dds_type, bag::RawTypeFactory(dds_type),
                                                                    runtime::QosProfile::Reliable(10)))
             .first;
  }
  const bag::RawSample sample(data, data + size);
  it->second->Write(&sample);
}

}  // namespace footfall::bridge
