// `footfall bridge`: every DDS topic of a domain, live, to Foxglove. Topics are discovered
// as they appear (as `footfall bag record` finds them), each advertised as a channel with
// its ROS 2 name and type and the ros2idl schema generated from idl/ (the bag writer's
// schema code), and every sample forwarded as the CDR bytes that arrived. Clients may
// publish only on the topics the options allow; their CDR bytes go out as they came.
// When the graph has /sim/world (the simulator's truth) and no /tf, the bridge serves a
// /tf made from it (tf2_msgs/msg/TFMessage: world -> pelvis, left_foot, right_foot,
// camera_optical, and world -> vio_odom), so Foxglove's 3D panel can follow the robot.
// When the graph has /terrain/map, /planning/footsteps or /robot/state, the bridge also
// serves /footfall/scene: foxglove.SceneUpdate JSON with the planar regions' outlines, the
// plan's and revision's soles (scene_update.hpp) and the robot's links (robot_scene.hpp;
// in a build with footfall_control).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "footfall/bridge/foxglove_server.hpp"
#include "footfall/bridge/scene_update.hpp"
#include "footfall/runtime/dds_inspector.hpp"
#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/idl_schema.hpp"

namespace footfall::bridge {

class RobotSceneBuilder;

struct DdsBridgeOptions {
  runtime::DdsOptions dds;
  FoxgloveServerOptions server;
  double discovery_period_s = 0.2;  ///< how often new topics are looked for, s (> 0)
  int reader_depth = 10;            ///< keep-last depth of each reader (>= 1)
};

/// The TFMessage (tf_message.hpp) for one serialized WorldState: world -> pelvis,
/// left_foot, right_foot, camera_optical, and vio_odom (the identity: the simulated VIO's
/// odometry starts at the world frame), at its stamp. Empty if the bytes do not decode.
std::vector<std::uint8_t> WorldTfCdr(const std::uint8_t* data, std::size_t size);

class DdsBridge {
 public:
  /// Listens and starts discovering. @throws std::invalid_argument (options),
  /// std::runtime_error (cannot listen; DDS).
  explicit DdsBridge(const DdsBridgeOptions& options);
  ~DdsBridge();

  std::uint16_t port() const { return server_->port(); }
  FoxgloveServerStats stats() const { return server_->stats(); }
  /// Topics advertised so far, and "topic: reason" for those that could not be.
  std::vector<std::string> topics() const;
  std::vector<std::string> skipped() const;
  /// RobotStates on /robot/state not drawn because they were invalid (robot_scene.hpp).
  std::uint64_t robot_states_refused() const;

 private:
  void DiscoverLoop();
  void Bridge(const runtime::DiscoveredTopic& t);
  void OnClientMessage(const ClientChannel& channel, const std::uint8_t* data, std::size_t size);
  /// The /footfall/scene channel, advertised on first use. Under mutex_.
  std::uint32_t SceneChannel();
  enum class SceneInput { kNone, kMap, kPlan, kRobot };
  /// A map's, plan's or robot state's SceneUpdate to the scene channel (DDS listener threads).
  void PublishScene(std::uint32_t channel, SceneInput input, std::uint64_t stamp, const std::uint8_t* data, std::size_t size);

  DdsBridgeOptions options_;
  runtime::IdlSchema schema_;
  std::unique_ptr<FoxgloveServer> server_;
  std::unique_ptr<runtime::DdsParticipant> participant_;
  std::unique_ptr<runtime::DdsInspector> inspector_;

  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<runtime::DdsReader>> readers_;  // by ROS topic
  std::vector<std::string> skipped_;
  std::map<std::string, std::unique_ptr<runtime::DdsWriter>> writers_;  // client publishing, by topic
  std::uint32_t tf_channel_ = 0;  // the /tf made from /sim/world; 0 until it exists
  std::uint32_t scene_channel_ = 0;  // /footfall/scene; 0 until a map or plan topic exists
  mutable std::mutex scene_mutex_;   // the builders (maps, plans, states arrive on DDS threads)
  SceneBuilder scene_;
  // Under scene_mutex_ too; null in a build without footfall_control. A shared_ptr because
  // it deletes a type this header leaves incomplete.
  std::shared_ptr<RobotSceneBuilder> robot_scene_;

  std::atomic<bool> stop_{false};
  std::thread discover_thread_;
};

}  // namespace footfall::bridge
