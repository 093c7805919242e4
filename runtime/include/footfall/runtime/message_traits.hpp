// What the runtime knows of a topic type: its DDS type name and Fast DDS type support.
// Every IDL type of idl/ is registered here; a user's own IDL type joins with
// FOOTFALL_DECLARE_MESSAGE(pkg, Name) after including its generated PubSubTypes header.
#pragma once

#include "footfall_msgs/types.hpp"

namespace footfall::runtime {

template <class T>
struct MessageTraits;  // no definition: a type without traits cannot be a topic

}  // namespace footfall::runtime

/// Declares pkg::msg::Name (= pkg::msg::dds_::Name_) a topic type.
#define FOOTFALL_DECLARE_MESSAGE(pkg, Name)                                          \
  template <>                                                                        \
  struct footfall::runtime::MessageTraits<::pkg::msg::dds_::Name##_> {               \
    using PubSubType = ::pkg::msg::dds_::Name##_PubSubType;                          \
    static constexpr const char* kDdsTypeName = #pkg "::msg::dds_::" #Name "_";      \
    static constexpr const char* kRosTypeName = #pkg "/msg/" #Name;                  \
  };

FOOTFALL_FOR_EACH_MSG_TYPE(FOOTFALL_DECLARE_MESSAGE)
