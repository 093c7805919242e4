#include "footfall/runtime/network_decode.hpp"

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

#include "footfall/runtime/idl_schema.hpp"

namespace footfall::runtime {

const IdlSchema& BuiltInIdlSchema() {
  static const IdlSchema schema = IdlSchema::BuiltIn();
  return schema;
}

std::string DecodeNetworkPayload(eprosima::fastdds::dds::TopicDataType& type, const IdlSchema& schema,
                                 const std::string& type_name, bool check_bounds,
                                 eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* sample) {
  if (check_bounds) {
    try {
      std::string why = schema.CheckBounds(type_name, payload->data, payload->length);
      if (!why.empty()) return why;
    } catch (const IdlError& e) {
      return std::string("malformed: ") + e.what();
    }
  }
  try {
    if (!type.deserialize(payload, sample)) return "malformed: the payload ends before the sample does";
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    return std::string("malformed: ") + e.what();
  }
  return "";
}

bool DecodeNetworkBytes(eprosima::fastdds::dds::TopicDataType& type, const std::string& type_name,
                        const std::uint8_t* data, std::size_t size, void* sample, std::string* why) {
  const IdlSchema& schema = BuiltInIdlSchema();
  const bool bounded = schema.Has(type_name) && schema.HasBounds(type_name);
  // A copy the payload owns, aligned as Fast DDS's own buffers are.
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  *why = DecodeNetworkPayload(type, schema, type_name, bounded, &payload, sample);
  return why->empty();
}

}  // namespace footfall::runtime
