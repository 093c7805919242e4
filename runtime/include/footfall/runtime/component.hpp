// The unit of composition, like an rclcpp composable node: a name, parameters from the
// launch config, publishers, subscriptions, timers, periodic loops, a logger and a clock.
// A component creates all of these in its constructor; the container starts them when the
// whole graph has been built (OnStart), so nothing runs on a half-built graph.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "footfall/runtime/context.hpp"
#include "footfall/runtime/diagnostics.hpp"
#include "footfall/runtime/logger.hpp"
#include "footfall/runtime/parameters.hpp"
#include "footfall/runtime/periodic_loop.hpp"
#include "footfall/runtime/qos.hpp"
#include "footfall/runtime/timers.hpp"
#include "footfall/runtime/topic.hpp"

namespace footfall::runtime {

/// A partial QoS from the launch config: only the fields it names replace the code's.
struct QosOverride {
  std::optional<Reliability> reliability;
  std::optional<Durability> durability;
  std::optional<int> depth;
  std::optional<double> deadline_s;
  std::optional<double> liveliness_lease_s;
  std::optional<bool> cross_process;
  std::string where;  ///< config location, for errors
  QosProfile Apply(QosProfile q) const;
};

struct ComponentOptions {
  Context* context = nullptr;
  std::string name;                                ///< unique in the process
  ParameterSet parameters;
  std::map<std::string, std::string> remappings;   ///< topic -> topic, exact names
  std::map<std::string, QosOverride> qos_overrides; ///< by topic after remapping
};

class Component {
 public:
  explicit Component(const ComponentOptions& options);
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  /// Called once the whole graph is built: start loops here. Default: starts the loops
  /// created with create_loop().
  virtual void OnStart();
  /// Called before destruction: stop loops. Default: stops create_loop() loops.
  virtual void OnStop();

  const std::string& name() const { return name_; }
  const Logger& logger() const { return logger_; }
  Clock& clock() { return context_->clock(); }
  Time now() { return context_->clock().Now(); }
  Context& context() { return *context_; }
  const ParameterSet& parameters() const { return parameters_; }

  /// The effective value of parameter `name` (see ParameterSet::Get).
  template <class T>
  T declare_parameter(const std::string& name, const T& default_value,
                      const ParameterDescriptor& descriptor = {}) {
    return parameters_.Get<T>(name_, name, default_value, descriptor);
  }

  /// The topic name after this component's remappings.
  std::string ResolveTopic(const std::string& topic) const;

  /// How a publisher's samples reach other processes.
  enum class DdsSend {
    kOnPublishThread,  ///< Publish() serialises and sends (the default)
    kOffThread,        ///< a sender thread of the topic's does (and feeds queued in-process
                       ///< subscriptions when free-running): for real-time publishers
  };
  template <class T>
  std::shared_ptr<Publisher<T>> create_publisher(const std::string& topic, QosProfile qos,
                                                 std::size_t pool_size = 4,
                                                 DdsSend dds_send = DdsSend::kOnPublishThread) {
    const std::string resolved = ResolveTopic(topic);
    qos = EffectiveQos(resolved, qos);
    auto& entry = context_->GetTopic<T>(resolved);
    // Free-running (threaded executor): the sender thread feeds queued subscriptions too.
    entry.EnsureWriter(qos, dds_send == DdsSend::kOffThread, !context_->executor().manual());
    return std::make_shared<Publisher<T>>(&entry, qos, pool_size);
  }

  template <class T>
  std::shared_ptr<Subscription<T>> create_subscription(
      const std::string& topic, QosProfile qos,
      std::function<void(const std::shared_ptr<const T>&)> callback,
      SubscriptionOptions options = {}) {
    return Subscribe<T>(topic, qos, std::move(callback), options);
  }
  /// The same, with the sample's MessageInfo (writer GUID, source and reception time).
  template <class T>
  std::shared_ptr<Subscription<T>> create_subscription(
      const std::string& topic, QosProfile qos,
      std::function<void(const std::shared_ptr<const T>&, const MessageInfo&)> callback,
      SubscriptionOptions options = {}) {
    return Subscribe<T>(topic, qos, std::move(callback), options);
  }

 private:
  template <class T, class Callback>
  std::shared_ptr<Subscription<T>> Subscribe(const std::string& topic, QosProfile qos, Callback callback,
                                             SubscriptionOptions options) {
    const std::string resolved = ResolveTopic(topic);
    qos = EffectiveQos(resolved, qos);
    auto& entry = context_->GetTopic<T>(resolved);
    auto core = std::make_shared<SubscriptionCore<T>>(resolved, std::move(callback),
                                                      options.delivery, qos.depth, strand_);
    entry.Add(core, qos.durability);
    entry.EnsureReader(qos);
    return std::make_shared<Subscription<T>>(&entry, std::move(core), qos);
  }

 public:

  /// A timer on the component's clock (simulated or wall); callbacks run on its strand.
  std::unique_ptr<Timer> create_timer(double period_s, std::function<void()> callback);
  /// A timer on the wall clock, whatever the component's clock.
  std::unique_ptr<Timer> create_wall_timer(double period_s, std::function<void()> callback);

  /// A periodic loop on the component's clock (own thread on wall time). Owned by the
  /// component, started at OnStart(); its statistics are reported with the context's.
  PeriodicLoop* create_loop(const std::string& name, double period_s, PeriodicLoop::TickFn tick,
                            RealtimeOptions options = {});
  /// A periodic loop on the wall clock whatever the component's clock: for the component
  /// that drives simulated time (the simulator in real time).
  PeriodicLoop* create_wall_loop(const std::string& name, double period_s, PeriodicLoop::TickFn tick,
                                 RealtimeOptions options = {});

  /// Runs `callback(from, to)` on this component's strand when simulated time restarts:
  /// the clock's source restarted (another host's simulator came back from zero; ROS's
  /// time-reset jump). A component that holds state stamped in simulated time (pose
  /// buffers, the newest stamp seen, a plan in progress) drops it there, so it serves the
  /// new timeline at once instead of refusing it as "older than the last". Never called on
  /// wall time. Destroying the handle unregisters it: no call runs or starts after that.
  class ClockResetHandle;
  std::unique_ptr<ClockResetHandle> on_clock_reset(std::function<void(Time from, Time to)> callback);

  /// Posts `task` to this component's strand (runs after its queued callbacks).
  void Post(std::function<void()> task) { strand_->Post(std::move(task)); }

  /// What this component refused and why, on /diagnostics every second of its clock
  /// (diagnostics.hpp). Created at the first call, from any thread: call it in the
  /// constructor so the status is published from the start.
  Diagnostics& diagnostics();

 protected:
  std::shared_ptr<Strand> strand_;

 private:
  PeriodicLoop* AddLoop(const std::string& name, double period_s, PeriodicLoop::TickFn tick,
                        RealtimeOptions options, Clock* clock);
  QosProfile EffectiveQos(const std::string& resolved, const QosProfile& code_qos) const;

  Context* context_;
  std::string name_;
  Logger logger_;
  ParameterSet parameters_;
  std::map<std::string, std::string> remappings_;
  std::map<std::string, QosOverride> qos_overrides_;
  std::vector<std::unique_ptr<PeriodicLoop>> loops_;
  std::once_flag diagnostics_once_;
  std::unique_ptr<Diagnostics> diagnostics_;
};

class Component::ClockResetHandle {
 public:
  struct State {
    std::function<void(Time, Time)> fn;
    CallGate gate;
  };
  ClockResetHandle(SimClock* clock, int id, std::shared_ptr<State> state)
      : clock_(clock), id_(id), state_(std::move(state)) {}
  ~ClockResetHandle();
  ClockResetHandle(const ClockResetHandle&) = delete;
  ClockResetHandle& operator=(const ClockResetHandle&) = delete;

 private:
  SimClock* clock_;
  int id_;
  std::shared_ptr<State> state_;
};

}  // namespace footfall::runtime
