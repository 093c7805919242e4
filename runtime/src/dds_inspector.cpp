#include "footfall/runtime/dds_inspector.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>

#include <map>
#include <mutex>
#include <sstream>

namespace footfall::runtime {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// A type that keeps the serialized payload as it arrived, for any type name.
class RawType final : public dds::TopicDataType {
 public:
  explicit RawType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 16 * 1024 * 1024;  // an upper bound; the reader reserves memory as samples come
    m_isGetKeyDefined = false;
  }
  bool serialize(void*, rtps::SerializedPayload_t*) override { return false; }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto* v = static_cast<std::vector<std::uint8_t>*>(data);
    v->assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void*) override {
    return [] { return 0u; };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

std::string GuidText(const rtps::GUID_t& g) {
  std::ostringstream s;
  s << g.guidPrefix;
  return s.str();
}

}  // namespace

struct DdsInspector::Impl : public dds::DomainParticipantListener {
  dds::DomainParticipant* participant = nullptr;
  dds::Subscriber* subscriber = nullptr;
  dds::DataReader* reader = nullptr;
  dds::Topic* topic = nullptr;
  mutable std::mutex mutex;
  std::map<std::string, DiscoveredEndpoint> endpoints;  // by endpoint GUID
  std::function<void(const std::vector<std::uint8_t>&, std::int64_t)> on_sample;
  std::string security;  // DdsSecurity::Describe() of the participant, for errors

  struct ReaderListener : dds::DataReaderListener {
    Impl* impl;
    void on_data_available(dds::DataReader* r) override {
      std::vector<std::uint8_t> data;
      dds::SampleInfo info;
      while (r->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && impl->on_sample)
          impl->on_sample(data, static_cast<std::int64_t>(info.source_timestamp.to_ns()));
      }
    }
  } reader_listener;

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    Record(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), true,
           info.info.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS,
           info.info.m_qos.m_durability.kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS,
           info.status == rtps::WriterDiscoveryInfo::DISCOVERED_WRITER ||
               info.status == rtps::WriterDiscoveryInfo::CHANGED_QOS_WRITER);
  }
  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    Record(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), false,
           info.info.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS,
           info.info.m_qos.m_durability.kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS,
           info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER ||
               info.status == rtps::ReaderDiscoveryInfo::CHANGED_QOS_READER);
  }
  void Record(const rtps::GUID_t& guid, std::string topic, std::string type, bool writer, bool reliable,
              bool transient_local, bool alive) {
    std::ostringstream key;
    key << guid;
    std::lock_guard<std::mutex> lock(mutex);
    if (!alive) {
      endpoints.erase(key.str());
      return;
    }
    endpoints[key.str()] = {std::move(topic), std::move(type), writer, reliable, transient_local, GuidText(guid)};
  }
};

DdsInspector::DdsInspector(const DdsOptions& options) : impl_(new Impl) {
  if (auto err = options.Validate(); !err.empty()) throw std::invalid_argument("dds: " + err);
  dds::DomainParticipantQos pqos = dds::PARTICIPANT_QOS_DEFAULT;
  pqos.name("footfall_inspector");
  for (const auto& [name, value] : options.security.ParticipantProperties())
    pqos.properties().properties().emplace_back(name, value);
  pqos.transport().use_builtin_transports = false;
  if (options.shared_memory)
    pqos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  if (options.udpv4)
    pqos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  if (options.discovery == DdsOptions::Discovery::kServer) {
    auto& disc = pqos.wire_protocol().builtin.discovery_config;
    // A super client sees every endpoint the server knows, not only matched ones.
    disc.discoveryProtocol = rtps::DiscoveryProtocol_t::SUPER_CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(options.server_id, server.guidPrefix);
    rtps::Locator_t loc;
    const auto colon = options.server.rfind(':');
    rtps::IPLocator::setIPv4(loc, options.server.substr(0, colon));
    loc.port = static_cast<uint32_t>(std::stoi(options.server.substr(colon + 1)));
    server.metatrafficUnicastLocatorList.push_back(loc);
    disc.m_DiscoveryServers.push_back(server);
  } else if (options.discovery == DdsOptions::Discovery::kPeers) {
    for (const auto& p : options.peers) {
      rtps::Locator_t loc;
      rtps::IPLocator::setIPv4(loc, p);
      pqos.wire_protocol().builtin.initialPeersList.push_back(loc);
    }
  }
  impl_->reader_listener.impl = impl_.get();
  impl_->participant = dds::DomainParticipantFactory::get_instance()->create_participant(
      options.domain_id, pqos, impl_.get(), dds::StatusMask::none());
  if (!impl_->participant)
    throw std::runtime_error(fmt::format("cannot create a DDS participant on domain {}{}", options.domain_id,
                                         options.security.enabled
                                             ? " with DDS Security, " + options.security.Describe() +
                                                   ": Fast DDS refused the enclave (its log above says why)"
                                             : ""));
  impl_->security = options.security.Describe();
  impl_->subscriber = impl_->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
}

DdsInspector::~DdsInspector() {
  if (impl_->participant) {
    if (impl_->reader) impl_->reader->set_listener(nullptr);
    impl_->participant->set_listener(nullptr);
    impl_->participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
  }
}

std::vector<DiscoveredTopic> DdsInspector::Topics() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::map<std::string, DiscoveredTopic> by_name;
  for (const auto& [guid, e] : impl_->endpoints) {
    auto& t = by_name[e.topic];
    t.dds_name = e.topic;
    t.ros_name = DdsTopicToRos(e.topic);
    if (t.type_name.empty()) t.type_name = e.type_name;
    (e.writer ? t.writers : t.readers)++;
    t.endpoints.push_back(e);
  }
  std::vector<DiscoveredTopic> out;
  for (auto& [n, t] : by_name) out.push_back(std::move(t));
  return out;
}

void DdsInspector::Subscribe(const std::string& ros_topic, const std::string& type_name,
                             std::function<void(const std::vector<std::uint8_t>&, std::int64_t)> on_sample) {
  if (impl_->reader) throw std::logic_error("DdsInspector: one subscription at a time");
  impl_->on_sample = std::move(on_sample);
  dds::TypeSupport ts(new RawType(type_name));
  ts.register_type(impl_->participant);
  impl_->topic = impl_->participant->create_topic(RosTopicToDds(ros_topic), type_name, dds::TOPIC_QOS_DEFAULT);
  if (!impl_->topic) throw std::runtime_error("cannot create topic " + ros_topic);
  // Best effort and volatile match any writer. When every writer seen is reliable and
  // transient-local (a latched topic), ask for the same, so the writers' history (the
  // latched sample, perhaps published long before) reaches this reader too.
  bool latched = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    const std::string dds_name = RosTopicToDds(ros_topic);
    for (const auto& [guid, e] : impl_->endpoints) {
      if (!e.writer || e.topic != dds_name) continue;
      if (!e.transient_local || !e.reliable) {
        latched = false;
        break;
      }
      latched = true;
    }
  }
  dds::DataReaderQos rqos = dds::DATAREADER_QOS_DEFAULT;
  rqos.reliability().kind = latched ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  rqos.durability().kind = latched ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  rqos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  rqos.history().depth = 10;
  rqos.data_sharing().off();
  rqos.endpoint().history_memory_policy = rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  impl_->reader = impl_->subscriber->create_datareader(impl_->topic, rqos, &impl_->reader_listener);
  if (!impl_->reader)
    throw std::runtime_error(impl_->security == "off"
                                 ? "cannot create a reader on " + ros_topic
                                 : fmt::format("cannot create a reader on {}: DDS Security, {}, does not permit "
                                               "subscribing to it",
                                               ros_topic, impl_->security));
}

}  // namespace footfall::runtime
