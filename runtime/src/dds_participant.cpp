#include "footfall/runtime/dds_participant.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <stdexcept>

#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/idl_schema.hpp"

#include "footfall/runtime/logger.hpp"
#include "footfall/runtime/network_decode.hpp"

namespace footfall::runtime {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string DdsOptions::Validate() const {
  if (domain_id < 0 || domain_id > 232)
    return fmt::format("domain_id must be in [0, 232], got {}", domain_id);
  if (!shared_memory && !udpv4) return "transports: at least one of shm, udpv4 is needed";
  if (discovery == Discovery::kServer) {
    const auto colon = server.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == server.size())
      return fmt::format("discovery server must be address:port, got '{}'", server);
    if (server_id < 0 || server_id > 255)
      return fmt::format("discovery server_id must be in [0, 255], got {}", server_id);
  }
  if (discovery == Discovery::kPeers && peers.empty())
    return "discovery mode peers needs at least one address in peers";
  return security.Validate();
}

std::string GuidToString(const Guid& guid) {
  std::string s;
  s.reserve(48);
  for (std::size_t i = 0; i < guid.size(); ++i) {
    if (i > 0) s += i == 12 ? '|' : '.';
    s += fmt::format("{:02x}", guid[i]);
  }
  return s;
}

Guid NewLocalPublisherGuid(const DdsParticipant* participant) {
  // Without DDS the prefix only has to tell this process from others: random, once.
  static const std::array<std::uint8_t, 12> kRandomPrefix = [] {
    std::random_device rd;
    std::array<std::uint8_t, 12> p{};
    for (auto& b : p) b = static_cast<std::uint8_t>(rd());
    return p;
  }();
  static std::atomic<std::uint32_t> next_entity{0};
  const std::uint32_t key = next_entity.fetch_add(1, std::memory_order_relaxed) + 1;
  Guid g{};
  const auto prefix = participant ? participant->guid_prefix_bytes() : kRandomPrefix;
  std::copy(prefix.begin(), prefix.end(), g.begin());
  g[12] = static_cast<std::uint8_t>(key >> 16);
  g[13] = static_cast<std::uint8_t>(key >> 8);
  g[14] = static_cast<std::uint8_t>(key);
  g[15] = 0x43;  // RTPS entity kind: vendor-specific (01xxxxxx), writer without key
  return g;
}

std::string RosTopicToDds(const std::string& ros_topic) {
  if (ros_topic.empty() || ros_topic[0] != '/') return "rt/" + ros_topic;
  return "rt" + ros_topic;
}

std::string DdsTopicToRos(const std::string& dds_topic) {
  if (dds_topic.rfind("rt/", 0) == 0) return dds_topic.substr(2);
  return dds_topic;
}

namespace {

void ApplyQos(const QosProfile& q, dds::ReliabilityQosPolicy& rel, dds::DurabilityQosPolicy& dur,
              dds::HistoryQosPolicy& hist, dds::DeadlineQosPolicy& deadline,
              dds::LivelinessQosPolicy& live) {
  rel.kind = q.reliability == Reliability::kReliable ? dds::RELIABLE_RELIABILITY_QOS
                                                     : dds::BEST_EFFORT_RELIABILITY_QOS;
  dur.kind = q.durability == Durability::kTransientLocal ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                          : dds::VOLATILE_DURABILITY_QOS;
  hist.kind = dds::KEEP_LAST_HISTORY_QOS;
  hist.depth = q.depth;
  if (q.deadline_s > 0) deadline.period = eprosima::fastrtps::Duration_t(q.deadline_s);
  if (q.liveliness_lease_s > 0) {
    live.kind = dds::AUTOMATIC_LIVELINESS_QOS;
    live.lease_duration = eprosima::fastrtps::Duration_t(q.liveliness_lease_s);
    live.announcement_period = eprosima::fastrtps::Duration_t(q.liveliness_lease_s / 3.0);
  }
}

// With security on, Access-Permissions refusing the topic is the likely reason an
// endpoint cannot be made (Fast DDS only logs it).
std::string NotPermitted(const DdsSecurity& security, const char* what) {
  if (!security.enabled) return "";
  return fmt::format(": DDS Security, {}: is {} to it permitted? (permissions.xml beside the enclave's "
                     "permissions.p7s lists the allowed topics)", security.Describe(), what);
}

rtps::Locator_t ParseLocator(const std::string& address, int default_port) {
  rtps::Locator_t loc;
  std::string host = address;
  int port = default_port;
  const auto colon = address.rfind(':');
  if (colon != std::string::npos) {
    host = address.substr(0, colon);
    port = std::stoi(address.substr(colon + 1));
  }
  rtps::IPLocator::setIPv4(loc, host);
  loc.port = static_cast<uint32_t>(port);
  return loc;
}

}  // namespace

namespace {

// Samples of one type refused on arrival: over an IDL bound, or malformed.
struct BoundRefusals {
  std::atomic<std::uint64_t> count{0};
  std::mutex mutex;
  std::string last_reason;
};

// The generated type support, reading as DecodeNetworkPayload does (network_decode.hpp):
// the IDL's bounds checked on the serialized payload before it is read (generated code
// fills a sequence<T, 8> with whatever length the sender wrote), and what the generated
// code throws on malformed input turned into a refusal, where it would otherwise escape
// into Fast DDS's receive thread. A refused sample never reaches a subscription: it is
// counted and logged.
class CheckedType final : public dds::TopicDataType {
 public:
  CheckedType(dds::TopicDataType* inner, const IdlSchema& schema, std::string idl_name, bool bounded,
              std::shared_ptr<BoundRefusals> refusals)
      : inner_(inner), schema_(schema), idl_name_(std::move(idl_name)), bounded_(bounded), refusals_(std::move(refusals)) {
    setName(inner_->getName());
    m_typeSize = inner_->m_typeSize;
    m_isGetKeyDefined = inner_->m_isGetKeyDefined;
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override { return inner_->serialize(data, payload); }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    const std::string why = DecodeNetworkPayload(*inner_, schema_, idl_name_, bounded_, payload, data);
    if (why.empty()) return true;
    const std::uint64_t n = refusals_->count.fetch_add(1, std::memory_order_acq_rel) + 1;
    {
      std::lock_guard<std::mutex> lock(refusals_->mutex);
      refusals_->last_reason = why;
    }
    if (n == 1 || n % 100 == 0)
      GetLogger("dds")->warn("{} sample refused on arrival: {} ({} so far)", getName(), why, n);
    return false;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override { return inner_->getSerializedSizeProvider(data); }
  void* createData() override { return inner_->createData(); }
  void deleteData(void* data) override { inner_->deleteData(data); }
  bool getKey(void* data, rtps::InstanceHandle_t* ihandle, bool force_md5) override {
    return inner_->getKey(data, ihandle, force_md5);
  }

 private:
  std::unique_ptr<dds::TopicDataType> inner_;
  const IdlSchema& schema_;
  std::string idl_name_;
  bool bounded_;
  std::shared_ptr<BoundRefusals> refusals_;
};

}  // namespace

struct DdsParticipant::Impl {
  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  rtps::GuidPrefix_t prefix;
  std::mutex mutex;
  std::map<std::string, dds::Topic*> topics;  // by DDS topic name
  std::map<std::string, dds::TypeSupport> types;
  std::map<std::string, std::shared_ptr<BoundRefusals>> bound_refusals;  // by type name

  dds::Topic* GetTopic(const std::string& dds_topic, const std::string& type_name,
                       const TypeFactory& factory) {
    std::lock_guard<std::mutex> lock(mutex);
    auto t = types.find(type_name);
    if (t == types.end()) {
      dds::TopicDataType* generated = factory();
      const IdlSchema& schema = BuiltInIdlSchema();
      // Every type is read through CheckedType: any sample can be malformed, only types
      // with a bound need the walk over the payload first.
      const bool bounded = schema.Has(type_name) && schema.HasBounds(type_name);
      auto& r = bound_refusals[type_name];
      if (!r) r = std::make_shared<BoundRefusals>();
      dds::TopicDataType* checked = new CheckedType(generated, schema, type_name, bounded, r);
      dds::TypeSupport ts(checked);
      if (ts.get_type_name() != type_name)
        throw std::logic_error(fmt::format("type support names '{}', expected '{}'",
                                           ts.get_type_name(), type_name));
      if (ts.register_type(participant) != ReturnCode_t::RETCODE_OK)
        throw std::runtime_error("cannot register DDS type " + type_name);
      types.emplace(type_name, ts);
    }
    auto it = topics.find(dds_topic);
    if (it != topics.end()) {
      if (it->second->get_type_name() != type_name)
        throw std::invalid_argument(fmt::format("DDS topic '{}' has type '{}', not '{}'", dds_topic,
                                                it->second->get_type_name(), type_name));
      return it->second;
    }
    dds::Topic* topic = participant->create_topic(dds_topic, type_name, dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw std::runtime_error("cannot create DDS topic " + dds_topic);
    topics.emplace(dds_topic, topic);
    return topic;
  }
};

namespace {

class WriterImpl final : public DdsWriter, public dds::DataWriterListener {
 public:
  WriterImpl(DdsParticipant::Impl* p, const rtps::GuidPrefix_t& own) : p_(p), own_(own) {}
  ~WriterImpl() override {
    if (writer_) p_->publisher->delete_datawriter(writer_);
  }
  bool Write(const void* sample) override {
    return writer_->write(const_cast<void*>(sample));
  }
  int remote_readers() const override { return remote_.load(std::memory_order_acquire); }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    const rtps::GUID_t guid = rtps::iHandle2GUID(s.last_subscription_handle);
    if (guid.guidPrefix == own_) return;  // our own reader: served in-process
    remote_.fetch_add(s.current_count_change, std::memory_order_acq_rel);
  }
  dds::DataWriter* writer_ = nullptr;

 private:
  DdsParticipant::Impl* p_;
  rtps::GuidPrefix_t own_;
  std::atomic<int> remote_{0};
};

class ReaderImpl final : public DdsReader, public dds::DataReaderListener {
 public:
  ReaderImpl(DdsParticipant::Impl* p, const rtps::GuidPrefix_t& own, SampleFactory f, SampleHandler h)
      : p_(p), own_(own), factory_(std::move(f)), handler_(std::move(h)) {}
  ~ReaderImpl() override {
    if (reader_) {
      reader_->set_listener(nullptr);
      p_->subscriber->delete_datareader(reader_);
    }
  }
  int remote_writers() const override { return remote_.load(); }
  std::uint64_t own_samples_dropped() const override { return own_dropped_.load(); }

  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    const rtps::GUID_t guid = rtps::iHandle2GUID(s.last_publication_handle);
    if (guid.guidPrefix == own_) return;
    remote_.fetch_add(s.current_count_change);
  }
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    for (;;) {
      std::shared_ptr<void> sample = factory_();
      if (reader->take_next_sample(sample.get(), &info) != ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;
      if (info.sample_identity.writer_guid().guidPrefix == own_) {
        own_dropped_.fetch_add(1);  // already delivered in-process by pointer
        continue;
      }
      MessageInfo mi;
      const rtps::GUID_t& writer = info.sample_identity.writer_guid();
      std::copy(std::begin(writer.guidPrefix.value), std::end(writer.guidPrefix.value), mi.publisher_guid.begin());
      std::copy(std::begin(writer.entityId.value), std::end(writer.entityId.value), mi.publisher_guid.begin() + 12);
      mi.from_dds = true;
      mi.source_timestamp_ns = static_cast<std::int64_t>(info.source_timestamp.to_ns());
      mi.reception_timestamp_ns = SystemTimeNow().ns;
      handler_(std::move(sample), mi);
    }
  }
  dds::DataReader* reader_ = nullptr;

 private:
  DdsParticipant::Impl* p_;
  rtps::GuidPrefix_t own_;
  SampleFactory factory_;
  SampleHandler handler_;
  std::atomic<int> remote_{0};
  std::atomic<std::uint64_t> own_dropped_{0};
};

}  // namespace

DdsParticipant::DdsParticipant(const DdsOptions& options) : options_(options), impl_(new Impl) {
  if (auto err = options.Validate(); !err.empty()) throw std::invalid_argument("dds: " + err);
  dds::DomainParticipantQos pqos = dds::PARTICIPANT_QOS_DEFAULT;
  pqos.name(options.participant_name);
  for (const auto& [name, value] : options.security.ParticipantProperties())
    pqos.properties().properties().emplace_back(name, value);
  pqos.transport().use_builtin_transports = false;
  if (options.shared_memory)
    pqos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  if (options.udpv4)
    pqos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  auto& disc = pqos.wire_protocol().builtin.discovery_config;
  if (options.discovery == DdsOptions::Discovery::kServer) {
    disc.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(options.server_id, server.guidPrefix);
    server.metatrafficUnicastLocatorList.push_back(ParseLocator(options.server, 11811));
    disc.m_DiscoveryServers.push_back(server);
  } else if (options.discovery == DdsOptions::Discovery::kPeers) {
    for (const auto& peer : options.peers)
      pqos.wire_protocol().builtin.initialPeersList.push_back(ParseLocator(peer, 7400));
  }
  impl_->participant =
      dds::DomainParticipantFactory::get_instance()->create_participant(options.domain_id, pqos);
  if (impl_->participant == nullptr)
    throw std::runtime_error(fmt::format(
        "cannot create a DDS participant on domain {}{}", options.domain_id,
        options.security.enabled ? fmt::format(" with DDS Security, {}: Fast DDS refused the enclave's certificate, "
                                               "key, governance or permissions (its log above says which)",
                                               options.security.Describe())
                                 : ""));
  impl_->prefix = impl_->participant->guid().guidPrefix;
  impl_->publisher = impl_->participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!impl_->publisher || !impl_->subscriber)
    throw std::runtime_error("cannot create DDS publisher/subscriber");
}

DdsParticipant::~DdsParticipant() {
  if (impl_->participant) {
    impl_->participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
  }
}

std::uint64_t DdsParticipant::samples_over_bound(const std::string& type_name, std::string* last_reason) const {
  std::shared_ptr<BoundRefusals> r;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->bound_refusals.find(type_name);
    if (it == impl_->bound_refusals.end()) return 0;
    r = it->second;
  }
  if (last_reason) {
    std::lock_guard<std::mutex> lock(r->mutex);
    *last_reason = r->last_reason;
  }
  return r->count.load(std::memory_order_acquire);
}

std::string DdsParticipant::guid_prefix() const {
  std::ostringstream s;
  s << impl_->prefix;
  return s.str();
}

std::array<std::uint8_t, 12> DdsParticipant::guid_prefix_bytes() const {
  std::array<std::uint8_t, 12> out{};
  std::copy(std::begin(impl_->prefix.value), std::end(impl_->prefix.value), out.begin());
  return out;
}

std::unique_ptr<DdsWriter> DdsParticipant::CreateWriter(const std::string& ros_topic,
                                                        const std::string& type_name,
                                                        const TypeFactory& type,
                                                        const QosProfile& qos) {
  dds::Topic* topic = impl_->GetTopic(RosTopicToDds(ros_topic), type_name, type);
  dds::DataWriterQos wqos = dds::DATAWRITER_QOS_DEFAULT;
  ApplyQos(qos, wqos.reliability(), wqos.durability(), wqos.history(), wqos.deadline(),
           wqos.liveliness());
  // Data sharing turns itself on for bounded types and was slower here; the in-process
  // path is ours, so DDS only ever carries samples to other processes.
  wqos.data_sharing().off();
  auto w = std::make_unique<WriterImpl>(impl_.get(), impl_->prefix);
  w->writer_ = impl_->publisher->create_datawriter(topic, wqos, w.get(), dds::StatusMask::publication_matched());
  if (w->writer_ == nullptr)
    throw std::runtime_error(fmt::format("cannot create DDS writer on '{}' ({}) with QoS {}{}", ros_topic,
                                         type_name, qos.ToString(), NotPermitted(options_.security, "publishing")));
  return w;
}

std::unique_ptr<DdsReader> DdsParticipant::CreateReader(const std::string& ros_topic,
                                                        const std::string& type_name,
                                                        const TypeFactory& type,
                                                        const QosProfile& qos,
                                                        SampleFactory factory,
                                                        SampleHandler handler) {
  dds::Topic* topic = impl_->GetTopic(RosTopicToDds(ros_topic), type_name, type);
  dds::DataReaderQos rqos = dds::DATAREADER_QOS_DEFAULT;
  ApplyQos(qos, rqos.reliability(), rqos.durability(), rqos.history(), rqos.deadline(),
           rqos.liveliness());
  rqos.data_sharing().off();
  auto r = std::make_unique<ReaderImpl>(impl_.get(), impl_->prefix, std::move(factory), std::move(handler));
  r->reader_ = impl_->subscriber->create_datareader(
      topic, rqos, r.get(), dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
  if (r->reader_ == nullptr)
    throw std::runtime_error(fmt::format("cannot create DDS reader on '{}' ({}) with QoS {}{}", ros_topic,
                                         type_name, qos.ToString(), NotPermitted(options_.security, "subscribing")));
  return r;
}

}  // namespace footfall::runtime
