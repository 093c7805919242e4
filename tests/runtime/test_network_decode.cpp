// Samples from another participant that the generated CDR code cannot read: the generated
// type support throws on them (it catches only running out of data), and inside a
// DataReader's take() that exception would leave Fast DDS's receive thread and end the
// process (found while writing the fuzz target fuzz_message_validators). The runtime reads
// every type through DecodeNetworkPayload, which refuses them with the reason instead.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastcdr/exceptions/BadParamException.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "fixtures/in_process.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/idl_schema.hpp"
#include "footfall/runtime/network_decode.hpp"

namespace fr = footfall::runtime;
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using footfall::msg::FootstepPlan;
using footfall::msg::RobotState;
using footfall::test::Named;

namespace {

template <class T>
std::vector<std::uint8_t> Serialize(T msg) {
  typename fr::MessageTraits<T>::PubSubType type;
  rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  EXPECT_TRUE(type.serialize(&msg, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

// A plan whose `unsolicited` boolean is the byte 2: the one byte in which the plans with
// unsolicited false and true differ.
std::vector<std::uint8_t> PlanWithBooleanTwo() {
  FootstepPlan p;
  p.header().frame_id("stance_foot");
  p.request_seq(7);
  p.unsolicited(false);
  std::vector<std::uint8_t> no = Serialize(p);
  p.unsolicited(true);
  const std::vector<std::uint8_t> yes = Serialize(p);
  EXPECT_EQ(no.size(), yes.size());
  int differing = 0;
  for (std::size_t i = 0; i < no.size(); ++i)
    if (no[i] != yes[i]) {
      no[i] = 2;
      ++differing;
    }
  EXPECT_EQ(differing, 1);
  return no;
}

bool WaitFor(const std::function<bool()>& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

// Sends its bytes as they are under any type name: a participant that is not Footfall.
class RawBytesType final : public fdds::TopicDataType {
 public:
  explicit RawBytesType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 64 * 1024;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto* v = static_cast<const std::vector<std::uint8_t>*>(data);
    if (v->size() > payload->max_size) return false;
    std::memcpy(payload->data, v->data(), v->size());
    payload->length = static_cast<std::uint32_t>(v->size());
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n = static_cast<std::uint32_t>(static_cast<std::vector<std::uint8_t>*>(data)->size());
    return [n] { return n; };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace

TEST(NetworkDecode, GeneratedCodeThrowsOnABooleanByteOfTwoAndTheRuntimeRefusesIt) {
  const std::vector<std::uint8_t> bytes = PlanWithBooleanTwo();
  // What a DataReader would run without the runtime's wrapper.
  fr::MessageTraits<FootstepPlan>::PubSubType generated;
  rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  FootstepPlan raw;
  EXPECT_THROW(generated.deserialize(&payload, &raw), eprosima::fastcdr::exception::BadParamException);

  FootstepPlan plan;
  std::string why;
  EXPECT_FALSE(fr::DecodeFromNetwork(bytes.data(), bytes.size(), &plan, &why));
  EXPECT_NE(why.find("malformed: "), std::string::npos) << why;
  EXPECT_NE(why.find("bool"), std::string::npos) << why;
}

TEST(NetworkDecode, UnboundedTypeWithANonZeroFirstEncapsulationByteIsRefused) {
  std::vector<std::uint8_t> bytes = Serialize(RobotState());
  ASSERT_FALSE(fr::BuiltInIdlSchema().HasBounds(fr::MessageTraits<RobotState>::kDdsTypeName))
      << "this case is about a type the bounds walk does not see";
  bytes[0] = 1;
  RobotState s;
  std::string why;
  EXPECT_FALSE(fr::DecodeFromNetwork(bytes.data(), bytes.size(), &s, &why));
  EXPECT_NE(why.find("non-zero initial byte"), std::string::npos) << why;
}

TEST(NetworkDecode, TruncatedAndWellFormedSamples) {
  FootstepPlan p;
  p.request_seq(42);
  p.steps().resize(3);
  const std::vector<std::uint8_t> bytes = Serialize(p);
  FootstepPlan out;
  std::string why;
  ASSERT_TRUE(fr::DecodeFromNetwork(bytes.data(), bytes.size(), &out, &why)) << why;
  EXPECT_EQ(out.request_seq(), 42u);
  EXPECT_EQ(out.steps().size(), 3u);
  EXPECT_FALSE(fr::DecodeFromNetwork(bytes.data(), bytes.size() - 8, &out, &why));
  EXPECT_NE(why.find("malformed: "), std::string::npos) << why;
  EXPECT_FALSE(fr::DecodeFromNetwork(bytes.data(), 0, &out, &why));
  EXPECT_NE(why.find("malformed: "), std::string::npos) << why;
}

class PlanListener : public fr::Component {
 public:
  explicit PlanListener(const fr::ComponentOptions& o) : Component(o) {
    sub_ = create_subscription<FootstepPlan>(
        "/plans", fr::QosProfile::Reliable(16),
        [this](const std::shared_ptr<const FootstepPlan>& p) {
          std::lock_guard<std::mutex> lock(mutex_);
          got_.push_back(p->request_seq());
        },
        {fr::Delivery::kInline});
  }
  std::vector<std::uint32_t> Got() {
    std::lock_guard<std::mutex> lock(mutex_);
    return got_;
  }

 private:
  std::shared_ptr<void> sub_;
  std::mutex mutex_;
  std::vector<std::uint32_t> got_;
};

// Another participant (plain Fast DDS, not Footfall) writes a plan with the boolean byte 2,
// then a good one: the first is refused and counted, the process lives, the second arrives.
TEST(NetworkDecode, MalformedSampleFromAnotherParticipantIsRefusedAndTheReaderLives) {
  fr::ContextOptions o;
  o.executor_threads = 2;
  o.dds.domain_id = 88;  // a domain no other test uses (93 and 94 are the clock-offset test's)
  o.dds.udpv4 = false;   // shared memory only: stays on this host
  fr::Context ctx(o);
  PlanListener listener(Named(&ctx, "listener"));
  ctx.Start();

  fdds::DomainParticipantQos pqos = fdds::PARTICIPANT_QOS_DEFAULT;
  pqos.transport().use_builtin_transports = false;
  pqos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* other = factory->create_participant(o.dds.domain_id, pqos);
  ASSERT_NE(other, nullptr);
  const std::string type_name = fr::MessageTraits<FootstepPlan>::kDdsTypeName;
  fdds::TypeSupport ts(new RawBytesType(type_name));
  ASSERT_EQ(ts.register_type(other), ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic = other->create_topic(fr::RosTopicToDds("/plans"), type_name, fdds::TOPIC_QOS_DEFAULT);
  ASSERT_NE(topic, nullptr);
  fdds::Publisher* pub = other->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  fdds::DataWriter* writer = pub->create_datawriter(topic, wqos);
  ASSERT_NE(writer, nullptr);
  ASSERT_TRUE(WaitFor(
      [&] {
        fdds::PublicationMatchedStatus s;
        writer->get_publication_matched_status(s);
        return s.current_count > 0;
      },
      10))
      << "the two participants never matched";
  // And the reader's side too: a reliable writer has matched the reader before the reader
  // has matched the writer, and a sample sent in between is dropped by the reader (seen
  // once in a loaded suite run: the bad sample never counted).
  ASSERT_TRUE(WaitFor(
      [&] {
        for (const fr::TopicInfo& t : ctx.Topics())
          if (t.name == "/plans" && t.remote_writers > 0) return true;
        return false;
      },
      10))
      << "the listener never matched the other participant's writer";

  std::vector<std::uint8_t> bad = PlanWithBooleanTwo();
  ASSERT_TRUE(writer->write(&bad));
  FootstepPlan good;
  good.request_seq(8);
  std::vector<std::uint8_t> good_bytes = Serialize(good);
  ASSERT_TRUE(writer->write(&good_bytes));

  EXPECT_TRUE(WaitFor([&] { return !listener.Got().empty(); }, 10)) << "the good plan never came";
  EXPECT_EQ(listener.Got(), std::vector<std::uint32_t>{8});
  std::string why;
  EXPECT_EQ(ctx.dds()->samples_over_bound(type_name, &why), 1u);
  EXPECT_NE(why.find("malformed: "), std::string::npos) << why;

  other->delete_contained_entities();
  factory->delete_participant(other);
  ctx.Stop();
}
