// The scenario's scripted terrain events (DESIGN.md "Scenario files": `events`): each moves
// one stone by `by` metres, linearly over `over_s` seconds, once its trigger holds: a
// simulated time, or a gait moment {step, phase, fraction} the caller reports (the paper's
// Sec. VII second experiment pulls a stone ~8 cm by rope during the swing onto it).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "footfall/sim/robot_io.hpp"
#include "footfall/sim/scenario.hpp"

namespace footfall::sim {

class ScriptedEvents {
 public:
  /// Takes a validated scenario (every event names an existing stone). Boxes are named by
  /// their world index: 0 = the floor, i + 1 = scenario.terrain[i] (as ScenarioBoxes()).
  explicit ScriptedEvents(const Scenario& scenario);

  /// Fires events whose trigger holds at time `t` with `gait`; returns how many are firing
  /// or finished. A gait event fires when gait.step == step, the phase matches and
  /// gait.fraction >= fraction, or once gait.step has passed `step` (a late report).
  void Update(double t, const GaitInfo& gait);

  /// The displacement of box `box` (world index) at time t (zero before its events fire;
  /// several events on one stone add up).
  Eigen::Vector3d Offset(int box, double t) const;

  /// Boxes (world indices) that some event moves.
  const std::vector<int>& moving_boxes() const { return moving_boxes_; }
  int fired() const { return fired_; }
  /// Time event i fired, or NaN if it has not.
  double fired_at(int i) const { return events_[i].t0; }
  /// True while any event's motion is in progress or still to come.
  bool pending(double t) const;

 private:
  struct Active {
    ScenarioEvent spec;
    int box = -1;
    double t0 = 0;  // NaN until fired
  };
  std::vector<Active> events_;
  std::vector<int> moving_boxes_;
  int fired_ = 0;
};

}  // namespace footfall::sim
