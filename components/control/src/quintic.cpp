#include "footfall/control/quintic.hpp"

namespace footfall::control {

Quintic::Quintic(double t0, double duration, const Kinematic1d& start, const Kinematic1d& end)
    : t0_(t0), duration_(duration), start_(start), end_(end) {
  const double T = duration;
  c_[0] = start.p;
  c_[1] = start.v;
  c_[2] = 0.5 * start.a;
  if (T <= 1e-9) {
    c_[3] = c_[4] = c_[5] = 0.0;
    return;
  }
  const double h = end.p - start.p - start.v * T - 0.5 * start.a * T * T;
  const double dv = end.v - start.v - start.a * T;
  const double da = end.a - start.a;
  const double T2 = T * T, T3 = T2 * T;
  c_[3] = (20.0 * h - 8.0 * dv * T + da * T2) / (2.0 * T3);
  c_[4] = (-30.0 * h + 14.0 * dv * T - 2.0 * da * T2) / (2.0 * T3 * T);
  c_[5] = (12.0 * h - 6.0 * dv * T + da * T2) / (2.0 * T3 * T2);
}

Kinematic1d Quintic::Eval(double t) const {
  if (t <= t0_) return start_;
  if (t >= t0_ + duration_) return end_;
  const double s = t - t0_;
  Kinematic1d k;
  k.p = c_[0] + s * (c_[1] + s * (c_[2] + s * (c_[3] + s * (c_[4] + s * c_[5]))));
  k.v = c_[1] + s * (2 * c_[2] + s * (3 * c_[3] + s * (4 * c_[4] + s * 5 * c_[5])));
  k.a = 2 * c_[2] + s * (6 * c_[3] + s * (12 * c_[4] + s * 20 * c_[5]));
  return k;
}

}  // namespace footfall::control
