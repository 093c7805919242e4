// bench_security: what DDS Security costs, each number beside the same without security in
// the same run (keys made by scripts/make_security_keys.sh into a scratch folder).
//   1. discovery: from creating two participants (the motion host's and the vision host's
//      enclaves) with a plan writer and a plan reader until both sides see each other
//      matched; with security this includes the PKI-DH handshake and the permissions check.
//   2. request to plan across two processes over UDPv4 loopback, through the Footfall
//      API: the motion host sends a FootstepRequest, the other process answers each with a
//      FootstepPlan (the graph's own request/plan pair, which the permissions allow in
//      exactly these directions); one way = round trip / 2.
// The answering side is this same executable started with --pong plain|secure KEYSTORE.
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "bench_report.hpp"
#include "footfall/runtime/component.hpp"

namespace fr = footfall::runtime;
using footfall::bench::NowUs;
using footfall::msg::FootstepPlan;
using footfall::msg::FootstepRequest;

namespace {

constexpr int kDomain = 92;

fr::DdsSecurity Enclave(const std::string& keystore, const std::string& name) {
  if (keystore.empty()) return {};
  fr::DdsSecurity s;
  s.enabled = true;
  s.enclave = "/" + name;
  s.enclave_dir = keystore + "/enclaves/" + name;
  return s;
}

fr::ContextOptions Options(const std::string& keystore, const std::string& enclave) {
  fr::ContextOptions o;
  o.dds.domain_id = kDomain;
  o.dds.shared_memory = false;  // as between two hosts
  o.dds.security = Enclave(keystore, enclave);
  o.executor_threads = 0;  // callbacks on the DDS listener thread (kInlineAnyThread)
  return o;
}

fr::ComponentOptions Named(fr::Context* ctx, const std::string& name) {
  fr::ComponentOptions co;
  co.context = ctx;
  co.name = name;
  return co;
}

// ---------------------------------------------------------------------------------
// 1. Discovery (and, secured, authentication) of two participants in this process.

std::vector<double> DiscoveryTimes(const std::string& keystore, int n) {
  const auto type = [] { return new fr::MessageTraits<FootstepPlan>::PubSubType(); };
  const char* type_name = fr::MessageTraits<FootstepPlan>::kDdsTypeName;
  std::vector<double> ms;
  for (int i = 0; i < n; ++i) {
    fr::DdsOptions vo = Options(keystore, "vision_host").dds, mo = Options(keystore, "motion_host").dds;
    const double t0 = NowUs();
    fr::DdsParticipant vision(vo), motion(mo);
    auto writer = vision.CreateWriter("/planning/footsteps", type_name, type, fr::QosProfile::Reliable(4));
    auto reader = motion.CreateReader("/planning/footsteps", type_name, type, fr::QosProfile::Reliable(4),
                                      [] { return std::make_shared<FootstepPlan>(); },
                                      [](std::shared_ptr<void>, const fr::MessageInfo&) {});
    const double deadline = t0 + 30e6;
    while ((writer->remote_readers() < 1 || reader->remote_writers() < 1) && NowUs() < deadline)
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    if (writer->remote_readers() >= 1 && reader->remote_writers() >= 1) ms.push_back((NowUs() - t0) / 1e3);
  }
  return ms;
}

// ---------------------------------------------------------------------------------
// 2. Request to plan across two processes.

// The answering side: each request comes back as a plan with its seq as request_seq.
int Pong(const std::string& keystore) {
  fr::Context ctx(Options(keystore, "vision_host"));
  fr::Component c(Named(&ctx, "planner_stand_in"));
  auto pub = c.create_publisher<FootstepPlan>("/planning/footsteps", fr::QosProfile::Reliable(4));
  auto plan = std::make_shared<FootstepPlan>();
  for (int k = 0; k < 4; ++k) {
    footfall::msg::Footstep s;
    s.side(static_cast<std::uint8_t>(k % 2));
    s.pose().position().x(0.25 * k);
    plan->steps().push_back(s);
  }
  auto sub = c.create_subscription<FootstepRequest>(
      "/planning/request", fr::QosProfile::Reliable(4),
      [&](const std::shared_ptr<const FootstepRequest>& r) {
        auto p = std::make_shared<FootstepPlan>(*plan);
        p->request_seq(r->seq());
        pub->Publish(std::shared_ptr<const FootstepPlan>(std::move(p)));
      },
      {fr::Delivery::kInlineAnyThread});
  pause();  // until the parent kills us
  return 0;
}

struct PingResult {
  std::vector<double> one_way_us;
  int lost = 0;
};

PingResult Ping(const char* self, const std::string& keystore, int n) {
  const pid_t pong = fork();
  if (pong == 0) {
    execl(self, self, "--pong", keystore.empty() ? "plain" : "secure", keystore.c_str(), nullptr);
    std::_Exit(127);
  }
  PingResult r;
  {
    fr::Context ctx(Options(keystore, "motion_host"));
    fr::Component c(Named(&ctx, "controller_stand_in"));
    std::atomic<double> at{0};
    std::atomic<std::uint64_t> last{UINT64_MAX};
    auto pub = c.create_publisher<FootstepRequest>("/planning/request", fr::QosProfile::Reliable(4));
    auto sub = c.create_subscription<FootstepPlan>(
        "/planning/footsteps", fr::QosProfile::Reliable(4),
        [&](const std::shared_ptr<const FootstepPlan>& p) {
          at.store(NowUs());
          last.store(p->request_seq());
        },
        {fr::Delivery::kInlineAnyThread});
    const double wait_end = NowUs() + 30e6;
    while ((pub->remote_readers() < 1 || sub->remote_writers() < 1) && NowUs() < wait_end)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    constexpr int kWarmup = 200;
    for (int i = 0; i < n + kWarmup; ++i) {
      auto m = std::make_shared<FootstepRequest>();
      m->seq(static_cast<std::uint32_t>(i));
      m->max_steps(4);
      const double t0 = NowUs();
      pub->Publish(std::shared_ptr<const FootstepRequest>(std::move(m)));
      const double deadline = t0 + 1e6;
      while (last.load() != static_cast<std::uint64_t>(i) && NowUs() < deadline) std::this_thread::yield();
      if (last.load() != static_cast<std::uint64_t>(i)) {
        if (++r.lost >= 20) {
          fmt::print(stderr, "bench_security: 20 requests without a plan ({}); giving up\n",
                     keystore.empty() ? "plain" : "secure");
          break;
        }
        continue;
      }
      if (i >= kWarmup) r.one_way_us.push_back((at.load() - t0) / 2.0);
    }
  }
  kill(pong, SIGKILL);
  waitpid(pong, nullptr, 0);
  return r;
}

std::string MakeKeystore() {
  char tmpl[] = "/tmp/footfall_bench_security_XXXXXX";
  const char* d = mkdtemp(tmpl);
  if (d == nullptr) throw std::runtime_error("cannot make a scratch folder");
  const std::string ks = std::string(d) + "/keystore";
  const std::string cmd = FOOTFALL_SOURCE_DIR "/scripts/make_security_keys.sh " + ks + " >/dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("scripts/make_security_keys.sh failed");
  return ks;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "--pong") == 0) return Pong(std::strcmp(argv[2], "secure") == 0 ? argv[3] : "");
  const auto args = footfall::bench::ParseBenchArgs(
      argc, argv, "bench_security: discovery and request-to-plan latency with DDS Security against without");
  const std::string keystore = MakeKeystore();
  const int discoveries = args.quick ? 3 : 10, pings = args.quick ? 500 : 5000;
  footfall::bench::BenchReport report("bench_security (Fast DDS built-in PKI-DH, Access-Permissions, AES-GCM-GMAC)");
  const std::string disc_setting = fmt::format("two participants in one process, UDPv4 loopback, {} times", discoveries);
  report.Add("discovery_plain", DiscoveryTimes("", discoveries), "ms", disc_setting);
  report.Add("discovery_secure", DiscoveryTimes(keystore, discoveries), "ms", disc_setting + ", handshake included");
  report.AddRatio("discovery_secure_vs_plain", "discovery_secure", "discovery_plain");
  const std::string ping_setting =
      fmt::format("FootstepRequest -> FootstepPlan (4 steps), two processes, UDPv4 loopback, {} round trips", pings);
  const PingResult plain = Ping(argv[0], "", pings);
  const PingResult secure = Ping(argv[0], keystore, pings);
  report.Add("request_to_plan_plain", plain.one_way_us, "us", ping_setting + fmt::format(", {} lost", plain.lost));
  report.Add("request_to_plan_secure", secure.one_way_us, "us", ping_setting + fmt::format(", {} lost", secure.lost));
  report.AddRatio("request_to_plan_secure_vs_plain", "request_to_plan_secure", "request_to_plan_plain");
  return report.Finish(args);
}
