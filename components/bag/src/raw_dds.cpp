#include "footfall/bag/raw_dds.hpp"

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstring>
#include <map>
#include <memory>

#include "footfall_msgs/types.hpp"

namespace footfall::bag {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// The generated types' maximum serialized sizes, by DDS type name: a raw endpoint sizes
// its payload pool like the graph's own endpoints of the same type.
std::uint32_t KnownTypeSize(const std::string& dds_type) {
  static const std::map<std::string, std::uint32_t> sizes = [] {
    std::map<std::string, std::uint32_t> m;
#define FOOTFALL_BAG_TYPE_SIZE(pkg, Name)                \
  {                                                       \
    pkg::msg::dds_::Name##_PubSubType t;                  \
    m[t.getName()] = t.m_typeSize;                        \
  }
    FOOTFALL_FOR_EACH_MSG_TYPE(FOOTFALL_BAG_TYPE_SIZE)
#undef FOOTFALL_BAG_TYPE_SIZE
    return m;
  }();
  auto it = sizes.find(dds_type);
  return it == sizes.end() ? 64 * 1024 : it->second;
}

class RawType final : public dds::TopicDataType {
 public:
  explicit RawType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = KnownTypeSize(name);
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto* v = static_cast<const RawSample*>(data);
    if (v->size() < 4 || payload->max_size < v->size()) return false;
    std::memcpy(payload->data, v->data(), v->size());
    payload->length = static_cast<std::uint32_t>(v->size());
    // The encapsulation kind is the header's second byte (0 = CDR_BE, 1 = CDR_LE).
    payload->encapsulation = (*v)[1] == 0 ? CDR_BE : CDR_LE;
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto* v = static_cast<RawSample*>(data);
    v->assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n = static_cast<std::uint32_t>(static_cast<const RawSample*>(data)->size());
    return [n] { return n; };
  }
  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace

runtime::TypeFactory RawTypeFactory(const std::string& dds_type) {
  return [dds_type]() -> dds::TopicDataType* { return new RawType(dds_type); };
}

}  // namespace footfall::bag
