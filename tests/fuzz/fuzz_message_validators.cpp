// Fuzz target: every check a message meets on arrival from the network, as it meets them.
// The first byte picks a topic; the rest is a serialized payload (encapsulation header
// included), decoded the way a DDS reader of this runtime decodes it (DecodeFromNetwork:
// the IDL bounds first, then the generated type support) and, when it decodes, handed to
// the validator behind that topic:
//   - the components' own checks, in one in-process graph (walking_controller,
//     footstep_planner, terrain_mapper; simulated clock, no DDS), by publishing the message
//     on the topic they subscribe to: plans, robot states, goals and walk commands
//     (controller), maps, requests and VIO poses (planner), camera info, camera poses and
//     depth images (mapper);
//   - the pure validators: GeometryFromMsg (TerrainMap), msg_conversion::FromMsg
//     (PointCloud2 -> PCL), BoxesFromWorld (WorldState).
// Contract: a message is used or refused; nothing may crash, read out of bounds or throw
// out of a callback. The graph persists across inputs (a controller keeps its state), as
// it does on a robot; the corpus replay test feeds the files in a fixed order.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footfall/mapping/terrain_mapper.hpp"
#include "footfall/msg_conversion/point_cloud.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/network_decode.hpp"
#include "footfall_msgs/types.hpp"
#include "fuzz_check.hpp"
#include "map_conversion.hpp"
#include "world_boxes.hpp"

namespace {

namespace fr = footfall::runtime;
using fr::QosProfile;

// The three components that read what other hosts send, composed by hand (the adapter
// tests' harness, without GoogleTest).
class ValidatorGraph {
 public:
  ValidatorGraph() : ctx_(Options()) {
    for (const char* lib : {"footfall_mapping_components", "footfall_planning_components",
                            "footfall_control_components"})
      fr::LoadComponentLibrary(lib, {FOOTFALL_BINARY_DIR "/lib"});
    Add("footfall::control::WalkingControllerComponent", "walking_controller",
        {{"walk_speed", 0.3}, {"start_after_s", 0.0}, {"planner_timeout_s", 0.0}});
    Add("footfall::planning::FootstepPlannerComponent", "footstep_planner", {});
    Add("footfall::mapping::TerrainMapperComponent", "terrain_mapper", {});
    fr::ComponentOptions o;
    o.context = &ctx_;
    o.name = "fuzz_probe";
    probe_ = std::make_unique<fr::Component>(o);
    ctx_.Start();
    for (auto& c : components_) c->OnStart();
  }
  ~ValidatorGraph() {
    for (auto& c : components_) c->OnStop();
    components_.clear();
    pubs_.clear();
    probe_.reset();
  }

  template <class T>
  void Publish(const std::string& topic, QosProfile qos, const T& msg) {
    const std::string key = topic + "|" + fr::MessageTraits<T>::kDdsTypeName;
    auto& slot = pubs_[key];
    if (!slot) slot = probe_->create_publisher<T>(topic, qos);
    std::static_pointer_cast<fr::Publisher<T>>(slot)->Publish(std::make_shared<const T>(msg));
    // A little simulated time per message, so timers and staleness checks run too.
    now_s_ += 0.002;
    ctx_.sim_clock()->Advance(fr::Time::FromSeconds(now_s_));
    ctx_.executor().RunUntilIdle();
  }

 private:
  static fr::ContextOptions Options() {
    fr::ContextOptions o;
    o.enable_dds = false;
    o.executor_threads = 0;  // manual: RunUntilIdle
    o.clock = fr::ClockType::kSimulated;
    o.follow_clock_topic = false;
    return o;
  }
  void Add(const std::string& plugin, const std::string& name, const std::map<std::string, fr::ParameterValue>& params) {
    fr::ComponentOptions o;
    o.context = &ctx_;
    o.name = name;
    for (const auto& [k, v] : params) o.parameters.Set(k, v, "fuzz");
    components_.push_back(fr::ComponentRegistry::Instance().Create(plugin, o));
  }

  fr::Context ctx_;
  std::unique_ptr<fr::Component> probe_;
  std::vector<std::unique_ptr<fr::Component>> components_;
  std::map<std::string, std::shared_ptr<void>> pubs_;
  double now_s_ = 1.0;
};

ValidatorGraph& Graph() {
  static ValidatorGraph* g = new ValidatorGraph();  // never destroyed: libFuzzer exits from anywhere
  return *g;
}

// One topic's message: decoded as a reader of this runtime decodes it, then validated.
template <class T>
void Deliver(const std::uint8_t* data, std::size_t size, const std::string& topic, QosProfile qos) {
  T msg;
  std::string why;
  if (!fr::DecodeFromNetwork(data, size, &msg, &why)) return;  // refused on arrival
  if (!topic.empty()) Graph().Publish(topic, qos, msg);
}

template <class T>
bool Decode(const std::uint8_t* data, std::size_t size, T* msg) {
  std::string why;
  return fr::DecodeFromNetwork(data, size, msg, &why);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  try {
    switch (data[0] % 13) {
      case 0: Deliver<footfall::msg::FootstepPlan>(p, n, "/planning/footsteps", QosProfile::Reliable(4)); break;
      case 1: Deliver<footfall::msg::RobotState>(p, n, "/robot/state", QosProfile::BestEffort(1)); break;
      case 2: Deliver<geometry_msgs::msg::PoseStamped>(p, n, "/goal_pose", QosProfile::Latched()); break;
      case 3: Deliver<footfall::msg::WalkCommand>(p, n, "/controller/walk", QosProfile::Reliable(1)); break;
      case 4: {
        footfall::msg::TerrainMap m;
        if (!Decode(p, n, &m)) break;
        footfall::terrain::SteppableGeometry g;
        footfall::mapping::GeometryFromMsg(m, &g);
        Graph().Publish("/terrain/map", QosProfile::Reliable(1), m);
        break;
      }
      case 5: Deliver<footfall::msg::FootstepRequest>(p, n, "/planning/request", QosProfile::Reliable(4)); break;
      case 6: Deliver<geometry_msgs::msg::PoseStamped>(p, n, "/vio/pose", QosProfile::BestEffort(10)); break;
      case 7: Deliver<geometry_msgs::msg::PoseStamped>(p, n, "/vio/camera_pose", QosProfile::BestEffort(10)); break;
      case 8: Deliver<sensor_msgs::msg::CameraInfo>(p, n, "/camera/depth/camera_info", QosProfile::Latched()); break;
      case 9: Deliver<sensor_msgs::msg::Image>(p, n, "/camera/depth/image_raw", QosProfile::BestEffort(2)); break;
      case 10: {
        sensor_msgs::msg::PointCloud2 m;
        if (!Decode(p, n, &m)) break;
        pcl::PointCloud<pcl::PointXYZ> cloud;
        footfall::msg_conversion::FromMsg(m, &cloud);
        break;
      }
      case 11: {
        footfall::msg::WorldState m;
        if (!Decode(p, n, &m)) break;
        std::vector<footfall::sim::Box> boxes;
        footfall::sim::BoxesFromWorld(m, &boxes);
        break;
      }
      case 12: {
        footfall::msg::TerrainMap m;
        if (!Decode(p, n, &m)) break;
        footfall::terrain::SteppableGeometry g;
        footfall::mapping::GeometryFromMsg(m, &g);
        break;
      }
    }
  } catch (...) {
    footfall::fuzz::UnexpectedException("message validators, topic choice " + std::to_string(data[0] % 13),
                                        std::string(p, p + n));
  }
  return 0;
}
