// How a sample that arrived from another participant is decoded, as every DDS reader of
// this runtime decodes it: the IDL's bounds are checked on the payload first (generated CDR
// code reads any length into a bounded sequence), then the generated type support reads it.
// Generated code throws on some malformed input (a boolean byte other than 0 or 1, a first
// encapsulation byte that is not 0) and catches only running out of data; inside a
// DataReader's take() that exception would escape into Fast DDS's receive thread and end
// the process. Here it is a refusal with its reason, like a sample over its bound; a DDS
// reader counts both in DdsParticipant::samples_over_bound (the newest reason with it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "footfall/runtime/message_traits.hpp"

namespace eprosima::fastdds::dds {
class TopicDataType;
}
namespace eprosima::fastrtps::rtps {
struct SerializedPayload_t;
}

namespace footfall::runtime {

class IdlSchema;

/// The IDL compiled into the runtime (idl/), parsed once per process.
const IdlSchema& BuiltInIdlSchema();

/// Decodes `payload` into `sample` with `type` (the generated type support of DDS type
/// `type_name`). Returns "" when decoded, otherwise why the sample was refused:
/// "steps: 20 elements (IDL bound 8)", or "malformed: ..." for a payload the IDL walk or the
/// generated code could not read. `check_bounds`: the type (or a member) has an IDL bound,
/// so the payload is walked against `schema` first.
std::string DecodeNetworkPayload(eprosima::fastdds::dds::TopicDataType& type, const IdlSchema& schema,
                                 const std::string& type_name, bool check_bounds,
                                 eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* sample);

/// The same for `size` bytes at `data` (encapsulation header included) of one of the
/// runtime's topic types, with the built-in IDL. True when decoded; otherwise `why` says why not.
bool DecodeNetworkBytes(eprosima::fastdds::dds::TopicDataType& type, const std::string& type_name,
                        const std::uint8_t* data, std::size_t size, void* sample, std::string* why);

template <class T>
bool DecodeFromNetwork(const std::uint8_t* data, std::size_t size, T* sample, std::string* why) {
  typename MessageTraits<T>::PubSubType type;
  return DecodeNetworkBytes(type, MessageTraits<T>::kDdsTypeName, data, size, sample, why);
}

}  // namespace footfall::runtime
