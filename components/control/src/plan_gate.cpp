#include "footfall/control/plan_gate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace footfall::control {

const char* WriterId::Format(char (&buf)[48]) const {
  // 12 bytes of GUID prefix, then the 4-byte entity id, as Fast DDS prints them.
  int n = 0;
  for (int i = 0; i < 16 && n < 47; ++i) {
    n += std::snprintf(buf + n, sizeof(buf) - static_cast<std::size_t>(n), i == 11 ? "%02x|" : (i == 15 ? "%02x" : "%02x."),
                       bytes[static_cast<std::size_t>(i)]);
  }
  return buf;
}

std::string PlanGateOptions::Validate() const {
  std::ostringstream s;
  if (!(std::isfinite(max_plan_age_s) && max_plan_age_s > 0.0))
    s << "PlanGateOptions.max_plan_age_s must be > 0, got " << max_plan_age_s;
  else if (!(std::isfinite(max_future_s) && max_future_s >= 0.0))
    s << "PlanGateOptions.max_future_s must be >= 0, got " << max_future_s;
  else if (!(std::isfinite(max_map_age_s) && max_map_age_s > 0.0))
    s << "PlanGateOptions.max_map_age_s must be > 0, got " << max_map_age_s;
  else if (!(std::isfinite(rebind_after_s) && rebind_after_s > 0.0))
    s << "PlanGateOptions.rebind_after_s must be > 0, got " << rebind_after_s;
  return s.str();
}

PlanGate::PlanGate(const PlanGateOptions& options) : options_(options) {
  const std::string e = options_.Validate();
  if (!e.empty()) throw std::invalid_argument(e);
}

void PlanGate::Reset() {
  const PlanGateOptions o = options_;
  *this = PlanGate(o);
}

void PlanGate::NoteRequest(std::uint32_t seq, double made_at_s) {
  if (seq <= newest_request_) return;
  request_time_[seq % request_time_.size()] = made_at_s;
  newest_request_ = seq;
}

double PlanGate::silence_s(double now_s) const {
  if (!bound_) return std::numeric_limits<double>::infinity();
  if (heard_seq_ >= newest_request_) return 0.0;
  // The first request it has not answered; when that is older than the kept times, the
  // oldest kept (the silence is then longer still).
  const auto kept = static_cast<std::uint32_t>(request_time_.size());
  std::uint32_t first = heard_seq_ + 1;
  if (newest_request_ - first >= kept) first = newest_request_ - (kept - 1);
  return now_s - request_time_[first % kept];
}

void PlanGate::Heard(std::uint32_t request_seq) {
  if (request_seq > heard_seq_) heard_seq_ = std::min(request_seq, newest_request_);
}

GateResult PlanGate::Check(const PlanHeader& h, double now_s) {
  GateResult r;
  auto refuse = [&r](GateResult::Verdict v, const ChangeResult& why) {
    r.verdict = v;
    r.why = why;
    return r;
  };
  // 1. One planner.
  if (!bound_) {
    // Only a first answer (revision 0) binds: a revision changes a plan this writer never
    // gave the controller (a forger copying the live request with revision + 1).
    if (h.revision != 0) {
      char theirs[48];
      return refuse(GateResult::kRefuse,
                    ChangeResult::Refuse("plan for request %u revision %u from writer %s: no planner is bound, and only a "
                                         "first answer (revision 0) binds one",
                                         h.request_seq, h.revision, h.writer.Format(theirs)));
    }
    r.first_bind = true;
  } else if (h.writer != planner_) {
    // Another writer takes over only from a silent planner, with an OK first answer to
    // the newest request (not a revision, not a replay of an old answer).
    if (h.ok && h.revision == 0 && h.request_seq == newest_request_ && silence_s(now_s) > options_.rebind_after_s) {
      r.rebound = true;
    } else {
      ++foreign_plans_;
      last_foreign_ = h.writer;
      r.foreign = true;
      char mine[48], theirs[48];
      return refuse(GateResult::kRefuse,
                    ChangeResult::Refuse("plan for request %u from writer %s: requests are answered by writer %s "
                                         "(a second planner on the plan topic is a configuration error)",
                                         h.request_seq, h.writer.Format(theirs), planner_.Format(mine)));
    }
  }
  // A refused or ignored answer of the bound planner still shows it is alive.
  if (bound_ && h.writer == planner_) Heard(h.request_seq);
  // 2. Only answers to requests that were made.
  if (h.request_seq == 0 || h.request_seq > newest_request_)
    return refuse(GateResult::kRefuse, ChangeResult::Refuse("plan answers request %u, which was never made (newest request %u)",
                                                            h.request_seq, newest_request_));
  // 3. In order. A new planner restarts its revisions, so order is kept per binding.
  if (answered_ && !r.rebound && !r.first_bind) {
    if (h.request_seq < newest_seq_)
      return refuse(GateResult::kIgnore, ChangeResult::Refuse("late plan for request %u: request %u is answered already",
                                                              h.request_seq, newest_seq_));
    if (h.request_seq == newest_seq_ && h.revision <= newest_revision_)
      return refuse(GateResult::kIgnore,
                    ChangeResult::Refuse("plan for request %u revision %u is not newer than revision %u (duplicate or out of order)",
                                         h.request_seq, h.revision, newest_revision_));
  }
  // 4. Fresh.
  if (!std::isfinite(h.stamp_s) || now_s - h.stamp_s > options_.max_plan_age_s)
    return refuse(GateResult::kRefuse, ChangeResult::Refuse("stale plan for request %u: stamped %.3f s ago (limit %.3f s)",
                                                            h.request_seq, now_s - h.stamp_s, options_.max_plan_age_s));
  if (h.stamp_s - now_s > options_.max_future_s)
    return refuse(GateResult::kRefuse,
                  ChangeResult::Refuse("plan for request %u stamped %.3f s in the future (limit %.3f s): the hosts' clocks disagree",
                                       h.request_seq, h.stamp_s - now_s, options_.max_future_s));
  if (h.ok && (!std::isfinite(h.map_stamp_s) || now_s - h.map_stamp_s > options_.max_map_age_s))
    return refuse(GateResult::kRefuse, ChangeResult::Refuse("plan for request %u was built on a map %.3f s old (limit %.3f s)",
                                                            h.request_seq, now_s - h.map_stamp_s, options_.max_map_age_s));
  return r;
}

void PlanGate::Commit(const PlanHeader& h, double now_s) {
  // This writer is the planner, and this is the newest answer.
  if (!bound_ || h.writer != planner_) answered_ = false;  // a new planner: order starts anew
  if (!bound_ || h.writer != planner_) heard_seq_ = 0;
  bound_ = true;
  planner_ = h.writer;
  Heard(h.request_seq);
  if (answered_ && (h.request_seq < newest_seq_ || (h.request_seq == newest_seq_ && h.revision <= newest_revision_))) return;
  answered_ = true;
  newest_seq_ = h.request_seq;
  newest_revision_ = h.revision;
}

}  // namespace footfall::control
