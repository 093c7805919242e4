// Plays an MCAP bag back onto DDS, as `ros2 bag play` does: one raw writer per channel
// (its QoS what the recorded publishers offered), each message republished as the bytes
// recorded, at the recorded pace scaled by `rate` or as fast as possible (rate 0).
// A file cut short (a killed recorder) plays up to its last complete chunk.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "footfall/runtime/dds_participant.hpp"

namespace footfall::bag {

struct BagPlayerOptions {
  runtime::DdsOptions dds;
  double rate = 1.0;                   ///< 1 = recorded pace, 2 = twice as fast, 0 = no waiting
  std::vector<std::string> topics;     ///< ROS names to play; empty = all
  /// Before the first message, wait until every writer has a reader, at most this long
  /// (discovery takes a moment; messages sent before it would be lost).
  double wait_for_readers_s = 2.0;
  int readers_per_topic = 1;           ///< how many readers each writer waits for
  /// After the last message, keep the writers this long, so reliable samples still in
  /// flight are delivered (and acknowledged) before the participant goes.
  double linger_s = 0.5;
  int writer_depth = 1000;             ///< keep-last depth: large, so rate 0 does not overwrite unsent samples
};

struct BagPlayResult {
  std::uint64_t published = 0;
  std::uint64_t failed_writes = 0;
  std::vector<std::string> topics;     ///< topics played
  std::vector<std::string> warnings;   ///< a cut file, channels that cannot be played
  double wall_s = 0;
  double bag_s = 0;                    ///< span of the played log times
};

/// Plays `path`. `stop`, when set, ends playback early. `on_progress` (optional) gets
/// each message's topic after it is written. Throws McapError for a corrupt file,
/// std::invalid_argument for bad options or a topic the bag does not have.
BagPlayResult PlayBag(const std::string& path, const BagPlayerOptions& options,
                      const std::atomic<bool>* stop = nullptr,
                      const std::function<void(const std::string&)>& on_progress = nullptr);

}  // namespace footfall::bag
