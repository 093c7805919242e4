// Which footstep plans the walking controller may act on (DESIGN.md, "The footstep
// protocol"). The controller asks one planner; anything else that publishes on the plan
// topic, answers out of order, repeats itself or speaks from the past is kept away from the
// Step Data Buffer here, before a plan can take a mailbox slot.
//
// The rules, in the order they are checked:
//   1. One planner. The first writer whose first answer (revision 0) passes binds; a plan
//      from any other writer is refused while the bound one is alive. Two planners on one
//      domain is a configuration error, reported, never a race the controller loses. The
//      bound planner is silent when it has left a request unanswered for rebind_after_s
//      (the vision host died and came back with a new identity): then another writer's OK
//      first answer (revision 0) to the newest request takes over. Time in which nothing
//      was asked is not silence: a second writer answering the first request after a
//      pause (standing, then walking) would otherwise win the binding (seen: a forger's
//      revision took over after 1.5 s without requests, and the robot fell).
//   2. Only answers to requests that were made: request_seq at most the newest request.
//   3. In order: an answer to an older request than the newest one answered, or a revision
//      not newer than the one held for that request, is ignored (late, duplicated or out of
//      order: DDS reliability and a restarted planner can both produce them).
//   4. Fresh: the plan's stamp is at most max_plan_age_s old and at most max_future_s ahead
//      of the controller's clock; an OK plan's map at most max_map_age_s old.
// The gate keeps no heap: the writer is a 16-byte GUID and reasons are fixed buffers.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "footfall/control/change_result.hpp"

namespace footfall::control {

/// A plan's sender: a DDS writer GUID, or an in-process publisher's GUID of the same form.
struct WriterId {
  std::array<std::uint8_t, 16> bytes{};
  bool operator==(const WriterId& o) const { return bytes == o.bytes; }
  bool operator!=(const WriterId& o) const { return bytes != o.bytes; }
  /// "01.0f.a3...", the form Fast DDS prints GUIDs in (prefix|entity), into buf.
  const char* Format(char (&buf)[48]) const;
};

struct PlanGateOptions {
  double max_plan_age_s = 0.5;   ///< a plan stamped longer ago than this is stale, s (> 0)
  double max_future_s = 0.05;    ///< a stamp this far ahead means the clocks disagree, s (>= 0)
  double max_map_age_s = 1.0;    ///< an OK plan built on an older map is refused, s (> 0)
  double rebind_after_s = 1.0;   ///< another writer may take over after this silence, s (> 0)
  /// Empty when valid, else the field and value.
  std::string Validate() const;
};

/// What the gate needs of a plan (footfall/msg/FootstepPlan.idl).
struct PlanHeader {
  std::uint32_t request_seq = 0;
  std::uint32_t revision = 0;
  bool ok = true;               ///< status OK (a refusal or "no plan" still shows liveness)
  WriterId writer;
  double stamp_s = 0.0;         ///< header stamp, controller clock, s
  double map_stamp_s = 0.0;     ///< stamp of the terrain map it was built on, s
};

/// The gate's answer. Ignored plans are not errors (late or duplicate); refused ones are.
struct GateResult {
  enum Verdict : std::uint8_t { kPass = 0, kIgnore = 1, kRefuse = 2 };
  Verdict verdict = kPass;
  ChangeResult why;             ///< reason when not passed
  bool rebound = false;         ///< this plan's writer took over from a silent one
  bool first_bind = false;      ///< this plan's writer is the first one seen
  bool foreign = false;         ///< refused for coming from a second writer
  explicit operator bool() const { return verdict == kPass; }
};

/// Not thread-safe: one thread (or one lock) calls everything.
class PlanGate {
 public:
  /// @throws std::invalid_argument naming the option when options.Validate() fails.
  explicit PlanGate(const PlanGateOptions& options = PlanGateOptions());

  /// The controller made request `seq` at controller time made_at_s (sequence numbers grow
  /// by one per request; noting the same or an older one again changes nothing).
  void NoteRequest(std::uint32_t seq, double made_at_s);
  /// The newest request noted.
  std::uint32_t newest_request() const { return newest_request_; }
  /// Checks `h` at controller time now_s. Changes nothing but the bound planner's
  /// liveness (any answer of it shows it is alive).
  GateResult Check(const PlanHeader& h, double now_s);
  /// Records a plan that passed Check and every other check: binds its writer, and it is
  /// now the newest answer. A plan refused later (bad content) never advances the order.
  void Commit(const PlanHeader& h, double now_s);
  /// Check, then Commit when it passes.
  GateResult Admit(const PlanHeader& h, double now_s) {
    GateResult r = Check(h, now_s);
    if (r) Commit(h, now_s);
    return r;
  }
  /// Back to no binding and no history (a controller reset).
  void Reset();

  bool bound() const { return bound_; }
  const WriterId& planner() const { return planner_; }
  /// How long the bound planner has left a request unanswered, s: 0 when it has answered
  /// every request made, infinity before a planner is bound.
  double silence_s(double now_s) const;
  /// Plans refused for coming from a writer other than the bound planner.
  std::uint32_t foreign_plans() const { return foreign_plans_; }
  /// The last foreign writer seen (for "two planners" reports).
  const WriterId& last_foreign() const { return last_foreign_; }
  const PlanGateOptions& options() const { return options_; }

 private:
  PlanGateOptions options_;
  bool bound_ = false;
  WriterId planner_;
  std::uint32_t newest_request_ = 0;
  // The bound planner's newest answer's request, and when the request after it was made.
  std::uint32_t heard_seq_ = 0;
  std::array<double, 8> request_time_{};  // by seq % 8
  void Heard(std::uint32_t request_seq);
  bool answered_ = false;
  std::uint32_t newest_seq_ = 0, newest_revision_ = 0;
  std::uint32_t foreign_plans_ = 0;
  WriterId last_foreign_;
};

}  // namespace footfall::control
