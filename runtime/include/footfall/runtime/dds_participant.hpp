// The process's one Fast DDS participant and the DataWriters/DataReaders the topics need.
// Fast DDS types stay behind this interface (only a forward declaration leaks), so most
// of the runtime compiles without Fast DDS headers.
//
// Two rules make the two transports one: a reader drops samples whose writer belongs to
// this participant (they were already delivered in-process, by pointer), and a writer
// counts only remote readers, so a topic with no subscriber outside the process costs no
// serialisation at all.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "footfall/runtime/dds_security.hpp"
#include "footfall/runtime/message_info.hpp"
#include "footfall/runtime/qos.hpp"

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace footfall::runtime {

class DdsParticipant;

struct DdsOptions {
  enum class Discovery { kMulticast, kServer, kPeers };
  int domain_id = 0;              ///< 0..232
  bool shared_memory = true;      ///< SHM transport (same host)
  bool udpv4 = true;              ///< UDPv4 transport
  Discovery discovery = Discovery::kMulticast;
  std::string server = "127.0.0.1:11811";  ///< kServer: address:port of `fastdds discovery`
  int server_id = 0;              ///< kServer: the -i of `fastdds discovery`
  std::vector<std::string> peers; ///< kPeers: unicast addresses of the other hosts
  std::string participant_name = "footfall";
  DdsSecurity security;           ///< DDS Security (off by default; dds_security.hpp)

  /// "" when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// ROS 2's mapping: "/planning/footsteps" -> "rt/planning/footsteps".
std::string RosTopicToDds(const std::string& ros_topic);
/// The inverse for "rt/..." names; other names are returned as they are.
std::string DdsTopicToRos(const std::string& dds_topic);

/// A new GUID for an in-process publisher: `participant`'s GUID prefix (or, when it is
/// null, a random prefix drawn once per process) and the next entity id of the process,
/// of vendor-specific kind 0x43 (never a DataWriter's). Thread-safe.
Guid NewLocalPublisherGuid(const DdsParticipant* participant);

class DdsWriter {
 public:
  virtual ~DdsWriter() = default;
  /// Serialises and sends `sample` (a pointer to the topic's C++ type). False on failure.
  virtual bool Write(const void* sample) = 0;
  /// Matched readers in other participants.
  virtual int remote_readers() const = 0;
};

class DdsReader {
 public:
  virtual ~DdsReader() = default;
  virtual int remote_writers() const = 0;
  /// Samples dropped because they came from this participant's own writers.
  virtual std::uint64_t own_samples_dropped() const = 0;
};

/// Creates a fresh sample of the topic's type for the reader to fill.
using SampleFactory = std::function<std::shared_ptr<void>()>;
/// Receives a filled sample and its writer GUID and timestamps (on a Fast DDS listener
/// thread).
using SampleHandler = std::function<void(std::shared_ptr<void>, const MessageInfo&)>;
/// Creates the TopicDataType of a type (Fast DDS takes ownership).
using TypeFactory = std::function<eprosima::fastdds::dds::TopicDataType*()>;

class DdsParticipant {
 public:
  /// Throws std::runtime_error naming the reason when the participant cannot be created.
  explicit DdsParticipant(const DdsOptions& options);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  std::unique_ptr<DdsWriter> CreateWriter(const std::string& ros_topic, const std::string& type_name,
                                          const TypeFactory& type, const QosProfile& qos);
  std::unique_ptr<DdsReader> CreateReader(const std::string& ros_topic, const std::string& type_name,
                                          const TypeFactory& type, const QosProfile& qos,
                                          SampleFactory factory, SampleHandler handler);

  const DdsOptions& options() const { return options_; }
  /// Samples of `type_name` refused on arrival because a member exceeds its IDL bound (the
  /// generated CDR code reads any length into a bounded sequence), with the newest reason.
  std::uint64_t samples_over_bound(const std::string& type_name, std::string* last_reason = nullptr) const;
  /// The participant's GUID prefix as text (for logs and `topic info`).
  std::string guid_prefix() const;
  /// The same prefix as bytes: the first 12 bytes of every GUID of this participant.
  std::array<std::uint8_t, 12> guid_prefix_bytes() const;

  struct Impl;

 private:
  DdsOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall::runtime
