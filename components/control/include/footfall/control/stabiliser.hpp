// Posture-stabilisation controller (paper Sec. VI-B): vibration damping on the compliant
// LIPM and contact force control (capture-point feedback, ankle torque, leg-length force
// distribution).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "footfall/control/types.hpp"

namespace footfall::control {

/// Gains and limits. Out-of-range values are clamped by the Stabiliser with a warning.
/// Defaults were set on the MuJoCo biped (docs/control.md, "Tuning"): with this law k = 0.1
/// to 0.3 walk and take 8 cm retargets, 0.5 rocks heel-to-toe while standing; the ankle
/// admittance halves the standing tilt and cuts the x ZMP error; the force admittance cuts
/// the y ZMP error; vibration damping from the IMU destabilised the (structurally rigid)
/// model with either sign and is off.
struct StabiliserOptions {
  double com_height = 0.70;    ///< z_c of the LIPM, m (omega = sqrt(g / z_c))
  double velocity_cutoff_hz = 20.0;  ///< must equal the estimator's CoM velocity low-pass, Hz
  double gravity = 9.81;       ///< m/s^2
  double mass = 35.2;          ///< total mass, kg (foot force references)
  /// DCM feedback into the commanded CoM, c_cmd = c_ref + k (xi_ref - xi_meas). [0, 2].
  double dcm_com_gain = 0.2;
  /// Compensated ZMP, p_c = p_ref + k_zmp (xi_meas - xi_ref) (capture-point feedback,
  /// Englsberger 2015 Eq. 29 with k_zmp = 1 + k_xi / omega). [1, 6].
  double dcm_zmp_gain = 2.0;
  double max_com_correction_m = 0.05;  ///< |c_cmd - c_ref| limit per axis, m. [0, 0.2]
  /// Vibration damping: Delta c = -(k_p delta + k_d delta'), delta the compliant LIPM's
  /// deflection from the IMU tilt (delta = z_c theta). k_p [0, 2], k_d [0, 0.5] s.
  double damping_stiffness_gain = 0.0;
  double damping_rate_gain = 0.0;
  /// Ankle torque control (damping-control form, Kajita 2010 Eq. 25):
  /// dtheta/dt = K_a (tau_meas - tau_des) - theta / T_a. K_a [0, 0.05] rad/(N m s).
  double ankle_admittance = 0.01;
  double ankle_recovery_s = 0.5;      ///< T_a, s. [0.05, 10]
  double max_ankle_offset_rad = 0.1;  ///< |theta| limit, rad. [0, 0.3]
  /// Foot force distribution by leg-length control (Kajita 2010 Eq. 27):
  /// dz'/dt = K_z ((f_L* - f_R*) - (f_L - f_R)) - dz / T_z. K_z [0, 0.002] m/(N s).
  double force_admittance = 0.0005;
  double force_recovery_s = 0.2;      ///< T_z, s. [0.02, 10]
  double max_leg_offset_m = 0.03;     ///< |dz| limit, m. [0, 0.1]
  double foot_length = 0.22;          ///< support polygon for clamping p_c, m
  double foot_width = 0.12;           ///< m
  double contact_force_n = 30.0;      ///< fz above which a foot is in contact, N
};

/// Calls f(name, field, lo, hi, description) for every gain of `o` a launch config may set,
/// with the range the Stabiliser enforces: the one table behind both the Stabiliser's clamp
/// and the walking_controller component's parameters, so the two cannot drift apart.
/// (z_c, g, the mass and the foot size are not gains: the controller facade copies them.)
template <class F>
void VisitGains(StabiliserOptions* o, F&& f) {
  f("dcm_com_gain", o->dcm_com_gain, 0.0, 2.0, "DCM feedback into the commanded CoM");
  f("dcm_zmp_gain", o->dcm_zmp_gain, 1.0, 6.0, "capture-point feedback gain k_zmp");
  f("max_com_correction_m", o->max_com_correction_m, 0.0, 0.2, "limit of the DCM CoM correction per axis, m");
  f("damping_stiffness_gain", o->damping_stiffness_gain, 0.0, 2.0, "vibration damping k_p (0 = off)");
  f("damping_rate_gain", o->damping_rate_gain, 0.0, 0.5, "vibration damping k_d, s (0 = off)");
  f("ankle_admittance", o->ankle_admittance, 0.0, 0.05, "ankle torque control K_a, rad/(N m s)");
  f("ankle_recovery_s", o->ankle_recovery_s, 0.05, 10.0, "ankle recovery time T_a, s");
  f("max_ankle_offset_rad", o->max_ankle_offset_rad, 0.0, 0.3, "ankle compliance limit, rad");
  f("force_admittance", o->force_admittance, 0.0, 0.002, "leg-length force control K_z, m/(N s)");
  f("force_recovery_s", o->force_recovery_s, 0.02, 10.0, "leg-length recovery time T_z, s");
  f("max_leg_offset_m", o->max_leg_offset_m, 0.0, 0.1, "leg-length offset limit, m");
}

/// What the stabiliser reads each tick.
struct StabiliserInput {
  Eigen::Vector3d com_ref = Eigen::Vector3d::Zero();      ///< from the preview controller, m
  Eigen::Vector3d com_vel_ref = Eigen::Vector3d::Zero();  ///< m/s
  Eigen::Vector2d zmp_ref = Eigen::Vector2d::Zero();      ///< m
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< estimated, m
  Eigen::Vector3d com_vel = Eigen::Vector3d::Zero();      ///< estimated, low-passed, m/s
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();          ///< measured from F/T, m
  bool support[2] = {true, true};   ///< planned support feet (left, right)
  FootPose feet[2];                 ///< planned support soles
  Wrench wrench[2];                 ///< ground on foot, at the ankle, foot axes
  double ankle_height = 0.05;       ///< sole below the F/T site, m
  Eigen::Vector2d tilt = Eigen::Vector2d::Zero();  ///< pelvis roll, pitch (IMU), rad
  Eigen::Vector2d gyro = Eigen::Vector2d::Zero();  ///< roll, pitch rates, rad/s
};

/// What it commands.
struct StabiliserOutput {
  Eigen::Vector3d com_cmd = Eigen::Vector3d::Zero();  ///< commanded CoM for the IK, m
  Eigen::Vector2d zmp_compensated = Eigen::Vector2d::Zero();  ///< p_c, m
  Eigen::Vector2d dcm_ref = Eigen::Vector2d::Zero();  ///< xi_ref, m
  Eigen::Vector2d dcm = Eigen::Vector2d::Zero();      ///< xi_meas, m
  Eigen::Vector2d damping_offset = Eigen::Vector2d::Zero();  ///< vibration damping, m
  Eigen::Vector2d dcm_deviation = Eigen::Vector2d::Zero();   ///< xi_d, m
  double ankle_roll[2] = {0, 0};   ///< ankle compliance offsets (left, right), rad
  double ankle_pitch[2] = {0, 0};  ///< rad
  double leg_dz[2] = {0, 0};       ///< sole height offsets from force distribution, m
  double force_ref[2] = {0, 0};    ///< f_z* per foot, N
};

/// The posture stabiliser (paper Sec. VI-B).
///
/// Capture-point feedback (paper Sec. VI-B-2, after Kim et al., T-RO 2019 "hyobin_tro"):
/// xi = c + c' / omega, omega = sqrt(g / z_c) (divergent component of motion). The error
/// xi_meas - xi_ref gives the compensated ZMP p_c = p_ref + k_zmp (xi_meas - xi_ref),
/// clamped to the support region, which sets the ankle torque and force references; for a
/// position-servoed robot the same error also moves the commanded CoM,
/// c_cmd = c_ref + k (xi_ref - xi_meas) (SIM-NOTES: the term that made stepping stones
/// and 8 cm retargets hold).
/// On a stiff position-controlled robot the kinematic CoM estimate is the last command
/// plus a deviation d (servo lag, compliance, tilt): c_meas = c_cmd,prev + d. Fed back
/// literally, the command chases its own echo one tick later, and the derivative term
/// (k / omega) c'_meas makes that loop unstable at the Nyquist rate (a perfect-servo plant
/// oscillates +-5 cm every tick). So the law is solved for the correction Delta = c_cmd -
/// c_ref itself: with xi_meas - xi_ref = (Delta + Delta' / omega) + xi_d, xi_d = d + d' /
/// omega, it reads (1 + k) Delta + (k / omega) Delta' = -k xi_d, integrated implicitly:
///   Delta_k = (-k xi_d + (k / (omega T)) Delta_{k-1}) / (1 + k + k / (omega T)).
/// This is SIM-NOTES' law exactly when d is measured, and does nothing on a perfect robot.
/// d' is the low-passed measured CoM velocity minus the same low-pass of the commanded one.
///
/// Vibration damping (paper Sec. VI-B-1, compliant LIPM, Fig. 3): joint and contact
/// compliance let the body deflect delta = z_c theta from where the joints put it (theta
/// the IMU tilt). The full-state feedback Delta c = -(k_p delta + k_d delta') raises the
/// system's damping (k_d) and lowers its stiffness (k_p).
///
/// Ankle torque (contact force control): in single support the stance foot's torque
/// reference is the one that puts its CoP at p_c, tau_y* = -(p_c,x - s_x) f_z - d f_x,
/// tau_x* = (p_c,y - s_y) f_z + d f_y (the F/T ZMP formula of SIM-NOTES inverted); in double
/// support zero about the sole centre. The ankle follows the torque error with an
/// admittance and a recovery time constant (damping control, Kajita et al. IROS 2010
/// Eq. 25): theta' = K_a (tau_meas - tau*) - theta / T_a.
///
/// Foot force distribution by leg length (Kajita 2010 Eq. 26-27): the share
/// alpha = projection of p_c on the segment between the feet gives f_L* = alpha M g,
/// f_R* = (1 - alpha) M g; the leg-length difference follows
/// dz' = K_z ((f_L* - f_R*) - (f_L - f_R)) - dz / T_z, applied as -dz/2 to the left sole
/// height and +dz/2 to the right (a longer leg pushes harder). In single support dz
/// relaxes to zero.
/// Update() does not allocate or throw.
class Stabiliser {
 public:
  /// Clamps out-of-range gains; warnings() lists each clamp ("field v clamped to [lo, hi]").
  explicit Stabiliser(const StabiliserOptions& options = StabiliserOptions());

  void Reset();
  StabiliserOutput Update(const StabiliserInput& in, double dt);

  const StabiliserOptions& options() const { return options_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  double omega() const { return omega_; }

 private:
  StabiliserOptions options_;
  std::vector<std::string> warnings_;
  double omega_ = 0.0;
  double ankle_roll_[2] = {0, 0}, ankle_pitch_[2] = {0, 0};
  double dz_ = 0.0;
  bool has_prev_ = false;
  Eigen::Vector2d prev_cmd_ = Eigen::Vector2d::Zero();      // c_cmd of the last tick
  Eigen::Vector2d cmd_vel_filt_ = Eigen::Vector2d::Zero();  // low-passed c_cmd'
  Eigen::Vector2d delta_ = Eigen::Vector2d::Zero();         // DCM correction of the CoM
};

}  // namespace footfall::control
