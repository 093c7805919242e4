// A fifth-order polynomial segment with position, velocity and acceleration fixed at
// both ends: the building block of the swing-foot trajectory.
#pragma once

namespace footfall::control {

/// Position, velocity and acceleration of one coordinate.
struct Kinematic1d {
  double p = 0.0;  ///< position (m or rad)
  double v = 0.0;  ///< per s
  double a = 0.0;  ///< per s^2
};

/// x(t) = sum_{i=0}^{5} c_i s^i, s = t - t0 in [0, T], with x, x', x'' given at s = 0 and
/// s = T. The six boundary values fix the six coefficients (the minimum-jerk family; e.g.
/// Kajita's book Sec. 4.6): c0 = p0, c1 = v0, c2 = a0/2 and, with h = p1 - p0 - v0 T -
/// a0 T^2/2, dv = v1 - v0 - a0 T, da = a1 - a0,
///   c3 = ( 20 h - 8 dv T + da T^2) / (2 T^3)
///   c4 = (-30 h + 14 dv T - 2 da T^2) / (2 T^4)
///   c5 = ( 12 h - 6 dv T + da T^2) / (2 T^5).
/// Outside [t0, t0 + T] it holds the end state (velocity and acceleration of the end).
class Quintic {
 public:
  Quintic() = default;
  Quintic(double t0, double duration, const Kinematic1d& start, const Kinematic1d& end);
  Kinematic1d Eval(double t) const;
  double t0() const { return t0_; }
  double t1() const { return t0_ + duration_; }

 private:
  double t0_ = 0.0, duration_ = 0.0;
  double c_[6] = {0, 0, 0, 0, 0, 0};
  Kinematic1d start_, end_;
};

}  // namespace footfall::control
