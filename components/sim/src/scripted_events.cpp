#include "footfall/sim/scripted_events.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace footfall::sim {

ScriptedEvents::ScriptedEvents(const Scenario& scenario) {
  for (const auto& e : scenario.events) {
    Active a;
    a.spec = e;
    a.box = scenario.FindBox(e.stone) + 1;  // world index: the floor is 0
    a.t0 = std::numeric_limits<double>::quiet_NaN();
    events_.push_back(a);
    if (std::find(moving_boxes_.begin(), moving_boxes_.end(), a.box) == moving_boxes_.end())
      moving_boxes_.push_back(a.box);
  }
}

void ScriptedEvents::Update(double t, const GaitInfo& gait) {
  for (auto& e : events_) {
    if (!std::isnan(e.t0)) continue;
    bool fire = false;
    if (e.spec.at_time_s) {
      fire = t >= *e.spec.at_time_s;
    } else if (gait.step >= 0) {
      const GaitTrigger& g = *e.spec.at_gait;
      const GaitPhase phase = g.phase == "swing" ? GaitPhase::kSwing : GaitPhase::kDoubleSupport;
      fire = gait.step > g.step ||
             (gait.step == g.step && gait.phase == phase && gait.fraction >= g.fraction);
    }
    if (fire) {
      e.t0 = t;
      ++fired_;
    }
  }
}

Eigen::Vector3d ScriptedEvents::Offset(int box, double t) const {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (const auto& e : events_) {
    if (e.box != box || std::isnan(e.t0) || t < e.t0) continue;
    const double s = e.spec.over_s > 0 ? std::min(1.0, (t - e.t0) / e.spec.over_s) : 1.0;
    offset += s * e.spec.by;
  }
  return offset;
}

bool ScriptedEvents::pending(double t) const {
  for (const auto& e : events_)
    if (std::isnan(e.t0) || t < e.t0 + e.spec.over_s) return true;
  return false;
}

}  // namespace footfall::sim
