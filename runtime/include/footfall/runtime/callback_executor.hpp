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

/// A serial queue of tasks, one per component.
class Strand : public std::enable_shared_from_this<Strand> {
 public:
  using Task = std::function<void()>;

  const std::string& name() const { return name_; }
  /// Queues `task`; it runs after every task posted before it on this strand.
  void Post(Task task);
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
  std::mutex mutex_;
  std::deque<Task> tasks_;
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
  std::deque<std::shared_ptr<Strand>> ready_;
  std::vector<std::thread> workers_;
  bool running_ = false;
  bool stopping_ = false;
};

}  // namespace footfall::runtime
