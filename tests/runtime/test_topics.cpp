// In-process topics: zero copy (the subscriber gets the publisher's pointer), order,
// keep-last queues, latching, type checks, and no DDS traffic without remote readers.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <set>
#include <thread>

#include <spdlog/sinks/ostream_sink.h>

#include <sstream>

#include "fixtures/in_process.hpp"
#include "footfall/runtime/component.hpp"

namespace fr = footfall::runtime;
using footfall::test::InProcess;
using footfall::test::Named;
using footfall::msg::FootstepPlan;
using footfall::msg::RobotState;

namespace {

class Talker : public fr::Component {
 public:
  explicit Talker(const fr::ComponentOptions& o) : Component(o) {
    pub = create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable(100));
  }
  std::shared_ptr<fr::Publisher<FootstepPlan>> pub;
};

class Listener : public fr::Component {
 public:
  Listener(const fr::ComponentOptions& o, fr::Delivery d, int depth = 100) : Component(o) {
    sub = create_subscription<FootstepPlan>(
        "/plans", fr::QosProfile::Reliable(depth),
        [this](const std::shared_ptr<const FootstepPlan>& p) {
          std::lock_guard<std::mutex> lock(mutex);
          got.push_back(p);
        },
        {d});
  }
  std::vector<std::shared_ptr<const FootstepPlan>> Got() {
    std::lock_guard<std::mutex> lock(mutex);
    return got;
  }
  std::mutex mutex;
  std::vector<std::shared_ptr<const FootstepPlan>> got;
  std::shared_ptr<fr::Subscription<FootstepPlan>> sub;
};

bool WaitFor(const std::function<bool()>& pred, double seconds = 5.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return pred();
}

}  // namespace

TEST(Topics, QueuedDeliveryIsZeroCopyAndInOrder) {
  fr::Context ctx(InProcess());
  Talker talker(Named(&ctx, "talker"));
  Listener listener(Named(&ctx, "listener"), fr::Delivery::kQueued);
  ctx.Start();
  std::vector<std::shared_ptr<const FootstepPlan>> sent;
  for (std::uint32_t i = 0; i < 50; ++i) {
    auto p = std::make_shared<FootstepPlan>();
    p->request_seq(i);
    sent.push_back(p);
    talker.pub->Publish(sent.back());
  }
  ASSERT_TRUE(WaitFor([&] { return listener.Got().size() == sent.size(); }));
  const auto got = listener.Got();
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(got[i].get(), sent[i].get()) << "sample " << i << " was copied";
    EXPECT_EQ(got[i]->request_seq(), i) << "out of order";
  }
  ctx.Stop();
}

TEST(Topics, InlineDeliveryRunsBeforePublishReturns) {
  fr::Context ctx(InProcess(0));
  Talker talker(Named(&ctx, "talker"));
  Listener listener(Named(&ctx, "listener"), fr::Delivery::kInline);
  auto p = std::make_shared<const FootstepPlan>();
  talker.pub->Publish(p);
  ASSERT_EQ(listener.Got().size(), 1u);
  EXPECT_EQ(listener.Got()[0].get(), p.get());
}

TEST(Topics, KeepLastQueueDropsOldestAndCountsIt) {
  fr::Context ctx(InProcess(0));  // manual executor: nothing drains until we say so
  Talker talker(Named(&ctx, "talker"));
  Listener listener(Named(&ctx, "listener"), fr::Delivery::kQueued, 3);
  for (std::uint32_t i = 0; i < 10; ++i) {
    auto p = std::make_shared<FootstepPlan>();
    p->request_seq(i);
    talker.pub->Publish(p);
  }
  ctx.executor().RunUntilIdle();
  const auto got = listener.Got();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0]->request_seq(), 7u);
  EXPECT_EQ(got[2]->request_seq(), 9u);
  EXPECT_EQ(listener.sub->dropped(), 7u);
  EXPECT_EQ(listener.sub->received(), 10u);
}

TEST(Topics, LatchedTopicReachesLateJoiner) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/latched", fr::QosProfile::Latched());
  auto p = std::make_shared<FootstepPlan>();
  p->request_seq(42);
  pub->Publish(p);
  std::shared_ptr<const FootstepPlan> got;
  auto sub = c.create_subscription<FootstepPlan>(
      "/latched", fr::QosProfile::Latched(), [&](const std::shared_ptr<const FootstepPlan>& m) { got = m; },
      {fr::Delivery::kInline});
  ASSERT_TRUE(got);
  EXPECT_EQ(got.get(), p.get());
}

TEST(Topics, SameTopicWithAnotherTypeIsRejectedByName) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/x", fr::QosProfile::Reliable());
  try {
    c.create_publisher<RobotState>("/x", fr::QosProfile::Reliable());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("topic '/x' has type footfall::msg::dds_::FootstepPlan_, not "
                                         "footfall::msg::dds_::RobotState_"),
              std::string::npos)
        << e.what();
  }
}

TEST(Topics, RelativeTopicNameIsRejected) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  EXPECT_THROW(c.create_publisher<FootstepPlan>("plans", fr::QosProfile::Reliable()), std::invalid_argument);
}

TEST(Topics, RemappingRedirectsATopic) {
  fr::Context ctx(InProcess(0));
  fr::ComponentOptions o = Named(&ctx, "talker");
  o.remappings["/plans"] = "/elsewhere";
  Talker talker(o);
  EXPECT_EQ(talker.pub->topic(), "/elsewhere");
}

TEST(Topics, DestroyedSubscriptionReceivesNothing) {
  fr::Context ctx(InProcess(0));
  Talker talker(Named(&ctx, "talker"));
  auto listener = std::make_unique<Listener>(Named(&ctx, "listener"), fr::Delivery::kInline);
  listener.reset();
  talker.pub->Publish(std::make_shared<const FootstepPlan>());  // must not touch the dead listener
  EXPECT_EQ(talker.pub->local_subscriptions(), 0u);
}

TEST(Topics, PooledMessagesAreReusedWithoutAllocation) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<RobotState>("/robot/state", fr::QosProfile::BestEffort().IntraProcessOnly(), 4);
  std::shared_ptr<const RobotState> held;
  auto sub = c.create_subscription<RobotState>(
      "/robot/state", fr::QosProfile::BestEffort(),
      [&](const std::shared_ptr<const RobotState>& m) { held = m; }, {fr::Delivery::kInline});
  std::set<const RobotState*> seen;
  for (int i = 0; i < 1000; ++i) {
    auto m = pub->Borrow();
    m->tick(static_cast<std::uint64_t>(i));
    seen.insert(m.get());
    pub->Publish(std::move(m));
    ASSERT_EQ(held->tick(), static_cast<std::uint64_t>(i));
  }
  EXPECT_EQ(pub->pool_grown(), 0u);
  EXPECT_LE(seen.size(), 4u);
}

TEST(Topics, WithDdsButNoRemoteReaderNothingIsSerialized) {
  fr::ContextOptions o;
  o.executor_threads = 0;
  o.dds.domain_id = 77;  // a domain no other test uses
  o.dds.udpv4 = false;   // shared memory only: stays on this host
  fr::Context ctx(o);
  Talker talker(Named(&ctx, "talker"));
  Listener listener(Named(&ctx, "listener"), fr::Delivery::kInline);
  for (int i = 0; i < 20; ++i) talker.pub->Publish(std::make_shared<const FootstepPlan>());
  EXPECT_EQ(listener.Got().size(), 20u);  // each exactly once: no echo back from DDS
  EXPECT_EQ(talker.pub->counters().sent_to_dds, 0u);
}

// The IDL bounds steps to 8, but generated CDR code reads any length: a plan of 20 steps
// from another participant is refused on arrival (counted, with the member and the
// bound), and never reaches a subscription; a plan within the bound does.
TEST(Topics, SampleOverItsIdlBoundFromAnotherParticipantIsRefusedOnArrival) {
  fr::ContextOptions o;
  o.executor_threads = 2;
  o.dds.domain_id = 78;  // a domain no other test uses
  o.dds.udpv4 = false;
  fr::Context sender_ctx(o), receiver_ctx(o);
  Talker talker(Named(&sender_ctx, "talker"));
  Listener listener(Named(&receiver_ctx, "listener"), fr::Delivery::kInline);
  sender_ctx.Start();
  receiver_ctx.Start();
  ASSERT_TRUE(WaitFor([&] { return talker.pub->remote_readers() > 0; }, 10)) << "the two participants never matched";
  auto over = std::make_shared<FootstepPlan>();
  over->request_seq(1);
  over->steps().resize(20);
  talker.pub->Publish(std::shared_ptr<const FootstepPlan>(over));
  auto within = std::make_shared<FootstepPlan>();
  within->request_seq(2);
  within->steps().resize(8);
  talker.pub->Publish(std::shared_ptr<const FootstepPlan>(within));
  ASSERT_TRUE(WaitFor([&] { return !listener.Got().empty(); }, 10)) << "the plan within the bound never came";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto got = listener.Got();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->request_seq(), 2u);
  std::string why;
  EXPECT_EQ(receiver_ctx.dds()->samples_over_bound(fr::MessageTraits<FootstepPlan>::kDdsTypeName, &why), 1u);
  EXPECT_EQ(why, "steps: 20 elements (IDL bound 8)");
  receiver_ctx.Stop();
  sender_ctx.Stop();
}

class OffThreadTalker : public fr::Component {
 public:
  explicit OffThreadTalker(const fr::ComponentOptions& o) : Component(o) {
    pub = create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable(100), 8, DdsSend::kOffThread);
  }
  std::shared_ptr<fr::Publisher<FootstepPlan>> pub;
};

// A publisher that sends off its thread (the robot's tick): other processes still get every
// sample, in order; this process's subscribers get the pointer at once, as always.
TEST(Topics, OffThreadDdsSendsReachAnotherParticipantInOrder) {
  fr::ContextOptions o;
  o.executor_threads = 2;
  o.dds.domain_id = 79;  // a domain no other test uses
  o.dds.udpv4 = false;
  fr::Context sender_ctx(o), receiver_ctx(o);
  OffThreadTalker talker(Named(&sender_ctx, "talker"));
  Listener local(Named(&sender_ctx, "local"), fr::Delivery::kInline);
  Listener remote(Named(&receiver_ctx, "remote"), fr::Delivery::kInline);
  sender_ctx.Start();
  receiver_ctx.Start();
  ASSERT_TRUE(WaitFor([&] { return talker.pub->remote_readers() > 0; }, 10)) << "the two participants never matched";
  ASSERT_TRUE(sender_ctx.GetTopic<FootstepPlan>("/plans").sends_off_thread());
  for (std::uint32_t i = 0; i < 20; ++i) {
    auto p = std::make_shared<FootstepPlan>();
    p->request_seq(i);
    talker.pub->Publish(std::shared_ptr<const FootstepPlan>(p));
    EXPECT_EQ(local.Got().size(), i + 1) << "in-process delivery is still synchronous";
    // The ring holds 4: wait for the sender thread to take this one rather than for a fixed
    // 2 ms, which a slow build (the asan preset) or a loaded machine overran (3 of 20 lost).
    ASSERT_TRUE(WaitFor([&] { return talker.pub->counters().sent_to_dds == i + 1; }, 10)) << "sample " << i << " never sent";
  }
  ASSERT_TRUE(WaitFor([&] { return remote.Got().size() == 20; }, 10)) << remote.Got().size() << " of 20 arrived";
  for (std::uint32_t i = 0; i < 20; ++i) EXPECT_EQ(remote.Got()[i]->request_seq(), i);
  EXPECT_EQ(talker.pub->counters().sent_to_dds, 20u);
  receiver_ctx.Stop();
  sender_ctx.Stop();
}

// Free-running (a threaded executor), a real-time publisher's queued subscriptions are fed
// from the topic's sender thread: queueing onto a strand takes the strand's and the
// executor's locks, which the publisher's thread must not share. Inline subscriptions still
// run at once on the publisher's thread, with the same pointer; nothing is lost in order.
TEST(Topics, OffThreadPublisherFeedsQueuedSubscriptionsFromItsSenderThread) {
  fr::Context ctx(InProcess(2));
  OffThreadTalker talker(Named(&ctx, "talker"));
  Listener inline_sub(Named(&ctx, "inline"), fr::Delivery::kInline);
  std::mutex m;
  std::vector<std::thread::id> queued_threads;
  std::vector<std::uint32_t> queued_seqs;
  fr::Component queued(Named(&ctx, "queued"));
  auto sub = queued.create_subscription<FootstepPlan>(
      "/plans", fr::QosProfile::Reliable(100),
      [&](const std::shared_ptr<const FootstepPlan>& p) {
        std::lock_guard<std::mutex> lock(m);
        queued_threads.push_back(std::this_thread::get_id());
        queued_seqs.push_back(p->request_seq());
      });
  ctx.Start();
  ASSERT_TRUE(ctx.GetTopic<FootstepPlan>("/plans").sends_off_thread());
  std::vector<std::shared_ptr<const FootstepPlan>> sent;
  for (std::uint32_t i = 0; i < 20; ++i) {
    auto p = std::make_shared<FootstepPlan>();
    p->request_seq(i);
    sent.push_back(p);
    talker.pub->Publish(sent.back());
    ASSERT_EQ(inline_sub.Got().size(), i + 1) << "inline delivery is synchronous";
    EXPECT_EQ(inline_sub.Got().back().get(), sent.back().get()) << "zero copy";
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the ring holds 4: keep under it
  }
  ASSERT_TRUE(WaitFor([&] {
    std::lock_guard<std::mutex> lock(m);
    return queued_seqs.size() == 20;
  }));
  ctx.Stop();
  for (std::uint32_t i = 0; i < 20; ++i) EXPECT_EQ(queued_seqs[i], i);
  for (const auto& id : queued_threads) EXPECT_NE(id, std::this_thread::get_id()) << "ran on the publisher's thread";
  EXPECT_EQ(talker.pub->counters().dds_write_failures, 0u) << "nothing dropped";
}

// In lock step (a manual executor) the same publisher queues synchronously: the driver's
// RunUntilIdle must find the work, or lock-step runs would stop repeating.
TEST(Topics, OffThreadPublisherQueuesSynchronouslyUnderAManualExecutor) {
  fr::Context ctx(InProcess(0));
  OffThreadTalker talker(Named(&ctx, "talker"));
  Listener queued(Named(&ctx, "queued"), fr::Delivery::kQueued);
  ctx.Start();
  talker.pub->Publish(std::make_shared<const FootstepPlan>());
  EXPECT_GE(ctx.executor().RunUntilIdle(), 1u);
  EXPECT_EQ(queued.Got().size(), 1u);
  ctx.Stop();
}

TEST(MessageInfo, TwoPublishersInOneProcessAreToldApart) {
  fr::Context ctx(InProcess(0));
  fr::Component a(Named(&ctx, "a")), b(Named(&ctx, "b")), c(Named(&ctx, "c"));
  auto pub_a = a.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  auto pub_b = b.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  std::vector<fr::MessageInfo> infos;
  auto sub = c.create_subscription<FootstepPlan>(
      "/plans", fr::QosProfile::Reliable(),
      [&](const std::shared_ptr<const FootstepPlan>&, const fr::MessageInfo& i) { infos.push_back(i); },
      {fr::Delivery::kInline});
  const std::int64_t before = fr::SystemTimeNow().ns;
  pub_a->Publish(std::make_shared<const FootstepPlan>());
  pub_b->Publish(std::make_shared<const FootstepPlan>());
  pub_a->Publish(std::make_shared<const FootstepPlan>());
  const std::int64_t after = fr::SystemTimeNow().ns;
  ASSERT_EQ(infos.size(), 3u);
  EXPECT_EQ(infos[0].publisher_guid, pub_a->guid());
  EXPECT_EQ(infos[1].publisher_guid, pub_b->guid());
  EXPECT_EQ(infos[2].publisher_guid, pub_a->guid());
  EXPECT_NE(pub_a->guid(), pub_b->guid()) << fr::GuidToString(pub_a->guid());
  // One process: one prefix (12 bytes), two entity ids.
  EXPECT_TRUE(std::equal(pub_a->guid().begin(), pub_a->guid().begin() + 12, pub_b->guid().begin()));
  for (const auto& i : infos) {
    EXPECT_FALSE(i.from_dds);
    EXPECT_GE(i.source_timestamp_ns, before);
    EXPECT_LE(i.source_timestamp_ns, after);
    EXPECT_GE(i.reception_timestamp_ns, i.source_timestamp_ns);
  }
  EXPECT_LE(infos[0].source_timestamp_ns, infos[2].source_timestamp_ns);
}

TEST(MessageInfo, QueuedAndOneArgumentSubscribersOnOneTopicBothGetThePointer) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  std::shared_ptr<const FootstepPlan> plain, with_info;
  fr::MessageInfo info;
  auto s1 = c.create_subscription<FootstepPlan>("/plans", fr::QosProfile::Reliable(),
                                                [&](const std::shared_ptr<const FootstepPlan>& m) { plain = m; });
  auto s2 = c.create_subscription<FootstepPlan>(
      "/plans", fr::QosProfile::Reliable(), [&](const std::shared_ptr<const FootstepPlan>& m, const fr::MessageInfo& i) {
        with_info = m;
        info = i;
      });
  auto p = std::make_shared<const FootstepPlan>();
  pub->Publish(p);
  ctx.executor().RunUntilIdle();
  EXPECT_EQ(plain.get(), p.get());
  EXPECT_EQ(with_info.get(), p.get());
  EXPECT_EQ(info.publisher_guid, pub->guid());
  EXPECT_GT(info.source_timestamp_ns, 0);
}

TEST(MessageInfo, LatchedSampleKeepsItsPublisherAndStamp) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/latched", fr::QosProfile::Latched());
  const std::int64_t before = fr::SystemTimeNow().ns;
  pub->Publish(std::make_shared<const FootstepPlan>());
  fr::MessageInfo info;
  int got = 0;
  auto sub = c.create_subscription<FootstepPlan>(
      "/latched", fr::QosProfile::Latched(),
      [&](const std::shared_ptr<const FootstepPlan>&, const fr::MessageInfo& i) {
        info = i;
        ++got;
      },
      {fr::Delivery::kInline});
  ASSERT_EQ(got, 1);
  EXPECT_EQ(info.publisher_guid, pub->guid());
  EXPECT_GE(info.source_timestamp_ns, before);
}

TEST(MessageInfo, GuidToStringShowsPrefixAndEntity) {
  fr::Guid g{};
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = static_cast<std::uint8_t>(i * 17);
  EXPECT_EQ(fr::GuidToString(g), "00.11.22.33.44.55.66.77.88.99.aa.bb|cc.dd.ee.ff");
}

TEST(MessageInfo, WithDdsTheLocalPrefixIsTheParticipants) {
  fr::ContextOptions o;
  o.executor_threads = 0;
  o.dds.domain_id = 77;
  o.dds.udpv4 = false;
  fr::Context ctx(o);
  Talker talker(Named(&ctx, "talker"));
  const auto prefix = ctx.dds()->guid_prefix_bytes();
  EXPECT_TRUE(std::equal(prefix.begin(), prefix.end(), talker.pub->guid().begin()));
  EXPECT_EQ(talker.pub->guid()[15], 0x43);  // vendor-specific kind: never a DataWriter's GUID
}

namespace {
/// Collects what the "topic" logger writes while it lives.
class TopicLogCapture {
 public:
  TopicLogCapture() : logger_(fr::GetLogger("topic")), sink_(std::make_shared<spdlog::sinks::ostream_sink_mt>(out_)) {
    sink_->set_pattern("%v");
    logger_->sinks().push_back(sink_);
  }
  ~TopicLogCapture() { logger_->sinks().pop_back(); }
  std::vector<std::string> Lines() {
    std::vector<std::string> v;
    std::stringstream ss(out_.str());
    for (std::string l; std::getline(ss, l);) v.push_back(l);
    return v;
  }

 private:
  std::ostringstream out_;
  fr::Logger logger_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink_;
};

struct NotAStdException {};

/// Throws a std exception for request_seq 0, a non-std one for 1, nothing otherwise.
void ThrowBySeq(const FootstepPlan& p) {
  if (p.request_seq() == 0) throw std::runtime_error("boom");
  if (p.request_seq() == 1) throw NotAStdException{};
}
}  // namespace

TEST(CallbackExceptions, InlineStdAndNonStdAreCaughtCountedAndDeliveryGoesOn) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  std::vector<std::uint32_t> got;
  auto sub = c.create_subscription<FootstepPlan>(
      "/plans", fr::QosProfile::Reliable(),
      [&](const std::shared_ptr<const FootstepPlan>& p) {
        ThrowBySeq(*p);
        got.push_back(p->request_seq());
      },
      {fr::Delivery::kInline});
  for (std::uint32_t seq : {0u, 1u, 2u, 0u, 3u}) {
    auto p = std::make_shared<FootstepPlan>();
    p->request_seq(seq);
    EXPECT_NO_THROW(pub->Publish(p)) << "seq " << seq;  // never into the publisher's thread
  }
  EXPECT_EQ(got, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(sub->exceptions(), 3u);
  EXPECT_EQ(pub->counters().callback_exceptions, 3u);
}

TEST(CallbackExceptions, QueuedNonStdExceptionDoesNotWedgeTheSubscription) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  std::vector<std::uint32_t> got;
  auto sub = c.create_subscription<FootstepPlan>("/plans", fr::QosProfile::Reliable(),
                                                 [&](const std::shared_ptr<const FootstepPlan>& p) {
                                                   ThrowBySeq(*p);
                                                   got.push_back(p->request_seq());
                                                 });
  // One at a time, each drained before the next: a wedged queue would never drain again.
  for (std::uint32_t seq : {1u, 2u, 0u, 3u, 1u, 4u}) {
    auto p = std::make_shared<FootstepPlan>();
    p->request_seq(seq);
    pub->Publish(p);
    ctx.executor().RunUntilIdle();
  }
  EXPECT_EQ(got, (std::vector<std::uint32_t>{2, 3, 4}));
  EXPECT_EQ(sub->exceptions(), 3u);
  EXPECT_EQ(c.context().executor().manual(), true);
}

TEST(CallbackExceptions, TheLogIsRateLimitedAndNamesTopicAndCount) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/boom", fr::QosProfile::Reliable());
  auto sub = c.create_subscription<FootstepPlan>(
      "/boom", fr::QosProfile::Reliable(), [&](const std::shared_ptr<const FootstepPlan>&) { throw NotAStdException{}; },
      {fr::Delivery::kInline});
  TopicLogCapture log;
  auto p = std::make_shared<const FootstepPlan>();
  for (int i = 0; i < 2500; ++i) pub->Publish(p);
  EXPECT_EQ(sub->exceptions(), 2500u);
  const auto lines = log.Lines();
  ASSERT_EQ(lines.size(), 3u) << "logged at the 1st, 1000th and 2000th only";
  EXPECT_NE(lines[0].find("'/boom'"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("non-std exception"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("exception 1 "), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("exception 1000 "), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("exception 2000 "), std::string::npos) << lines[2];
}
