#include "footfall/control/stabiliser.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace footfall::control {
namespace {

void ClampGain(const char* name, double& v, double lo, double hi, std::vector<std::string>& warn) {
  if (std::isfinite(v) && v >= lo && v <= hi) return;
  const double clamped = std::isfinite(v) ? std::clamp(v, lo, hi) : lo;
  std::ostringstream s;
  s << "StabiliserOptions." << name << " = " << v << " clamped to " << clamped << " (range [" << lo
    << ", " << hi << "])";
  warn.push_back(s.str());
  v = clamped;
}

// Clamp p into the foot's rectangle (sole centre c, yaw).
Eigen::Vector2d ClampToFoot(const Eigen::Vector2d& p, const FootPose& f, double length, double width) {
  const Eigen::Rotation2Dd r(f.yaw);
  Eigen::Vector2d local = r.inverse() * (p - f.position.head<2>());
  local.x() = std::clamp(local.x(), -0.5 * length, 0.5 * length);
  local.y() = std::clamp(local.y(), -0.5 * width, 0.5 * width);
  return f.position.head<2>() + r * local;
}

}  // namespace

Stabiliser::Stabiliser(const StabiliserOptions& options) : options_(options) {
  StabiliserOptions& o = options_;
  ClampGain("com_height", o.com_height, 0.1, 3.0, warnings_);
  ClampGain("velocity_cutoff_hz", o.velocity_cutoff_hz, 1.0, 1000.0, warnings_);
  ClampGain("gravity", o.gravity, 1.0, 20.0, warnings_);
  ClampGain("mass", o.mass, 1.0, 500.0, warnings_);
  VisitGains(&o, [this](const char* name, double& v, double lo, double hi, const char*) { ClampGain(name, v, lo, hi, warnings_); });
  ClampGain("foot_length", o.foot_length, 0.01, 1.0, warnings_);
  ClampGain("foot_width", o.foot_width, 0.01, 1.0, warnings_);
  ClampGain("contact_force_n", o.contact_force_n, 0.0, 1000.0, warnings_);
  omega_ = std::sqrt(o.gravity / o.com_height);
}

void Stabiliser::Reset() {
  ankle_roll_[0] = ankle_roll_[1] = ankle_pitch_[0] = ankle_pitch_[1] = 0.0;
  dz_ = 0.0;
  has_prev_ = false;
  delta_.setZero();
  cmd_vel_filt_.setZero();
}

StabiliserOutput Stabiliser::Update(const StabiliserInput& in, double dt) {
  const StabiliserOptions& o = options_;
  StabiliserOutput out;

  // Capture-point (DCM) feedback.
  out.dcm_ref = in.com_ref.head<2>() + in.com_vel_ref.head<2>() / omega_;
  out.dcm = in.com.head<2>() + in.com_vel.head<2>() / omega_;
  const Eigen::Vector2d dcm_error = out.dcm - out.dcm_ref;
  Eigen::Vector2d p_c = in.zmp_ref + o.dcm_zmp_gain * dcm_error;
  const bool both = in.support[0] && in.support[1];
  if (both) {
    // Bounding box of the two soles: a cheap stand-in for their convex hull.
    const Eigen::Vector2d a = ClampToFoot(p_c, in.feet[0], o.foot_length, o.foot_width);
    const Eigen::Vector2d b = ClampToFoot(p_c, in.feet[1], o.foot_length, o.foot_width);
    const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    p_c = p_c.cwiseMax(lo).cwiseMin(hi);
  } else {
    const int s = in.support[0] ? 0 : 1;
    p_c = ClampToFoot(p_c, in.feet[s], o.foot_length, o.foot_width);
  }
  out.zmp_compensated = p_c;

  // Vibration damping on the compliant LIPM: deflection from the IMU tilt.
  const Eigen::Vector2d delta(o.com_height * in.tilt.y(), -o.com_height * in.tilt.x());
  const Eigen::Vector2d delta_rate(o.com_height * in.gyro.y(), -o.com_height * in.gyro.x());
  out.damping_offset = -(o.damping_stiffness_gain * delta + o.damping_rate_gain * delta_rate);

  // DCM feedback into the commanded CoM, solved for the correction (class comment).
  if (!has_prev_) {
    prev_cmd_ = in.com.head<2>();
    cmd_vel_filt_ = in.com_vel.head<2>();
    has_prev_ = true;
  }
  const Eigen::Vector2d deviation = in.com.head<2>() - prev_cmd_;
  const Eigen::Vector2d deviation_rate = in.com_vel.head<2>() - cmd_vel_filt_;
  out.dcm_deviation = deviation + deviation_rate / omega_;
  const double k = o.dcm_com_gain, kd = k / (omega_ * dt);
  delta_ = (-k * out.dcm_deviation + kd * delta_) / (1.0 + k + kd);
  for (int i = 0; i < 2; ++i)
    delta_[i] = std::clamp(delta_[i], -o.max_com_correction_m, o.max_com_correction_m);
  Eigen::Vector2d correction = delta_ + out.damping_offset;
  for (int i = 0; i < 2; ++i)
    correction[i] = std::clamp(correction[i], -o.max_com_correction_m, o.max_com_correction_m);
  out.com_cmd = in.com_ref;
  out.com_cmd.head<2>() += correction;
  // The command's velocity through the estimator's low-pass, for the next deviation rate.
  const double a = 1.0 - std::exp(-2.0 * M_PI * o.velocity_cutoff_hz * dt);
  cmd_vel_filt_ += a * ((out.com_cmd.head<2>() - prev_cmd_) / dt - cmd_vel_filt_);
  prev_cmd_ = out.com_cmd.head<2>();

  // Ankle torque control, per foot in contact.
  for (int i = 0; i < 2; ++i) {
    const Wrench& w = in.wrench[i];
    const bool contact = in.support[i] && w.force.z() > o.contact_force_n;
    if (contact && o.ankle_admittance > 0.0) {
      // Desired CoP: p_c on the stance foot in single support, the sole centre otherwise.
      Eigen::Vector2d cop_local = Eigen::Vector2d::Zero();
      if (!both) {
        const Eigen::Rotation2Dd r(in.feet[i].yaw);
        cop_local = r.inverse() * (p_c - in.feet[i].position.head<2>());
      }
      const double fz = w.force.z();
      const double tau_y_des = -cop_local.x() * fz - in.ankle_height * w.force.x();
      const double tau_x_des = cop_local.y() * fz + in.ankle_height * w.force.y();
      ankle_pitch_[i] += dt * (o.ankle_admittance * (w.torque.y() - tau_y_des) - ankle_pitch_[i] / o.ankle_recovery_s);
      ankle_roll_[i] += dt * (o.ankle_admittance * (w.torque.x() - tau_x_des) - ankle_roll_[i] / o.ankle_recovery_s);
    } else {
      ankle_pitch_[i] -= dt * ankle_pitch_[i] / o.ankle_recovery_s;
      ankle_roll_[i] -= dt * ankle_roll_[i] / o.ankle_recovery_s;
    }
    ankle_pitch_[i] = std::clamp(ankle_pitch_[i], -o.max_ankle_offset_rad, o.max_ankle_offset_rad);
    ankle_roll_[i] = std::clamp(ankle_roll_[i], -o.max_ankle_offset_rad, o.max_ankle_offset_rad);
    out.ankle_pitch[i] = ankle_pitch_[i];
    out.ankle_roll[i] = ankle_roll_[i];
  }

  // Force distribution by leg-length control.
  const double mg = o.mass * o.gravity;
  if (both) {
    const Eigen::Vector2d l = in.feet[0].position.head<2>(), r = in.feet[1].position.head<2>();
    const Eigen::Vector2d lr = l - r;
    const double alpha = std::clamp((p_c - r).dot(lr) / std::max(lr.squaredNorm(), 1e-9), 0.0, 1.0);
    out.force_ref[0] = alpha * mg;
    out.force_ref[1] = (1.0 - alpha) * mg;
    const double df_ref = out.force_ref[0] - out.force_ref[1];
    const double df = in.wrench[0].force.z() - in.wrench[1].force.z();
    dz_ += dt * (o.force_admittance * (df_ref - df) - dz_ / o.force_recovery_s);
  } else {
    out.force_ref[in.support[0] ? 0 : 1] = mg;
    dz_ -= dt * dz_ / o.force_recovery_s;
  }
  dz_ = std::clamp(dz_, -o.max_leg_offset_m, o.max_leg_offset_m);
  out.leg_dz[0] = -0.5 * dz_;
  out.leg_dz[1] = 0.5 * dz_;
  return out;
}

}  // namespace footfall::control
