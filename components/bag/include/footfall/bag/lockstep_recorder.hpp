// Records a lock-step graph into an MCAP file from inside its process (GraphTap): every
// sample of every topic, in the order it was published, none lost. What `footfall scenario
// --record` uses in lock step; `footfall bag play --lockstep` replays such a file.
//
// The file is an ordinary ROS 2 MCAP bag (same channels, types, ros2idl schemas as
// BagRecorder writes) with these differences, all needed for an exact replay:
// - log_time and publish_time are the graph's simulated time at publication, in ns (the
//   SimClock's own integer, so a player can set the clock to exactly the value the
//   components saw); messages are in the file in publication order, several per
//   simulated instant (one control period's worth share its time);
// - one channel per topic and publishing component, its metadata `footfall_publisher`
//   naming the component ("" for the lock-step driver: the robot's physics step and
//   /clock); a topic with several publishers (/diagnostics) has several channels;
// - offered_qos_profiles says reliable, and transient-local for a topic whose sample was
//   latched when the recording began (CameraInfo), since the in-process path does not
//   tell a publisher's QoS.
// Several trials written to one file each start their clock again at 0.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "footfall/bag/graph_tap.hpp"
#include "footfall/bag/mcap_writer.hpp"
#include "footfall/runtime/idl_schema.hpp"

namespace footfall::bag {

/// The channel metadata key naming a lock-step recording's publishing component.
inline constexpr const char* kPublisherMetadataKey = "footfall_publisher";

class LockstepRecorder {
 public:
  /// Creates `path` (throws BagWriteError).
  explicit LockstepRecorder(const std::string& path, McapWriterOptions options = {});
  ~LockstepRecorder();

  /// Taps `context`'s topics (all, or those `want` accepts) into this file until the
  /// returned tap is destroyed (before the graph goes). Call after the graph is built and
  /// before it runs. One file may take several graphs in turn (one per trial).
  std::unique_ptr<GraphTap> Attach(runtime::Context* context, std::function<bool(const std::string&)> want = nullptr);

  /// Writes one sample (what the tap's sink does). When writing fails (a full disk), the
  /// recorder keeps the file readable up to there (McapWriter), takes no more samples and
  /// says why in error(): the run it records goes on.
  void Write(const TappedSample& s);

  /// Finishes the file (summary, footer). Throws BagWriteError.
  void Close();
  /// Why recording stopped early; "" while it has not.
  const std::string& error() const { return error_; }
  std::uint64_t messages() const { return messages_; }
  std::size_t channels() const { return channels_.size(); }  ///< (topic, publisher) pairs
  const std::string& path() const { return writer_.path(); }

 private:
  void WriteOne(const TappedSample& s);

  McapWriter writer_;
  runtime::IdlSchema schema_;
  struct ChannelState {
    std::uint16_t id = 0;
    std::uint32_t sequence = 0;
  };
  std::map<std::string, ChannelState> channels_;
  std::uint64_t messages_ = 0;
  std::string error_;
};

}  // namespace footfall::bag
