#include "footfall/runtime/callback_executor.hpp"

#include <chrono>
#include <exception>
#include <thread>

#include "footfall/runtime/call_gate.hpp"

#include "footfall/runtime/logger.hpp"

namespace footfall::runtime {

void Strand::Post(Task task) { Push(Entry{std::move(task), {}}); }

void Strand::Post(std::weak_ptr<StrandRunnable> runnable) { Push(Entry{Task(), std::move(runnable)}); }

void Strand::Push(Entry e) {
  std::lock_guard<std::mutex> lock(mutex_);
  tasks_.push_back(std::move(e));
  if (scheduled_) return;
  scheduled_ = true;
  // Into the ready queue before the lock goes: while scheduled_ is set the strand must be
  // there (or running). Scheduled after the unlock, another thread's post could see it set
  // while the ready queue was still empty, skip scheduling, and a lock-step driver's
  // RunUntilIdle() right after that post ran nothing: a late joiner of a latched topic got
  // no sample (1 in about 1,000 runs of the late-joiner test, release). Lock order: a
  // strand's mutex, then the executor's; nothing takes them the other way round.
  executor_->Schedule(shared_from_this());
}

namespace {
thread_local Strand* t_current_strand = nullptr;

/// Marks the calling thread as running `strand`'s task while it lives.
class CurrentStrandScope {
 public:
  explicit CurrentStrandScope(Strand* s) : prev_(t_current_strand) { t_current_strand = s; }
  ~CurrentStrandScope() { t_current_strand = prev_; }

 private:
  Strand* prev_;
};
}  // namespace

Strand* Strand::Current() { return t_current_strand; }

bool Strand::RunSome(int budget) {
  for (int i = 0; i < budget; ++i) {
    Entry e;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (tasks_.empty()) {
        scheduled_ = false;
        return false;
      }
      e = tasks_.pop_front();
    }
    CurrentStrandScope current(this);
    try {
      if (e.task) {
        e.task();
      } else if (auto r = e.runnable.lock()) {
        r->RunOnStrand();
      }
    } catch (const std::exception& e) {
      failures_.fetch_add(1);
      GetLogger("executor")->error("callback of '{}' threw: {}", name_, e.what());
    } catch (...) {
      failures_.fetch_add(1);
      GetLogger("executor")->error("callback of '{}' threw a non-std exception", name_);
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (tasks_.empty()) {
    scheduled_ = false;
    return false;
  }
  return true;
}

CallbackExecutor::CallbackExecutor(int threads) : threads_(threads < 0 ? 0 : threads) {}

CallbackExecutor::~CallbackExecutor() { Stop(); }

std::shared_ptr<Strand> CallbackExecutor::CreateStrand(const std::string& name) {
  return std::shared_ptr<Strand>(new Strand(this, name));
}

void CallbackExecutor::Start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_) return;
  running_ = true;
  stopping_ = false;
  for (int i = 0; i < threads_; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

void CallbackExecutor::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) return;
    stopping_ = true;
  }
  ready_cv_.notify_all();
  for (auto& t : workers_) t.join();
  workers_.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  running_ = false;
}

void CallbackExecutor::Schedule(std::shared_ptr<Strand> strand) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ready_.push_back(std::move(strand));
  }
  ready_cv_.notify_one();
}

void CallbackExecutor::WorkerLoop() {
  // A strand runs a few tasks per turn, then yields its place, so one busy component
  // cannot starve the others.
  constexpr int kBudget = 8;
  for (;;) {
    std::shared_ptr<Strand> strand;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_cv_.wait(lock, [&] { return stopping_ || !ready_.empty(); });
      if (stopping_) return;
      strand = ready_.pop_front();
    }
    if (strand->RunSome(kBudget)) Schedule(std::move(strand));
  }
}

std::size_t CallbackExecutor::RunUntilIdle(std::size_t max_tasks) {
  std::size_t ran = 0;
  while (ran < max_tasks) {
    std::shared_ptr<Strand> strand;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (ready_.empty()) break;
      strand = ready_.pop_front();
    }
    // One task per turn keeps the global order FIFO across strands.
    std::size_t before;
    {
      std::lock_guard<std::mutex> lock(strand->mutex_);
      before = strand->tasks_.size();
    }
    const bool more = strand->RunSome(1);
    ran += before > 0 ? 1 : 0;
    if (more) Schedule(std::move(strand));
  }
  return ran;
}

}  // namespace footfall::runtime

namespace footfall::runtime {

CallGate::Scope*& CallGate::Top() noexcept {
  thread_local Scope* top = nullptr;
  return top;
}

bool CallGate::InsideOnThisThread() const noexcept {
  for (const Scope* s = Top(); s != nullptr; s = s->prev_)
    if (&s->gate_ == this) return true;
  return false;
}

void CallGate::Close() noexcept {
  open_.store(false, std::memory_order_seq_cst);
  if (InsideOnThisThread()) return;  // waiting for ourselves would never end
  // Calls are short (callbacks, ticks): spin a little, then sleep between looks.
  for (int spins = 0; inside_.load(std::memory_order_seq_cst) != 0; ++spins) {
    if (spins < 64)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}

}  // namespace footfall::runtime
