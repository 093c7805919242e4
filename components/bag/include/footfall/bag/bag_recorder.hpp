// Records a running graph's topics into an MCAP file, as `ros2 bag record` does: topics
// are discovered over DDS (all of them, or the ones named), each subscribed with a raw
// reader whose QoS matches its publishers, and every sample written as the CDR bytes that
// arrived, on a channel with the topic's ROS 2 name and type and its ros2idl schema.
//
// Samples go from the DDS threads into a queue and from there, on the recorder's own
// thread, into the file; chunks are closed at least every flush_period_s, so a recorder
// killed with SIGKILL loses at most that much. When writing fails (a full disk), the
// recorder stops taking samples, keeps the file readable (see McapWriter) and reports
// failed() with the reason.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "footfall/bag/mcap_writer.hpp"
#include "footfall/bag/raw_dds.hpp"
#include "footfall/runtime/dds_inspector.hpp"
#include "footfall/runtime/idl_schema.hpp"

namespace footfall::bag {

struct BagRecorderOptions {
  runtime::DdsOptions dds;
  std::vector<std::string> topics;     ///< ROS names to record; empty = every topic seen
  std::vector<std::string> exclude;    ///< ROS names never recorded
  McapWriterOptions writer;
  double flush_period_s = 1.0;         ///< a chunk is written at least this often (> 0)
  double discovery_period_s = 0.2;     ///< how often new topics are looked for (> 0)
  std::size_t max_queue_bytes = 256u << 20;  ///< samples waiting for the disk beyond this are dropped, and counted
  int reader_depth = 100;              ///< keep-last depth of each reader
};

struct BagRecorderStatus {
  std::uint64_t messages = 0;          ///< written to the file
  std::uint64_t bytes = 0;             ///< payload bytes written
  std::uint64_t dropped = 0;           ///< lost: queue full or writer failed
  std::vector<std::string> topics;     ///< topics being recorded
  std::vector<std::string> skipped;    ///< "topic: reason" for topics that cannot be recorded
  bool failed = false;                 ///< writing failed; nothing more is recorded
  std::string error;                   ///< why, when failed
};

class BagRecorder {
 public:
  /// Creates `path` and starts discovering and recording. Throws BagWriteError (cannot
  /// create the file), std::invalid_argument (bad options) or std::runtime_error (DDS).
  BagRecorder(const std::string& path, BagRecorderOptions options);
  /// Stop()s, swallowing errors.
  ~BagRecorder();

  /// Stops recording, writes what is queued and finishes the file. Returns the final
  /// status; a failure to finish the file is reported in it (failed, error).
  BagRecorderStatus Stop();
  BagRecorderStatus status() const;
  bool failed() const { return failed_.load(); }

 private:
  struct Pending {
    std::uint16_t channel;
    std::uint64_t log_time, publish_time;
    std::shared_ptr<RawSample> sample;
  };
  struct Recorded {
    std::uint16_t channel = 0;
    std::uint32_t next_sequence = 0;
    std::unique_ptr<runtime::DdsReader> reader;
  };
  void DiscoverLoop();
  void WriteLoop();
  void Subscribe(const runtime::DiscoveredTopic& topic);
  bool Wanted(const std::string& ros_topic) const;
  void SetFailed(const std::string& error);

  BagRecorderOptions options_;
  runtime::IdlSchema schema_;
  std::unique_ptr<McapWriter> writer_;
  std::unique_ptr<runtime::DdsInspector> inspector_;
  std::unique_ptr<runtime::DdsParticipant> participant_;

  mutable std::mutex writer_mutex_;  // the McapWriter: channels from discovery, messages from the writer thread
  mutable std::mutex topics_mutex_;
  std::map<std::string, Recorded> recorded_;  // by ROS topic name
  std::vector<std::string> skipped_;

  mutable std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::vector<Pending> queue_;
  std::size_t queue_bytes_ = 0;
  std::map<std::uint16_t, std::uint32_t> sequence_;  // next sequence per channel (queue_mutex_)

  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::atomic<std::uint64_t> dropped_{0};
  std::string error_;  // writer_mutex_
  bool stopped_ = false;
  BagRecorderStatus final_;
  std::thread discover_thread_, write_thread_;
};

}  // namespace footfall::bag
