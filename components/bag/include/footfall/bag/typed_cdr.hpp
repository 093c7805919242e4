// A footfall message type picked by its DDS type name at run time, and a message of it to
// and from the CDR bytes DDS would put on the wire (encapsulation header included, the
// generated type support's own serializer). The lock-step recorder and player use them to
// move messages between a graph's in-process topics and a bag without DDS.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "footfall/bag/raw_dds.hpp"
#include "footfall/runtime/message_traits.hpp"

namespace footfall::bag {

/// Calls `f(static_cast<T*>(nullptr))` for the footfall type T whose DDS name is
/// `dds_type` ("footfall::msg::dds_::FootstepPlan_"). False when Footfall has no such type.
template <class F>
bool VisitMessageType(const std::string& dds_type, F&& f) {
#define FOOTFALL_BAG_VISIT_TYPE(pkg, Name)                                                      \
  if (dds_type == runtime::MessageTraits<::pkg::msg::dds_::Name##_>::kDdsTypeName) {            \
    f(static_cast<::pkg::msg::dds_::Name##_*>(nullptr));                                         \
    return true;                                                                                 \
  }
  FOOTFALL_FOR_EACH_MSG_TYPE(FOOTFALL_BAG_VISIT_TYPE)
#undef FOOTFALL_BAG_VISIT_TYPE
  return false;
}

/// `msg` as the bytes a DataWriter sends. False if the type support refuses it.
template <class T>
bool ToCdr(const T& msg, RawSample* out) {
  typename runtime::MessageTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&msg))());
  if (!type.serialize(const_cast<T*>(&msg), &payload)) return false;
  out->assign(payload.data, payload.data + payload.length);
  return true;
}

/// The message in `data` (bytes as ToCdr writes them). False for bytes that do not decode.
template <class T>
bool FromCdr(const std::uint8_t* data, std::size_t size, T* msg) {
  if (size < 4) return false;
  typename runtime::MessageTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  try {
    return type.deserialize(&payload, msg);
  } catch (...) {  // Fast CDR throws NotEnoughMemoryException on a short buffer
    return false;
  }
}

}  // namespace footfall::bag
