// Two network namespaces joined by a veth pair: two hosts with their own network stacks on
// one machine (DEPENDENCY-NOTES: multicast discovery matches across the veth in 0 to 3 s).
// Root only; Available() is false (and says why) where namespaces cannot be made. The
// calling process can itself join host b (EnterB), as a program on that host would run:
// the scenario runner's two-host mode and the two-host tests both do.
#pragma once

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace footfall::sim {

class NetnsPair {
 public:
  /// `tag` keeps names unique per process; addresses 10.<net>.0.1 (a) and .2 (b).
  NetnsPair(const std::string& tag, int net) : a_("ffa" + tag), b_("ffb" + tag), va_("ffva" + tag), vb_("ffvb" + tag) {
    if (geteuid() != 0) {
      why_ = "needs root to create network namespaces";
      return;
    }
    if (Sh("ip netns add " + a_) != 0 || Sh("ip netns add " + b_) != 0) {
      why_ = "ip netns add failed";
      return;
    }
    const std::string na = "10." + std::to_string(net) + ".0.1/24", nb = "10." + std::to_string(net) + ".0.2/24";
    ok_ = Sh("ip link add " + va_ + " type veth peer name " + vb_) == 0 && Sh("ip link set " + va_ + " netns " + a_) == 0 &&
          Sh("ip link set " + vb_ + " netns " + b_) == 0 && Sh("ip -n " + a_ + " addr add " + na + " dev " + va_) == 0 &&
          Sh("ip -n " + b_ + " addr add " + nb + " dev " + vb_) == 0;
    for (const auto& [ns, dev] : {std::pair{a_, va_}, std::pair{b_, vb_}}) {
      ok_ = ok_ && Sh("ip -n " + ns + " link set lo up") == 0 && Sh("ip -n " + ns + " link set " + dev + " up") == 0;
      Sh("ip -n " + ns + " route add 224.0.0.0/4 dev " + dev);  // multicast discovery over the veth
    }
    if (!ok_) why_ = "setting up the veth pair failed";
  }
  ~NetnsPair() {
    Leave();
    Sh("ip netns del " + a_);
    Sh("ip netns del " + b_);
  }
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;

  bool Available() const { return ok_; }
  const std::string& why() const { return why_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

  /// Cuts (false) or restores (true) the link, from host a's side.
  bool SetLink(bool up) { return Sh("ip -n " + a_ + " link set " + va_ + (up ? " up" : " down")) == 0; }

  /// Moves the calling thread (and the threads it creates from now on) into namespace b.
  bool EnterB() {
    if (home_ < 0) home_ = open("/proc/self/ns/net", O_RDONLY);
    const int fd = open(("/var/run/netns/" + b_).c_str(), O_RDONLY);
    if (fd < 0) return false;
    const bool ok = setns(fd, CLONE_NEWNET) == 0;
    close(fd);
    return ok;
  }
  /// Back to the namespace the thread came from.
  void Leave() {
    if (home_ >= 0) {
      setns(home_, CLONE_NEWNET);
      close(home_);
      home_ = -1;
    }
  }

  static int Sh(const std::string& cmd) { return std::system((cmd + " > /dev/null 2>&1").c_str()); }

 private:
  std::string a_, b_, va_, vb_, why_;
  bool ok_ = false;
  int home_ = -1;
};

}  // namespace footfall::sim
