// Sees every message a lock-step graph publishes, from inside its process: one inline
// subscription per topic of the graph's Context, so each sample reaches the tap in the
// publisher's thread before Publish() returns, in exactly the order the graph published
// (a lock-step graph runs on one thread), none lost, at the simulated time it was
// published. The tap hands each sample on as the CDR bytes DDS would have sent, with the
// name of the component that published it (the strand whose task was running; "" for the
// lock-step driver itself, the robot's physics step).
//
// Why not DDS: over DDS a faster-than-real-time run loses best-effort samples (depth
// images), and samples sent from a topic's sender thread (the controller's requests) reach
// a recorder in another order than they were published. A lock-step replay needs both
// exact (docs/recording.md, "Lock-step replay").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "footfall/bag/raw_dds.hpp"
#include "footfall/runtime/component.hpp"

namespace footfall::bag {

struct TappedSample {
  const std::string& topic;
  const std::string& dds_type;
  const std::string& publisher;  ///< component name, "" outside any component's strand
  runtime::Time time;            ///< the graph's clock when it was published
  bool latched;                  ///< delivered at attach time: a latched sample published before the tap
  const RawSample& cdr;
};

class GraphTap : public runtime::Component {
 public:
  using Sink = std::function<void(const TappedSample&)>;
  /// Taps every topic `context` has now that `want(topic)` accepts (null: all). Topics
  /// made later are not seen. `sink` runs on the publishing thread; it must not publish.
  GraphTap(runtime::Context* context, const std::string& name, Sink sink,
           std::function<bool(const std::string&)> want = nullptr);
  ~GraphTap() override;

  const std::vector<std::string>& topics() const { return topics_; }
  /// Samples whose type support refused to serialise them (never expected; counted).
  std::uint64_t serialize_failures() const { return failures_; }

 private:
  template <class T>
  void Tap(const std::string& topic, const std::string& dds_type);

  Sink sink_;
  std::vector<std::string> topics_;
  std::vector<std::shared_ptr<void>> subscriptions_;
  bool attaching_ = true;
  std::uint64_t failures_ = 0;
  RawSample scratch_;
};

}  // namespace footfall::bag
