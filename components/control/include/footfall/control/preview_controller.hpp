// ZMP preview control of the cart-table model (paper Sec. VI-A; Kajita et al. 2003).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace footfall::control {

/// Parameters of the preview controller. Defaults: SIM-NOTES' values that walked.
struct PreviewOptions {
  double com_height = 0.70;  ///< z_c, CoM height above the ZMP plane, m (robot_model.md)
  double dt = 0.002;         ///< control period T, s (500 Hz)
  double horizon_s = 1.6;    ///< preview horizon N T, s (N = 800 at 2 ms)
  double q = 1.0;            ///< weight on the ZMP error (integral form), 1/m^2
  double r = 1e-6;           ///< weight on the jerk input, s^6/m^2
  double gravity = 9.81;     ///< m/s^2
  int max_riccati_iterations = 200000;  ///< DARE fixed-point cap
  double riccati_tolerance = 1e-11;     ///< relative change of P that ends the iteration
  /// Empty when valid, else the field and value that are wrong.
  std::string Validate() const;
  int PreviewSteps() const;  ///< N = round(horizon_s / dt)
};

/// The discrete LQ preview gains of the integral (Katayama 1985) form.
struct PreviewGains {
  double ks = 0.0;                                  ///< integral gain on sum of ZMP errors
  Eigen::RowVector3d kx = Eigen::RowVector3d::Zero();  ///< state gain on (c, c', c'')
  std::vector<double> gp;                           ///< preview gains G_p(j), j = 1..N
  int riccati_iterations = 0;                       ///< iterations the DARE took
};

/// Cart-table model (Kajita 2003, Eq. 5-7), per horizontal axis, state x = (c, c', c''),
/// input the CoM jerk u, output the ZMP p:
///   x_{k+1} = A x_k + B u_k,  A = [1 T T^2/2; 0 1 T; 0 0 1],  B = [T^3/6; T^2/2; T],
///   p_k = C x_k,  C = [1 0 -z_c/g].
/// Katayama's integral form augments the state with the ZMP error e = p - p_ref:
///   A~ = [1 CA; 0 A], B~ = [CB; B], Q~ = diag(q, 0, 0, 0), and minimises
///   J = sum q e_k^2 + r (u_k - u_{k-1})^2.
/// With P the solution of the discrete algebraic Riccati equation of (A~, B~, Q~, r) and
/// K = (r + B~'PB~)^-1 B~'PA~ = [K_s  K_x], the preview gains are (Kajita's book Eq. 4.80)
///   G_p(1) = -K_s,  X_1 = -A_c' P I~,  G_p(j) = (r + B~'PB~)^-1 B~' X_{j-1},
///   X_j = A_c' X_{j-1},  A_c = A~ - B~ K,  I~ = (1, 0, 0, 0)',
/// Summed over time this is Kajita's law
///   u_k = -K_s sum_{i<=k} e_i - K_x x_k - sum_{j=1}^{N} G_p(j) p_ref(k + j),
/// but that sum is only the optimum while the reference never changes: a step that
/// appears mid-horizon enters it as if it had been previewed all along, and the CoM
/// lurches to catch up (a late 8 cm change 0.3 s ahead gave a 1.2 m model-ZMP spike).
/// The controller therefore runs Katayama's incremental law on the current window,
///   u_k = u_{k-1} - K_s e_k - K_x (x_k - x_{k-1}) - sum_{j=1}^{N} G_p(j) (p_ref,k(k+j) - p_ref,k(k+j-1)),
/// which is the same law for a fixed reference and the true LQ optimum from the present
/// state when the reference has just changed (Nishiwaki and Kagami 2006's short-cycle
/// regeneration).
/// The gains are computed once in the constructor. Every tick the caller hands the
/// N + 1 reference samples p_ref(k .. k+N), rebuilt from the Step Data Buffer, while x and
/// u carry over, so the CoM stays continuous (position, velocity, acceleration) whatever
/// the buffer does. Update() does not allocate.
class PreviewController {
 public:
  /// @throws std::invalid_argument naming the option when options.Validate() fails.
  explicit PreviewController(const PreviewOptions& options = PreviewOptions());

  /// Computes the gains of `options` (exposed for tests and the benchmark).
  static PreviewGains ComputeGains(const PreviewOptions& options);

  /// Sets the state of both axes (CoM at `com_xy`, no acceleration or jerk).
  void Reset(const Eigen::Vector2d& com_xy,
             const Eigen::Vector2d& com_velocity = Eigen::Vector2d::Zero());

  /// One control period. `ref_x` and `ref_y` each hold N + 1 samples, p_ref at t_k .. t_k+N.
  void Update(const double* ref_x, const double* ref_y);

  /// CoM position, velocity, acceleration of the model (rows) for x and y (columns).
  Eigen::Vector2d com() const { return {ax_.x(0), ay_.x(0)}; }
  Eigen::Vector2d com_velocity() const { return {ax_.x(1), ay_.x(1)}; }
  Eigen::Vector2d com_acceleration() const { return {ax_.x(2), ay_.x(2)}; }
  Eigen::Vector2d com_jerk() const { return {ax_.u_prev, ay_.u_prev}; }
  /// The model's ZMP C x (the cart-table output), m.
  Eigen::Vector2d zmp() const;
  int preview_steps() const { return n_; }
  const PreviewGains& gains() const { return gains_; }
  const PreviewOptions& options() const { return options_; }

 private:
  struct Axis {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();       // (c, c', c'') at k
    Eigen::Vector3d x_prev = Eigen::Vector3d::Zero();  // at k - 1
    double u_prev = 0.0;                               // jerk applied at k - 1
  };
  void Step(Axis& a, const double* ref) const;
  PreviewOptions options_;
  PreviewGains gains_;
  int n_ = 0;
  Eigen::Matrix3d a_;
  Eigen::Vector3d b_;
  Eigen::RowVector3d c_;
  Axis ax_, ay_;
};

}  // namespace footfall::control
