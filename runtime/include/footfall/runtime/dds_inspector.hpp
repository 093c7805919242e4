// Looks at a DDS domain from outside, as `ros2 topic` does: discovers topics with their
// types and endpoints, and subscribes to any topic as raw serialized samples. Used by
// `footfall topic list|echo|hz|info`; works with any DDS vendor's participants.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "footfall/runtime/dds_participant.hpp"

namespace footfall::runtime {

struct DiscoveredEndpoint {
  std::string topic;      ///< DDS name ("rt/planning/footsteps")
  std::string type_name;  ///< DDS type name
  bool writer = false;    ///< publisher (true) or subscriber
  bool reliable = false;
  bool transient_local = false;
  std::string participant_guid;
};

struct DiscoveredTopic {
  std::string dds_name;
  std::string ros_name;  ///< "/planning/footsteps" for "rt/..." names
  std::string type_name;
  int writers = 0;
  int readers = 0;
  std::vector<DiscoveredEndpoint> endpoints;
};

class DdsInspector {
 public:
  explicit DdsInspector(const DdsOptions& options);
  ~DdsInspector();

  /// Topics seen so far (call after waiting a little for discovery).
  std::vector<DiscoveredTopic> Topics() const;

  /// Subscribes to `ros_topic` with type `type_name` (best effort, volatile, so it matches
  /// any writer; reliable and transient-local when every writer seen so far is, so a
  /// latched sample published earlier arrives too); `on_sample` gets each serialized payload (encapsulation header included)
  /// and its source timestamp in ns. One subscription at a time.
  void Subscribe(const std::string& ros_topic, const std::string& type_name,
                 std::function<void(const std::vector<std::uint8_t>&, std::int64_t)> on_sample);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall::runtime
