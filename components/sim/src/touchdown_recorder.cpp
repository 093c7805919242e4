#include "footfall/sim/touchdown_recorder.hpp"

#include <cmath>

namespace footfall::sim {

void TouchdownRecorder::Update(double t, const GroundTruth& truth, const ContactState& c) {
  for (int side = 0; side < 2; ++side) {
    const bool contact = c.foot_on_terrain[side] || c.foot_on_forbidden[side];
    if (!started_) {
      in_contact_[side] = contact;  // the stance at the start is not a step
      lift_time_[side] = t;
      continue;
    }
    if (in_contact_[side] && !contact) lift_time_[side] = t;
    if (!in_contact_[side] && contact && t - lift_time_[side] >= min_air_s_) {
      const Eigen::Isometry3d& sole = side == 0 ? truth.left_sole : truth.right_sole;
      Touchdown d;
      d.time_s = t;
      d.side = side;
      d.sole = sole.translation();
      d.yaw = std::atan2(sole.linear()(1, 0), sole.linear()(0, 0));
      d.box = c.foot_box[side];
      d.forbidden = c.foot_on_forbidden[side];
      touchdowns_.push_back(d);
    }
    in_contact_[side] = contact;
  }
  started_ = true;
}

}  // namespace footfall::sim
