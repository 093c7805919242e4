// A hand-composed graph for adapter tests: one in-process Context (no DDS, manual
// executor, simulated clock driven by the test), the component families' libraries
// loaded from the build tree, a probe component that publishes crafted messages and
// captures what comes out, and a log capture on a component's logger so a test can
// check that a refusal was said, not only done.
#pragma once

#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "footfall/runtime/component.hpp"
#include "footfall/runtime/component_registry.hpp"
#include "footfall_msgs/types.hpp"

namespace footfall::components_test {

using runtime::QosProfile;

inline runtime::ContextOptions LockStepOptions() {
  runtime::ContextOptions o;
  o.enable_dds = false;
  o.executor_threads = 0;  // manual: RunUntilIdle
  o.clock = runtime::ClockType::kSimulated;
  o.follow_clock_topic = false;  // the test (or the robot) advances the clock
  return o;
}

/// What a component wrote to its logger (message text only), newest last.
class LogCapture {
 public:
  explicit LogCapture(const runtime::Logger& logger) : logger_(logger) {
    sink_ = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(256);
    sink_->set_pattern("%v");
    logger_->sinks().push_back(sink_);
  }
  ~LogCapture() {
    auto& s = logger_->sinks();
    for (auto it = s.begin(); it != s.end(); ++it)
      if (*it == sink_) {
        s.erase(it);
        break;
      }
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  std::vector<std::string> Lines() const { return sink_->last_formatted(); }
  /// True when some line contains `text`.
  bool Contains(const std::string& text) const {
    for (const std::string& l : Lines())
      if (l.find(text) != std::string::npos) return true;
    return false;
  }
  std::string All() const {
    std::string out;
    for (const std::string& l : Lines()) out += l + "\n";
    return out;
  }

 private:
  runtime::Logger logger_;
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
};

/// Messages a probe subscription received, in order.
template <class T>
struct Inbox {
  std::vector<std::shared_ptr<const T>> messages;
  std::size_t size() const { return messages.size(); }
  bool empty() const { return messages.empty(); }
  const T& back() const { return *messages.back(); }
  void clear() { messages.clear(); }
};

class Graph {
 public:
  Graph() : ctx_(LockStepOptions()) {
    for (const char* lib : {"footfall_sim_components", "footfall_mapping_components", "footfall_planning_components",
                            "footfall_control_components"})
      runtime::LoadComponentLibrary(lib, {FOOTFALL_BINARY_DIR "/lib"});
    runtime::ComponentOptions o;
    o.context = &ctx_;
    o.name = "probe";
    probe_ = std::make_unique<runtime::Component>(o);
  }
  ~Graph() {
    for (auto& c : components_) c->OnStop();
    components_.clear();  // before the context they use
    subs_.clear();
    pubs_.clear();
    probe_.reset();
  }

  runtime::Context& ctx() { return ctx_; }

  /// Creates the registered component `plugin` named `name` with `params`.
  runtime::Component& Add(const std::string& plugin, const std::string& name,
                          const std::map<std::string, runtime::ParameterValue>& params = {}) {
    runtime::ComponentOptions o;
    o.context = &ctx_;
    o.name = name;
    for (const auto& [k, v] : params) o.parameters.Set(k, v, "test");
    components_.push_back(runtime::ComponentRegistry::Instance().Create(plugin, o));
    return *components_.back();
  }

  /// Starts the context and every component (loops, timers), as the container does.
  void Start() {
    ctx_.Start();
    for (auto& c : components_) c->OnStart();
  }

  template <class T>
  runtime::Publisher<T>& Pub(const std::string& topic, QosProfile qos) {
    auto p = probe_->create_publisher<T>(topic, qos);
    pubs_.push_back(p);
    return *p;
  }

  template <class T>
  void Publish(runtime::Publisher<T>& pub, const T& msg) {
    pub.Publish(std::make_shared<const T>(msg));
  }

  template <class T>
  Inbox<T>& Capture(const std::string& topic, QosProfile qos) {
    auto inbox = std::make_shared<Inbox<T>>();
    auto sub = probe_->create_subscription<T>(topic, qos, [box = inbox.get()](const std::shared_ptr<const T>& m) {
      box->messages.push_back(m);
    });
    subs_.push_back(sub);
    subs_.push_back(inbox);
    return *inbox;
  }

  /// Runs every queued callback.
  void Spin() { ctx_.executor().RunUntilIdle(); }

  /// Moves simulated time to `t_s` (timers due fire) and runs the callbacks.
  void AdvanceTo(double t_s) {
    ctx_.sim_clock()->Advance(runtime::Time::FromSeconds(t_s));
    Spin();
  }

 private:
  runtime::Context ctx_;
  std::unique_ptr<runtime::Component> probe_;
  std::vector<std::unique_ptr<runtime::Component>> components_;
  std::vector<std::shared_ptr<void>> pubs_, subs_;
};

}  // namespace footfall::components_test
