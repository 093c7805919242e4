// The executed footsteps of a run, from the simulator's truth: a touchdown is a foot
// starting to touch terrain (allowed or forbidden) after at least `min_air_s` in the air.
// For the scenario report's step count and its top-down picture of executed footsteps.
#pragma once

#include <vector>

#include "footfall/sim/robot_io.hpp"

namespace footfall::sim {

struct Touchdown {
  double time_s = 0.0;
  int side = 0;            ///< 0 left, 1 right
  Eigen::Vector3d sole = Eigen::Vector3d::Zero();  ///< sole centre at touchdown, world, m
  double yaw = 0.0;        ///< foot yaw at touchdown, rad
  int box = -1;            ///< world box index touched (-1 if only forbidden ground)
  bool forbidden = false;  ///< it landed on forbidden ground
};

class TouchdownRecorder {
 public:
  /// `min_air_s`: shorter losses of contact (chatter, a rocking foot) are not steps.
  explicit TouchdownRecorder(double min_air_s = 0.05) : min_air_s_(min_air_s) {
    touchdowns_.reserve(256);
  }

  /// Feed every sample (after SimRobot::Step()). Allocates only past 256 touchdowns.
  void Update(double time_s, const GroundTruth& truth, const ContactState& contacts);

  const std::vector<Touchdown>& touchdowns() const { return touchdowns_; }
  /// Touchdowns so far (the report's `steps`).
  int steps() const { return static_cast<int>(touchdowns_.size()); }

 private:
  double min_air_s_;
  bool started_ = false;
  bool in_contact_[2] = {true, true};
  double lift_time_[2] = {0, 0};
  std::vector<Touchdown> touchdowns_;
};

}  // namespace footfall::sim
