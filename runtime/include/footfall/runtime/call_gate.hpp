// A gate around the calls of one callback, so that whoever stops the callback (a
// subscription's destructor, Timer::Cancel, SimClock::RemoveObserver) knows when it is
// really stopped: after Close() returns no call runs in another thread and none starts.
// Close() from inside a call through the same gate (a callback that cancels itself)
// returns at once instead of waiting for itself.
//
// Entering costs two atomic read-modify-writes and a thread-local push; nothing allocates.
// The entry's increment and Close()'s store are sequentially consistent, so either the
// caller sees the gate closed or Close() sees the caller inside (Dekker's handshake); a
// release store against an acquire load would allow both to miss each other.
#pragma once

#include <atomic>

namespace footfall::runtime {

class CallGate {
 public:
  /// One call: construct, test, call if true. The calling thread counts as inside the
  /// gate until the Scope goes.
  class Scope {
   public:
    explicit Scope(CallGate& gate) noexcept : gate_(gate) {
      gate_.inside_.fetch_add(1, std::memory_order_seq_cst);
      entered_ = gate_.open_.load(std::memory_order_seq_cst);
      if (!entered_) {
        gate_.inside_.fetch_sub(1, std::memory_order_release);
        return;
      }
      Scope*& top = Top();
      prev_ = top;
      top = this;
    }
    ~Scope() {
      if (!entered_) return;
      Top() = prev_;
      gate_.inside_.fetch_sub(1, std::memory_order_release);  // the gate may go right after
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    explicit operator bool() const { return entered_; }

   private:
    friend class CallGate;
    CallGate& gate_;
    bool entered_ = false;
    Scope* prev_ = nullptr;
  };

  CallGate() = default;
  CallGate(const CallGate&) = delete;
  CallGate& operator=(const CallGate&) = delete;

  /// Closes the gate, then waits (without limit) until no other thread is inside. From
  /// inside a call through this gate it returns at once: calls already running in other
  /// threads may then still finish, but none starts. Idempotent.
  void Close() noexcept;
  bool open() const { return open_.load(std::memory_order_acquire); }
  /// True if the calling thread is inside a call through this gate.
  bool InsideOnThisThread() const noexcept;

 private:
  /// The innermost Scope of the calling thread (defined once, in the runtime library,
  /// so every component library shares it).
  static Scope*& Top() noexcept;

  std::atomic<bool> open_{true};
  std::atomic<int> inside_{0};
};

}  // namespace footfall::runtime
