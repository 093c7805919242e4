// bench_runtime: the graph runtime's latencies, each beside plain Fast DDS on the same
// type in the same run.
//   1. in-process publish-to-callback of RobotState on the control loop's path (inline
//      delivery, pooled message), and queued delivery to another thread; plain Fast DDS
//      intra-process delivery of the same type as the reference;
//   2. cross-process FootstepPlan ping-pong (one way = round trip / 2) over shared memory
//      and over UDPv4 loopback, through the Footfall API and through plain Fast DDS;
//   3. the periodic executor's lateness at 500 Hz and 1 kHz while the other core is busy.
// The pong side is this same executable started with --pong.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <thread>

#include "bench_report.hpp"
#include "footfall/runtime/component.hpp"

namespace fr = footfall::runtime;
namespace fdds = eprosima::fastdds::dds;
using footfall::bench::NowUs;
using footfall::msg::FootstepPlan;
using footfall::msg::RobotState;

namespace {

constexpr int kDomain = 91;

FootstepPlan SamplePlan() {
  FootstepPlan p;
  p.header().frame_id("stance_foot");
  for (int k = 0; k < 4; ++k) {
    footfall::msg::Footstep s;
    s.side(static_cast<std::uint8_t>(k % 2));
    s.pose().position().x(0.25 * k);
    p.steps().push_back(s);
  }
  p.reason("");
  return p;
}

fr::ComponentOptions Named(fr::Context* ctx, const std::string& name) {
  fr::ComponentOptions co;
  co.context = ctx;
  co.name = name;
  return co;
}

// ---------------------------------------------------------------------------------
// 1. In-process delivery.

std::vector<double> FootfallInline(int n) {
  fr::ContextOptions o;
  o.dds.domain_id = kDomain;  // DDS on, as in a real graph: nothing remote listens
  o.executor_threads = 0;
  fr::Context ctx(o);
  fr::Component c(Named(&ctx, "bench"));
  auto pub = c.create_publisher<RobotState>("/robot/state", fr::QosProfile::BestEffort(1), 8);
  double received_at = 0;
  auto sub = c.create_subscription<RobotState>(
      "/robot/state", fr::QosProfile::BestEffort(1),
      [&](const std::shared_ptr<const RobotState>&) { received_at = NowUs(); }, {fr::Delivery::kInline});
  std::vector<double> lat;
  lat.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n + 1000; ++i) {
    auto m = pub->Borrow();
    m->tick(static_cast<std::uint64_t>(i));
    const double t0 = NowUs();
    pub->Publish(std::move(m));
    if (i >= 1000) lat.push_back(received_at - t0);  // first 1000: warm-up
  }
  return lat;
}

std::vector<double> FootfallQueued(int n) {
  fr::ContextOptions o;
  o.enable_dds = false;
  o.executor_threads = 1;
  fr::Context ctx(o);
  fr::Component c(Named(&ctx, "bench"));
  auto pub = c.create_publisher<RobotState>("/robot/state", fr::QosProfile::BestEffort(1), 8);
  std::atomic<double> received_at{0};
  std::atomic<std::uint64_t> last{UINT64_MAX};
  auto sub = c.create_subscription<RobotState>("/robot/state", fr::QosProfile::BestEffort(1),
                                               [&](const std::shared_ptr<const RobotState>& m) {
                                                 received_at.store(NowUs());
                                                 last.store(m->tick());
                                               });
  ctx.Start();
  std::vector<double> lat;
  for (int i = 0; i < n; ++i) {
    auto m = pub->Borrow();
    m->tick(static_cast<std::uint64_t>(i));
    const double t0 = NowUs();
    pub->Publish(std::move(m));
    while (last.load() != static_cast<std::uint64_t>(i)) std::this_thread::yield();
    lat.push_back(received_at.load() - t0);
  }
  ctx.Stop();
  return lat;
}

fdds::DomainParticipantQos ParticipantQos(bool shm, bool udp) {
  fdds::DomainParticipantQos q = fdds::PARTICIPANT_QOS_DEFAULT;
  q.transport().use_builtin_transports = false;
  if (shm) q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  if (udp) q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  return q;
}

template <class Q>
void Reliable(Q& q, int depth) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.data_sharing().off();
}

struct PingPongResult {
  std::vector<double> one_way_us;
  int lost = 0;
};

// Plain Fast DDS endpoints of type T in their own participant: a writer on `out` and a
// reader on `in` (the same topic for intra-process delivery) whose listener either
// timestamps each arrival (keeping the sample's sequence number) or, for the pong side,
// writes the sample straight back on `out`.
template <class T>
struct PlainDdsEndpoints {
  struct Listener : fdds::DataReaderListener {
    std::function<std::uint64_t(const T&)> seq;
    fdds::DataWriter* echo = nullptr;
    std::atomic<double> at{0};
    std::atomic<std::uint64_t> last{UINT64_MAX};
    T s;
    void on_data_available(fdds::DataReader* r) override {
      fdds::SampleInfo info;
      while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        if (echo) {
          echo->write(&s);
          continue;
        }
        at.store(NowUs());
        last.store(seq(s));
      }
    }
  } listener;
  fdds::DomainParticipant* participant = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;

  PlainDdsEndpoints(bool shm, bool udp, const std::string& out, const std::string& in,
                    std::function<std::uint64_t(const T&)> seq, bool echo) {
    participant = fdds::DomainParticipantFactory::get_instance()->create_participant(kDomain, ParticipantQos(shm, udp));
    fdds::TypeSupport ts(new typename fr::MessageTraits<T>::PubSubType());
    ts.register_type(participant);
    auto* out_t = participant->create_topic(out, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* in_t = in == out ? out_t : participant->create_topic(in, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
    fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
    Reliable(wq, 1);
    Reliable(rq, 1);
    listener.seq = std::move(seq);
    writer = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(out_t, wq);
    if (echo) listener.echo = writer;
    reader = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(in_t, rq, &listener);
  }
  ~PlainDdsEndpoints() {
    reader->set_listener(nullptr);
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }
  bool Matched() {
    fdds::PublicationMatchedStatus ps;
    fdds::SubscriptionMatchedStatus ss;
    writer->get_publication_matched_status(ps);
    reader->get_subscription_matched_status(ss);
    return ps.current_count > 0 && ss.current_count > 0;
  }
};

// Sends n + warm-up samples one at a time, each after the previous came back; records
// (arrival - send) / `divisor`. `send(i)` publishes sample i; `last`/`at` are the
// receiver's sequence number and arrival time.
template <class Send>
PingPongResult MeasureRoundTrips(int n, int warmup, double divisor, Send send, const std::atomic<std::uint64_t>& last,
                                 const std::atomic<double>& at) {
  PingPongResult r;
  r.one_way_us.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n + warmup; ++i) {
    const double t0 = NowUs();
    send(static_cast<std::uint32_t>(i));
    const double deadline = t0 + 1e6;
    while (last.load() != static_cast<std::uint64_t>(i) && NowUs() < deadline) std::this_thread::yield();
    if (last.load() != static_cast<std::uint64_t>(i)) {
      ++r.lost;
      continue;
    }
    if (i >= warmup) r.one_way_us.push_back((at.load() - t0) / divisor);
  }
  return r;
}

// Plain Fast DDS: a writer and a reader of RobotState in one participant (Fast DDS's own
// intra-process delivery), the listener timestamps each take.
std::vector<double> PlainDdsIntraProcess(int n) {
  PlainDdsEndpoints<RobotState> e(true, true, "rt/bench/robot_state", "rt/bench/robot_state",
                                  [](const RobotState& m) { return m.tick(); }, false);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  RobotState m;
  return MeasureRoundTrips(
             n, 0, 1.0,
             [&](std::uint32_t i) {
               m.tick(i);
               e.writer->write(&m);
             },
             e.listener.last, e.listener.at)
      .one_way_us;
}

// ---------------------------------------------------------------------------------
// 2. Cross-process ping-pong. Topics /bench/ping and /bench/pong carry FootstepPlan;
// request_seq is the sequence number.


// A Footfall process for the ping-pong: DDS on the bench domain with the given
// transports, callbacks run inline (manual executor).
fr::ContextOptions BenchContextOptions(bool shm, bool udp) {
  fr::ContextOptions o;
  o.dds.domain_id = kDomain;
  o.dds.shared_memory = shm;
  o.dds.udpv4 = udp;
  o.executor_threads = 0;
  return o;
}

// The pong side through Footfall: an inline subscription republishes each ping.
int PongFootfall(bool shm, bool udp) {
  fr::Context ctx(BenchContextOptions(shm, udp));
  fr::Component c(Named(&ctx, "pong"));
  auto pub = c.create_publisher<FootstepPlan>("/bench/pong", fr::QosProfile::Reliable(1));
  auto sub = c.create_subscription<FootstepPlan>(
      "/bench/ping", fr::QosProfile::Reliable(1), [&](const std::shared_ptr<const FootstepPlan>& m) { pub->Publish(m); },
      {fr::Delivery::kInline});
  pause();  // until the parent kills us
  return 0;
}

// The pong side in plain Fast DDS, same structure: the listener writes the pong.
int PongPlain(bool shm, bool udp) {
  PlainDdsEndpoints<FootstepPlan> e(shm, udp, "rt/bench/plain_pong", "rt/bench/plain_ping",
                                    [](const FootstepPlan& m) { return m.request_seq(); }, true);
  pause();
  return 0;
}

pid_t StartPong(const char* self, const std::string& api, const std::string& transport) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl(self, self, "--pong", api.c_str(), transport.c_str(), nullptr);
    std::_Exit(127);
  }
  return pid;
}

void StopPong(pid_t pid) {
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

PingPongResult PingFootfall(const char* self, bool shm, bool udp, int n) {
  const pid_t pong = StartPong(self, "footfall", shm ? "shm" : "udp");
  fr::Context ctx(BenchContextOptions(shm, udp));
  fr::Component c(Named(&ctx, "ping"));
  std::atomic<double> at{0};
  std::atomic<std::uint64_t> last{UINT64_MAX};
  auto pub = c.create_publisher<FootstepPlan>("/bench/ping", fr::QosProfile::Reliable(1));
  auto sub = c.create_subscription<FootstepPlan>(
      "/bench/pong", fr::QosProfile::Reliable(1),
      [&](const std::shared_ptr<const FootstepPlan>& m) {
        at.store(NowUs());
        last.store(m->request_seq());
      },
      {fr::Delivery::kInline});
  const double wait_end = NowUs() + 10e6;
  while ((pub->remote_readers() < 1 || sub->remote_writers() < 1) && NowUs() < wait_end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto msg = std::make_shared<FootstepPlan>(SamplePlan());
  auto r = MeasureRoundTrips(
      n, 200, 2.0,
      [&](std::uint32_t i) {
        auto m = std::make_shared<FootstepPlan>(*msg);
        m->request_seq(i);
        pub->Publish(std::shared_ptr<const FootstepPlan>(std::move(m)));
      },
      last, at);
  StopPong(pong);
  return r;
}

PingPongResult PingPlain(const char* self, bool shm, bool udp, int n) {
  const pid_t pong = StartPong(self, "plain", shm ? "shm" : "udp");
  PingPongResult r;
  {
    PlainDdsEndpoints<FootstepPlan> e(shm, udp, "rt/bench/plain_ping", "rt/bench/plain_pong",
                                      [](const FootstepPlan& m) { return m.request_seq(); }, false);
    const double wait_end = NowUs() + 10e6;
    while (!e.Matched() && NowUs() < wait_end) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    FootstepPlan m = SamplePlan();
    r = MeasureRoundTrips(
        n, 200, 2.0,
        [&](std::uint32_t i) {
          m.request_seq(i);
          e.writer->write(&m);
        },
        e.listener.last, e.listener.at);
  }
  StopPong(pong);
  return r;
}

// ---------------------------------------------------------------------------------
// 3. Periodic executor lateness with the other core kept busy by a spinning thread.

std::vector<double> Lateness(double hz, int ticks, fr::RealtimeOptions rt, bool* fifo_granted) {
  fr::WallClock clock;
  std::vector<double> lateness;
  lateness.reserve(static_cast<std::size_t>(ticks) + 16);
  std::atomic<int> n{0};
  fr::PeriodicLoop loop(
      fmt::format("bench{:.0f}", hz), static_cast<std::int64_t>(1e9 / hz),
      [&](const fr::TickInfo& info) {
        if (n.load() < ticks) lateness.push_back(static_cast<double>(info.now.ns - info.deadline.ns) * 1e-3);
        n++;
      },
      &clock, rt);
  std::atomic<bool> stop{false};
  std::thread busy([&] {
    volatile std::uint64_t x = 0;
    while (!stop.load(std::memory_order_relaxed)) x = x + 1;
  });
  loop.Start();
  while (n.load() < ticks) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  loop.Stop();
  stop = true;
  busy.join();
  lateness.resize(static_cast<std::size_t>(ticks));
  *fifo_granted = loop.Stats().realtime_granted;
  return lateness;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && std::strcmp(argv[1], "--pong") == 0) {
    const bool shm = std::strcmp(argv[3], "shm") == 0;
    return std::strcmp(argv[2], "footfall") == 0 ? PongFootfall(shm, !shm) : PongPlain(shm, !shm);
  }
  const auto args = footfall::bench::ParseBenchArgs(
      argc, argv, "bench_runtime: in-process, cross-process and periodic-loop latencies, beside plain Fast DDS");
  const int n_local = args.quick ? 2000 : 20000;
  const int n_remote = args.quick ? 500 : 10000;
  const int n_ticks = args.quick ? 500 : 10000;
  footfall::bench::BenchReport report("bench_runtime (2 cores shared; medians over repeated runs are the number to quote)");

  report.Add("intra_inline_robot_state", FootfallInline(n_local), "us",
             "RobotState 476 B, pooled, inline delivery, DDS participant on, no remote reader");
  report.Add("intra_queued_robot_state", FootfallQueued(n_local), "us",
             "RobotState, queued to another component's strand on a 1-thread executor (cross-thread wake-up)");
  report.Add("plain_dds_intra_robot_state", PlainDdsIntraProcess(n_local), "us",
             "plain Fast DDS 2.9.1 writer->reader in one participant, reliable, keep_last 1, no data sharing");
  report.AddRatio("inline_vs_plain_dds_intra", "intra_inline_robot_state", "plain_dds_intra_robot_state");

  for (const bool shm : {true, false}) {
    const std::string tr = shm ? "shm" : "udpv4";
    const auto ff = PingPlain(argv[0], shm, !shm, 10);  // warms up discovery caches once
    (void)ff;
    const auto f = PingFootfall(argv[0], shm, !shm, n_remote);
    const auto p = PingPlain(argv[0], shm, !shm, n_remote);
    const std::string setting = fmt::format("FootstepPlan 4 steps, one way = RTT/2, reliable keep_last 1, {} only{}", tr,
                                            f.lost + p.lost ? fmt::format(", lost {}/{}", f.lost, p.lost) : "");
    report.Add("cross_process_footfall_" + tr, f.one_way_us, "us", setting);
    report.Add("cross_process_plain_dds_" + tr, p.one_way_us, "us", setting);
    report.AddRatio("footfall_vs_plain_dds_" + tr, "cross_process_footfall_" + tr, "cross_process_plain_dds_" + tr);
  }

  for (const double hz : {500.0, 1000.0}) {
    const std::string tag = hz == 500 ? "500hz" : "1khz";
    bool fifo = false;
    report.Add("periodic_lateness_" + tag + "_other", Lateness(hz, n_ticks, {}, &fifo), "us",
               "clock_nanosleep TIMER_ABSTIME, SCHED_OTHER, timer slack 1 ns, other core spinning");
    fr::RealtimeOptions rt;
    rt.sched_fifo = true;
    rt.lock_memory = true;
    const auto fifo_lat = Lateness(hz, n_ticks, rt, &fifo);
    report.Add("periodic_lateness_" + tag + "_fifo", fifo_lat, "us",
               fifo ? "SCHED_FIFO 80 + mlockall, other core spinning"
                    : "SCHED_FIFO REFUSED here (not root / no rtprio): ran SCHED_OTHER, other core spinning");
  }
  return report.Finish(args);
}
