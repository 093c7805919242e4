#include "footfall/control/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace footfall::control {

std::string SwingOptions::Validate() const {
  std::ostringstream s;
  if (!(horizontal_begin >= 0.0 && horizontal_begin < horizontal_end && horizontal_end <= 1.0))
    s << "SwingOptions: need 0 <= horizontal_begin < horizontal_end <= 1, got " << horizontal_begin
      << ", " << horizontal_end;
  else if (!(apex_fraction > 0.0 && apex_fraction < 1.0))
    s << "SwingOptions.apex_fraction must be in (0, 1), got " << apex_fraction;
  else if (!(min_retarget_time_s > 0.0 && min_retarget_time_s < 1.0))
    s << "SwingOptions.min_retarget_time_s must be in (0, 1) s, got " << min_retarget_time_s;
  return s.str();
}

SwingTrajectory::SwingTrajectory(const SwingOptions& options) : options_(options) {}

double SwingTrajectory::Apex(const FootPose& to, double swing_height, double terrain_max_z) const {
  double top = std::max(from_.position.z(), to.position.z());
  if (std::isfinite(terrain_max_z)) top = std::max(top, terrain_max_z);
  return top + swing_height;
}

void SwingTrajectory::Start(const FootPose& from, const FootPose& to, double t_start,
                            double duration, double swing_height, double terrain_max_z) {
  from_ = from;
  to_ = to;
  t_start_ = t_start;
  duration_ = duration;
  apex_ = Apex(to, swing_height, terrain_max_z);
  swing_height_ = swing_height;
  terrain_max_z_ = terrain_max_z;
  const double h0 = t_start + options_.horizontal_begin * duration;
  const double h1 = t_start + options_.horizontal_end * duration;
  const double ta = t_start + options_.apex_fraction * duration;
  // Yaw goes the short way round.
  const double yaw_to = from.yaw + std::remainder(to.yaw - from.yaw, 2.0 * M_PI);
  x_ = Quintic(h0, h1 - h0, {from.position.x()}, {to.position.x()});
  y_ = Quintic(h0, h1 - h0, {from.position.y()}, {to.position.y()});
  yaw_ = Quintic(h0, h1 - h0, {from.yaw}, {yaw_to});
  z_up_ = Quintic(t_start, ta - t_start, {from.position.z()}, {apex_});
  z_down_ = Quintic(ta, t_start + duration - ta, {apex_}, {to.position.z()});
}

void SwingTrajectory::Retarget(const FootPose& to, double swing_height, double terrain_max_z,
                               double t_now) {
  const double td = t_start_ + duration_;
  const double h0 = t_start_ + options_.horizontal_begin * duration_;
  const double h1 = t_start_ + options_.horizontal_end * duration_;
  const double yaw_now = yaw_.Eval(t_now).p;
  const double yaw_to = yaw_now + std::remainder(to.yaw - yaw_now, 2.0 * M_PI);
  if (t_now < h0) {  // not moving yet: the planned segment, to the new target
    x_ = Quintic(h0, h1 - h0, {from_.position.x()}, {to.position.x()});
    y_ = Quintic(h0, h1 - h0, {from_.position.y()}, {to.position.y()});
    yaw_ = Quintic(h0, h1 - h0, {from_.yaw}, {yaw_to});
  } else {
    const double end = std::min(td, std::max(h1, t_now + options_.min_retarget_time_s));
    x_ = Quintic(t_now, end - t_now, x_.Eval(t_now), {to.position.x()});
    y_ = Quintic(t_now, end - t_now, y_.Eval(t_now), {to.position.y()});
    yaw_ = Quintic(t_now, end - t_now, yaw_.Eval(t_now), {yaw_to});
  }
  const double ta = z_up_.t1();
  const double apex = Apex(to, swing_height, terrain_max_z);
  if (t_now < ta) {
    z_up_ = Quintic(t_now, ta - t_now, z_up_.Eval(t_now), {apex});
    z_down_ = Quintic(ta, td - ta, {apex}, {to.position.z()});
  } else {
    z_down_ = Quintic(t_now, std::max(td - t_now, 1e-3), z_down_.Eval(t_now), {to.position.z()});
  }
  apex_ = apex;
  to_ = to;
  swing_height_ = swing_height;
  terrain_max_z_ = terrain_max_z;
}

SwingState SwingTrajectory::Eval(double t) const {
  SwingState s;
  const Kinematic1d x = x_.Eval(t), y = y_.Eval(t), yaw = yaw_.Eval(t);
  const Kinematic1d z = t < z_up_.t1() ? z_up_.Eval(t) : z_down_.Eval(t);
  s.position << x.p, y.p, z.p;
  s.velocity << x.v, y.v, z.v;
  s.acceleration << x.a, y.a, z.a;
  s.yaw = yaw.p;
  s.yaw_rate = yaw.v;
  return s;
}

}  // namespace footfall::control
