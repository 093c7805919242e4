#include "footfall/control/step_data_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace footfall::control {
namespace {

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }
double Smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }
bool Finite(const FootPose& p) { return p.position.allFinite() && std::isfinite(p.yaw); }

}  // namespace

std::string StepDataBufferOptions::Validate() const {
  std::ostringstream s;
  auto check = [&s](const char* name, double v, double lo, double hi) {
    if (s.tellp() == 0 && !(std::isfinite(v) && v >= lo && v <= hi))
      s << "StepDataBufferOptions." << name << " must be in [" << lo << ", " << hi << "], got " << v;
  };
  check("max_landing_change_m", max_landing_change_m, 0.0, 2.0);
  check("min_swing_time_left_s", min_swing_time_left_s, 0.0, 2.0);
  check("max_step_reach_m", max_step_reach_m, 0.05, 2.0);
  check("min_step_width_m", min_step_width_m, -1.0, 1.0);
  check("max_step_height_m", max_step_height_m, 0.0, 1.0);
  check("max_yaw_change_rad", max_yaw_change_rad, 0.0, M_PI);
  check("min_single_support_s", min_single_support_s, 0.01, 10.0);
  check("max_single_support_s", max_single_support_s, min_single_support_s, 10.0);
  check("min_double_support_s", min_double_support_s, 0.0, 10.0);
  check("max_double_support_s", max_double_support_s, min_double_support_s, 10.0);
  check("max_swing_height_m", max_swing_height_m, 0.0, 1.0);
  check("start_delay_s", start_delay_s, 0.0, 10.0);
  check("start_shift_s", start_shift_s, 0.01, 10.0);
  check("final_shift_s", final_shift_s, 0.01, 10.0);
  return s.str();
}

StepDataBuffer::StepDataBuffer(const StepDataBufferOptions& options) : options_(options) {
  const std::string err = options_.Validate();
  if (!err.empty()) throw std::invalid_argument(err);
}

void StepDataBuffer::Reset(const FootPose& left, const FootPose& right, double t) {
  feet_[Index(Side::kLeft)] = left;
  feet_[Index(Side::kRight)] = right;
  count_ = 0;
  trans_from_ = MidFeet(feet_.data());
  trans_begin_ = trans_end_ = anchor_ = t;
  has_landed_ = false;
  completed_ = 0;
}

Eigen::Vector3d StepDataBuffer::MidFeet(const FootPose* feet) const {
  return 0.5 * (feet[0].position + feet[1].position);
}

double StepDataBuffer::step_start_time(int i) const {
  double t = anchor_;
  for (int j = 0; j < i && j < count_; ++j) t += steps_[j].single_support_s + steps_[j].double_support_s;
  return t;
}

GaitPhase StepDataBuffer::PhaseAt(double t) const {
  if (count_ > 0) {
    if (t >= anchor_ && t < anchor_ + steps_[0].single_support_s) return GaitPhase::kSingleSupport;
    return GaitPhase::kDoubleSupport;
  }
  return t < trans_end_ ? GaitPhase::kDoubleSupport : GaitPhase::kStanding;
}

Side StepDataBuffer::stance_side(double /*t*/) const {
  if (count_ > 0) return Other(steps_[0].side);
  return has_landed_ ? last_landed_ : Other(options_.first_swing_side);
}

int StepDataBuffer::BuildSegments(std::array<Segment, 2 * kCapacity + 2>& seg) const {
  std::array<FootPose, 2> f = feet_;
  int n = 0;
  auto stance_of = [&](int k) { return f[Index(Other(steps_[k].side))].position; };
  const double end0 = count_ > 0 ? anchor_ : trans_end_;
  seg[n++] = {trans_begin_, end0, trans_from_, count_ > 0 ? stance_of(0) : MidFeet(f.data())};
  double t = anchor_;
  for (int k = 0; k < count_; ++k) {
    const Footstep& s = steps_[k];
    const Eigen::Vector3d stance = stance_of(k);
    seg[n++] = {t, t + s.single_support_s, stance, stance};
    t += s.single_support_s;
    f[Index(s.side)] = s.pose;
    if (k + 1 < count_) {
      seg[n++] = {t, t + s.double_support_s, stance, stance_of(k + 1)};
      t += s.double_support_s;
    } else {
      const double d = std::max(s.double_support_s, options_.final_shift_s);
      seg[n++] = {t, t + d, stance, MidFeet(f.data())};
    }
  }
  return n;
}

void StepDataBuffer::FillZmpReference(double t0, double dt, int n, double* x, double* y,
                                      double* z) const {
  std::array<Segment, 2 * kCapacity + 2> seg;
  const int ns = BuildSegments(seg);
  int s = 0;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * dt;
    while (s < ns && t >= seg[s].t1) ++s;
    Eigen::Vector3d p;
    double zv;
    if (s >= ns) {
      p = seg[ns - 1].to;
      zv = p.z();
    } else if (t < seg[s].t0) {  // before the first segment: where the transition began
      p = seg[s].from;
      zv = p.z();
    } else {
      const double len = seg[s].t1 - seg[s].t0;
      const double a = len > 1e-12 ? (t - seg[s].t0) / len : 1.0;
      p = seg[s].from + a * (seg[s].to - seg[s].from);
      zv = seg[s].from.z() + Smoothstep(a) * (seg[s].to.z() - seg[s].from.z());
    }
    if (x) x[i] = p.x();
    if (y) y[i] = p.y();
    if (z) z[i] = zv;
  }
}

Eigen::Vector3d StepDataBuffer::ZmpAt(double t) const {
  double x, y, z;
  FillZmpReference(t, 0.0, 1, &x, &y, &z);
  return {x, y, z};
}

BufferEvent StepDataBuffer::Advance(double t) {
  BufferEvent ev;
  while (count_ > 0 && t >= step_landing_time(0)) {
    const Footstep s = steps_[0];
    const double landing = step_landing_time(0);
    trans_from_ = feet_[Index(Other(s.side))].position;
    trans_begin_ = landing;
    feet_[Index(s.side)] = s.pose;
    anchor_ = landing + s.double_support_s;
    std::copy(steps_.begin() + 1, steps_.begin() + count_, steps_.begin());
    --count_;
    if (count_ == 0) trans_end_ = landing + std::max(s.double_support_s, options_.final_shift_s);
    has_landed_ = true;
    last_landed_ = s.side;
    ++completed_;
    ev.landed = true;
    ev.side = s.side;
    ev.pose = s.pose;
  }
  return ev;
}

ChangeResult StepDataBuffer::Validate(const Footstep* steps, int count, double t_now) const {
  const StepDataBufferOptions& o = options_;
  if (count < 0 || count > kCapacity)
    return ChangeResult::Refuse("plan has %d steps; the buffer holds 0 to %d", count, kCapacity);
  const bool active = swinging(t_now);
  if (active && count == 0)
    return ChangeResult::Refuse("the swinging %s step cannot be removed mid-swing", Name(steps_[0].side));
  if (active && steps[0].side == steps_[0].side) {
    // The paper's mid-swing bound: a landing may move only so far, and only while enough
    // swing time is left to get there.
    const double moved = (steps[0].pose.position - steps_[0].pose.position).norm();
    const double moved_yaw = std::abs(WrapAngle(steps[0].pose.yaw - steps_[0].pose.yaw));
    if (moved > o.max_landing_change_m)
      return ChangeResult::Refuse("landing change of %.3f m mid-swing exceeds max_landing_change_m %.3f",
                                  moved, o.max_landing_change_m);
    const double left = step_landing_time(0) - t_now;
    if ((moved > 1e-9 || moved_yaw > 1e-9 ||
         std::abs(steps[0].swing_height - steps_[0].swing_height) > 1e-9) &&
        left < o.min_swing_time_left_s)
      return ChangeResult::Refuse("landing change with %.3f s of swing left, below min_swing_time_left_s %.3f",
                                  left, o.min_swing_time_left_s);
  }
  std::array<FootPose, 2> f = feet_;
  for (int k = 0; k < count; ++k) {
    const Footstep& s = steps[k];
    if (!Finite(s.pose)) return ChangeResult::Refuse("step %d: pose is not finite", k);
    if (!(s.single_support_s >= o.min_single_support_s && s.single_support_s <= o.max_single_support_s))
      return ChangeResult::Refuse("step %d: single_support_s = %.3f outside [%.3f, %.3f] s", k,
                                  s.single_support_s, o.min_single_support_s, o.max_single_support_s);
    if (!(s.double_support_s >= o.min_double_support_s && s.double_support_s <= o.max_double_support_s))
      return ChangeResult::Refuse("step %d: double_support_s = %.3f outside [%.3f, %.3f] s", k,
                                  s.double_support_s, o.min_double_support_s, o.max_double_support_s);
    if (!(s.swing_height >= 0.0 && s.swing_height <= o.max_swing_height_m))
      return ChangeResult::Refuse("step %d: swing_height = %.3f outside [0, %.3f] m", k,
                                  s.swing_height, o.max_swing_height_m);
    if (k == 0) {
      if (active && s.side != steps_[0].side)
        return ChangeResult::Refuse("step 0: side %s differs from the swinging %s foot", Name(s.side),
                                    Name(steps_[0].side));
      if (!active && has_landed_ && s.side == last_landed_)
        return ChangeResult::Refuse("step 0: the %s foot just landed; the next swing must be the %s foot",
                                    Name(s.side), Name(Other(s.side)));
    } else if (s.side == steps[k - 1].side) {
      return ChangeResult::Refuse("step %d: side %s repeats step %d's; feet must alternate", k,
                                  Name(s.side), k - 1);
    }
    const FootPose& stance = f[Index(Other(s.side))];
    const Eigen::Vector3d d = s.pose.position - stance.position;
    const Eigen::Vector3d local = YawRotation(stance.yaw).transpose() * d;
    const double reach = std::hypot(d.x(), d.y());
    if (reach > o.max_step_reach_m)
      return ChangeResult::Refuse("step %d: %.3f m from the stance foot, beyond max_step_reach_m %.3f",
                                  k, reach, o.max_step_reach_m);
    const double width = s.side == Side::kLeft ? local.y() : -local.y();
    if (width < o.min_step_width_m)
      return ChangeResult::Refuse("step %d: %s foot %.3f m beside the stance foot, below min_step_width_m %.3f",
                                  k, Name(s.side), width, o.min_step_width_m);
    if (std::abs(d.z()) > o.max_step_height_m)
      return ChangeResult::Refuse("step %d: height change %.3f m beyond max_step_height_m %.3f", k,
                                  d.z(), o.max_step_height_m);
    if (std::abs(WrapAngle(s.pose.yaw - stance.yaw)) > o.max_yaw_change_rad)
      return ChangeResult::Refuse("step %d: yaw change %.3f rad beyond max_yaw_change_rad %.3f", k,
                                  WrapAngle(s.pose.yaw - stance.yaw), o.max_yaw_change_rad);
    f[Index(s.side)] = s.pose;
  }
  return ChangeResult::Accept();
}

ChangeResult StepDataBuffer::SetPlan(const Footstep* steps, int count, double t_now) {
  ChangeResult r = Validate(steps, count, t_now);
  if (!r) return r;
  const bool active = swinging(t_now);
  if (count_ == 0 && count > 0) {
    // Starting (or resuming while stopping): shift the ZMP from where it is now.
    trans_begin_ = t_now + options_.start_delay_s;
    trans_from_ = ZmpAt(trans_begin_);
    anchor_ = trans_begin_ + options_.start_shift_s;
  }
  if (count == 0 && count_ > 0) {
    Truncate(0, t_now);
    return r;
  }
  const double active_ss = active ? steps_[0].single_support_s : 0.0;
  std::copy(steps, steps + count, steps_.begin());
  count_ = count;
  if (active) steps_[0].single_support_s = active_ss;  // the swinging step keeps its timing
  return r;
}

ChangeResult StepDataBuffer::ModifyStep(int index, const Footstep& step, double t_now) {
  if (index < 0 || index >= count_)
    return ChangeResult::Refuse("ModifyStep index %d outside the buffer's %d steps", index, count_);
  std::array<Footstep, kCapacity> candidate = steps_;
  candidate[index] = step;
  return SetPlan(candidate.data(), count_, t_now);
}

void StepDataBuffer::Truncate(int keep, double t_now) {
  if (swinging(t_now)) keep = std::max(keep, 1);
  keep = std::max(keep, 0);
  if (keep >= count_) return;
  if (keep == 0) {
    trans_from_ = ZmpAt(t_now);
    trans_begin_ = t_now;
    trans_end_ = t_now + options_.final_shift_s;
  }
  count_ = keep;
}

}  // namespace footfall::control
