#include "footfall/bag/lockstep_recorder.hpp"

#include <fmt/format.h>

#include "footfall/bag/ros2_conventions.hpp"

namespace footfall::bag {

LockstepRecorder::LockstepRecorder(const std::string& path, McapWriterOptions options)
    : writer_(path, options), schema_(runtime::IdlSchema::BuiltIn()) {}

LockstepRecorder::~LockstepRecorder() = default;

std::unique_ptr<GraphTap> LockstepRecorder::Attach(runtime::Context* context, std::function<bool(const std::string&)> want) {
  return std::make_unique<GraphTap>(context, "bag_lockstep_recorder", [this](const TappedSample& s) { Write(s); },
                                    std::move(want));
}

void LockstepRecorder::Write(const TappedSample& s) {
  if (!error_.empty()) return;
  try {
    WriteOne(s);
  } catch (const BagWriteError& e) {
    error_ = e.what();
  }
}

void LockstepRecorder::WriteOne(const TappedSample& s) {
  // One channel per topic and publishing component (MCAP allows several per topic;
  // readers merge them), so a player knows each sample's publisher (/diagnostics has many).
  const std::string key = s.topic + '\n' + s.publisher;
  auto it = channels_.find(key);
  if (it == channels_.end()) {
    // Footfall's own types always have their IDL here (the tap only sees those).
    const std::uint16_t schema = writer_.AddSchema(RosTypeName(s.dds_type), "ros2idl", Ros2IdlSchema(schema_, s.dds_type));
    OfferedQos qos;
    qos.reliable = true;
    qos.transient_local = s.latched;
    qos.depth = s.latched ? 1 : 10;
    ChannelState c;
    c.id = writer_.AddChannel(schema, s.topic, "cdr",
                              {{"offered_qos_profiles", OfferedQosYaml({qos})}, {kPublisherMetadataKey, s.publisher}});
    it = channels_.emplace(key, c).first;
  }
  // Simulated time is never negative; a clock before its first advance reads 0.
  const std::uint64_t t = s.time.ns > 0 ? static_cast<std::uint64_t>(s.time.ns) : 0;
  writer_.Write(it->second.id, it->second.sequence++, t, t, s.cdr.data(), s.cdr.size());
  ++messages_;
}

void LockstepRecorder::Close() { writer_.Close(); }

}  // namespace footfall::bag
