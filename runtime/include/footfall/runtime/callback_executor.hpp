// The callback executor: a small thread pool running the callbacks of components. Each
// component gets a Strand, so its own callbacks never run concurrently (rclcpp's
// mutually exclusive callback group) and component code needs no locks of its own.
//
// With zero threads the executor is manual: a driver (the lock-step scenario runner)
// calls RunUntilIdle(), and every callback runs on the driver's thread in FIFO order,
// which makes whole-graph runs reproducible.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace footfall::runtime {

class CallbackExecutor;

namespace detail {
/// A FIFO on a ring buffer that allocates only when it grows past its largest size so far
/// (std::deque allocates and frees a block every few hundred bytes of traffic), so the
/// queues of a steady tick stop allocating after the first ticks.
template <class T>
class RingQueue {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void push_back(T v) {
    if (size_ == buf_.size()) Grow();
    buf_[(head_ + size_) % buf_.size()] = std::move(v);
    ++size_;
  }
  /// @pre !empty()
  T pop_front() {
    T v = std::move(buf_[head_]);
    buf_[head_] = T();  // release what the slot held now, not when it is reused
    head_ = (head_ + 1) % buf_.size();
    --size_;
    return v;
  }
  void clear() {
    while (!empty()) pop_front();
  }

 private:
  void Grow() {
    std::vector<T> next(buf_.empty() ? 16 : buf_.size() * 2);
    for (std::size_t i = 0; i < size_; ++i) next[i] = std::move(buf_[(head_ + i) % buf_.size()]);
    buf_.swap(next);
    head_ = 0;
  }
  std::vector<T> buf_;
  std::size_t head_ = 0, size_ = 0;
};
}  // namespace detail

/// Work a strand can run without a std::function per post: Strand::Post(weak_ptr) queues
/// a reference (no allocation) and calls RunOnStrand() if the object still lives.
class StrandRunnable {
 public:
  virtual ~StrandRunnable() = default;
  virtual void RunOnStrand() = 0;
};

/// A serial queue of tasks, one per component.
class Strand : public std::enable_shared_from_this<Strand> {
 public:
  using Task = std::function<void()>;

  const std::string& name() const { return name_; }
  /// Queues `task`; it runs after every task posted before it on this strand.
  void Post(Task task);
  /// Queues `runnable->RunOnStrand()` in the same order (skipped if it is gone by then).
  /// Allocation-free once the queue has reached its working size: timers use it.
  void Post(std::weak_ptr<StrandRunnable> runnable);
  /// Tasks that threw (the exception is logged with the strand's name).
  std::uint64_t failures() const { return failures_.load(); }
  /// The strand whose task is running on the calling thread; null outside strand tasks.
  static Strand* Current();

 private:
  friend class CallbackExecutor;
  Strand(CallbackExecutor* executor, std::string name) : executor_(executor), name_(std::move(name)) {}
  /// Runs up to `budget` tasks; true if more remain.
  bool RunSome(int budget);

  CallbackExecutor* executor_;
  std::string name_;
  struct Entry {
    Task task;                               // either a task
    std::weak_ptr<StrandRunnable> runnable;  // or a runnable
  };
  void Push(Entry e);

  std::mutex mutex_;
  detail::RingQueue<Entry> tasks_;
  bool scheduled_ = false;
  std::atomic<std::uint64_t> failures_{0};
};

class CallbackExecutor {
 public:
  /// `threads` = 0: manual mode (RunUntilIdle). Threads start at Start().
  explicit CallbackExecutor(int threads);
  ~CallbackExecutor();
  CallbackExecutor(const CallbackExecutor&) = delete;
  CallbackExecutor& operator=(const CallbackExecutor&) = delete;

  std::shared_ptr<Strand> CreateStrand(const std::string& name);

  void Start();
  /// Stops the threads after the tasks they are running; queued tasks are dropped.
  void Stop();
  int threads() const { return threads_; }
  bool manual() const { return threads_ == 0; }

  /// Manual mode: runs queued tasks (and those they post) until none is left or
  /// `max_tasks` ran. Returns how many ran. Also usable in threaded mode from a test.
  std::size_t RunUntilIdle(std::size_t max_tasks = SIZE_MAX);

 private:
  friend class Strand;
  void Schedule(std::shared_ptr<Strand> strand);
  void WorkerLoop();

  const int threads_;
  std::mutex mutex_;
  std::condition_variable ready_cv_;
  detail::RingQueue<std::shared_ptr<Strand>> ready_;
  std::vector<std::thread> workers_;
  bool running_ = false;
  bool stopping_ = false;
};

}  // namespace footfall::runtime
