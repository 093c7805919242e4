#include "footfall/runtime/component.hpp"

#include <fmt/format.h>

namespace footfall::runtime {

QosProfile QosOverride::Apply(QosProfile q) const {
  if (reliability) q.reliability = *reliability;
  if (durability) q.durability = *durability;
  if (depth) q.depth = *depth;
  if (deadline_s) q.deadline_s = *deadline_s;
  if (liveliness_lease_s) q.liveliness_lease_s = *liveliness_lease_s;
  if (cross_process) q.cross_process = *cross_process;
  return q;
}

Component::Component(const ComponentOptions& options)
    : context_(options.context),
      name_(options.name),
      logger_(GetLogger(options.name.empty() ? "component" : options.name)),
      parameters_(options.parameters),
      remappings_(options.remappings),
      qos_overrides_(options.qos_overrides) {
  if (context_ == nullptr)
    throw std::invalid_argument("component '" + name_ + "': ComponentOptions.context is null");
  if (name_.empty()) throw std::invalid_argument("component: ComponentOptions.name is empty");
  strand_ = context_->executor().CreateStrand(name_);
}

Component::~Component() {
  for (auto& l : loops_) {
    l->Stop();
    context_->UnregisterLoop(l.get());
  }
}

void Component::OnStart() {
  for (auto& l : loops_) l->Start();
}

void Component::OnStop() {
  for (auto& l : loops_) {
    l->Stop();
  }
}

std::string Component::ResolveTopic(const std::string& topic) const {
  auto it = remappings_.find(topic);
  return it == remappings_.end() ? topic : it->second;
}

QosProfile Component::EffectiveQos(const std::string& resolved, const QosProfile& code_qos) const {
  QosProfile q = code_qos;
  auto it = qos_overrides_.find(resolved);
  if (it != qos_overrides_.end()) q = it->second.Apply(q);
  if (auto err = q.Validate(); !err.empty())
    throw std::invalid_argument(fmt::format("component '{}': topic '{}': QoS {}{}", name_, resolved,
                                            err, it != qos_overrides_.end() ? " (" + it->second.where + ")" : ""));
  return q;
}

std::unique_ptr<Timer> Component::create_timer(double period_s, std::function<void()> callback) {
  if (!(period_s > 0))
    throw std::invalid_argument(fmt::format("component '{}': timer period must be > 0 s, got {}", name_, period_s));
  return context_->timers().Create(context_->clock().type(), SecondsToNs(period_s), strand_,
                                   std::move(callback));
}

std::unique_ptr<Timer> Component::create_wall_timer(double period_s, std::function<void()> callback) {
  if (!(period_s > 0))
    throw std::invalid_argument(fmt::format("component '{}': timer period must be > 0 s, got {}", name_, period_s));
  return context_->timers().Create(ClockType::kWall, SecondsToNs(period_s), strand_, std::move(callback));
}

std::unique_ptr<Component::ClockResetHandle> Component::on_clock_reset(
    std::function<void(Time from, Time to)> callback) {
  auto state = std::make_shared<ClockResetHandle::State>();
  state->fn = std::move(callback);
  SimClock* sim = context_->sim_clock();
  if (sim == nullptr) return std::make_unique<ClockResetHandle>(nullptr, -1, std::move(state));
  std::weak_ptr<ClockResetHandle::State> weak = state;
  std::shared_ptr<Strand> strand = strand_;
  // On the clock's thread: post to the strand, so the callback is ordered with the
  // component's other callbacks and never races them.
  const int id = sim->AddResetObserver([weak, strand](Time from, Time to) {
    strand->Post([weak, from, to] {
      const auto st = weak.lock();
      if (!st) return;
      CallGate::Scope call(st->gate);
      if (call) st->fn(from, to);
    });
  });
  return std::make_unique<ClockResetHandle>(sim, id, std::move(state));
}

Component::ClockResetHandle::~ClockResetHandle() {
  if (clock_ != nullptr) clock_->RemoveResetObserver(id_);
  state_->gate.Close();  // a posted call in flight finishes first
}

Diagnostics& Component::diagnostics() {
  std::call_once(diagnostics_once_, [this] { diagnostics_ = Diagnostics::ForComponent(*this); });
  return *diagnostics_;
}

PeriodicLoop* Component::create_loop(const std::string& name, double period_s,
                                     PeriodicLoop::TickFn tick, RealtimeOptions options) {
  return AddLoop(name, period_s, std::move(tick), options, &context_->clock());
}

PeriodicLoop* Component::create_wall_loop(const std::string& name, double period_s,
                                          PeriodicLoop::TickFn tick, RealtimeOptions options) {
  return AddLoop(name, period_s, std::move(tick), options, &context_->wall_clock());
}

PeriodicLoop* Component::AddLoop(const std::string& name, double period_s, PeriodicLoop::TickFn tick,
                                 RealtimeOptions options, Clock* clock) {
  if (!(period_s > 0))
    throw std::invalid_argument(fmt::format("component '{}': loop '{}' period must be > 0 s, got {}",
                                            name_, name, period_s));
  loops_.push_back(std::make_unique<PeriodicLoop>(name_ + "." + name, SecondsToNs(period_s),
                                                  std::move(tick), clock, options));
  context_->RegisterLoop(loops_.back().get());
  return loops_.back().get();
}

}  // namespace footfall::runtime
