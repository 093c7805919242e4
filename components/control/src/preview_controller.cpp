#include "footfall/control/preview_controller.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace footfall::control {
namespace {

struct CartTable {
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  Eigen::RowVector3d c;
};

CartTable MakeCartTable(const PreviewOptions& o) {
  const double t = o.dt;
  CartTable m;
  m.a << 1, t, t * t / 2, 0, 1, t, 0, 0, 1;
  m.b << t * t * t / 6, t * t / 2, t;
  m.c << 1, 0, -o.com_height / o.gravity;
  return m;
}

}  // namespace

int PreviewOptions::PreviewSteps() const { return static_cast<int>(std::lround(horizon_s / dt)); }

std::string PreviewOptions::Validate() const {
  std::ostringstream s;
  if (!(std::isfinite(com_height) && com_height > 0.05 && com_height < 5.0))
    s << "PreviewOptions.com_height must be in (0.05, 5) m, got " << com_height;
  else if (!(std::isfinite(dt) && dt > 0.0 && dt <= 0.1))
    s << "PreviewOptions.dt must be in (0, 0.1] s, got " << dt;
  else if (!(std::isfinite(horizon_s) && horizon_s >= dt && PreviewSteps() <= 20000))
    s << "PreviewOptions.horizon_s must be in [dt, 20000 dt] s, got " << horizon_s;
  else if (!(std::isfinite(q) && q > 0.0))
    s << "PreviewOptions.q must be > 0, got " << q;
  else if (!(std::isfinite(r) && r > 0.0))
    s << "PreviewOptions.r must be > 0, got " << r;
  else if (!(std::isfinite(gravity) && gravity > 0.0))
    s << "PreviewOptions.gravity must be > 0, got " << gravity;
  else if (max_riccati_iterations < 1)
    s << "PreviewOptions.max_riccati_iterations must be >= 1, got " << max_riccati_iterations;
  return s.str();
}

PreviewGains PreviewController::ComputeGains(const PreviewOptions& o) {
  const std::string err = o.Validate();
  if (!err.empty()) throw std::invalid_argument(err);
  const CartTable m = MakeCartTable(o);
  using Mat4 = Eigen::Matrix4d;
  using Vec4 = Eigen::Vector4d;
  Mat4 at = Mat4::Zero();
  at(0, 0) = 1.0;
  at.block<1, 3>(0, 1) = m.c * m.a;
  at.block<3, 3>(1, 1) = m.a;
  Vec4 bt;
  bt(0) = m.c * m.b;
  bt.tail<3>() = m.b;
  Mat4 qt = Mat4::Zero();
  qt(0, 0) = o.q;

  // DARE by fixed-point iteration: P = Q~ + A~'PA~ - A~'PB~ (r + B~'PB~)^-1 B~'PA~.
  Mat4 p = qt;
  PreviewGains g;
  for (int i = 0; i < o.max_riccati_iterations; ++i) {
    const double s = o.r + bt.dot(p * bt);
    const Eigen::RowVector4d pb_a = bt.transpose() * p * at;
    const Mat4 next = qt + at.transpose() * p * at - pb_a.transpose() * pb_a / s;
    const double change = (next - p).norm() / std::max(1.0, next.norm());
    p = next;
    g.riccati_iterations = i + 1;
    if (change < o.riccati_tolerance) break;
  }
  const double s = o.r + bt.dot(p * bt);
  const Eigen::RowVector4d k = bt.transpose() * p * at / s;
  g.ks = k(0);
  g.kx = k.tail<3>();

  const int n = o.PreviewSteps();
  g.gp.resize(n);
  const Mat4 ac = at - bt * k;
  Vec4 x = -ac.transpose() * p * Vec4(1, 0, 0, 0);
  g.gp[0] = -g.ks;
  for (int j = 1; j < n; ++j) {
    g.gp[j] = bt.dot(x) / s;
    x = ac.transpose() * x;
  }
  return g;
}

PreviewController::PreviewController(const PreviewOptions& options)
    : options_(options), gains_(ComputeGains(options)), n_(options.PreviewSteps()) {
  const CartTable m = MakeCartTable(options_);
  a_ = m.a;
  b_ = m.b;
  c_ = m.c;
}

void PreviewController::Reset(const Eigen::Vector2d& com_xy, const Eigen::Vector2d& com_velocity) {
  ax_ = Axis();
  ay_ = Axis();
  ax_.x << com_xy.x(), com_velocity.x(), 0.0;
  ay_.x << com_xy.y(), com_velocity.y(), 0.0;
  ax_.x_prev = ax_.x;
  ay_.x_prev = ay_.x;
}

void PreviewController::Step(Axis& a, const double* ref) const {
  // Katayama's incremental law on the current window (see the class comment).
  const double e = c_.dot(a.x) - ref[0];
  double preview = 0.0;
  const double* gp = gains_.gp.data();
  for (int j = 0; j < n_; ++j) preview += gp[j] * (ref[j + 1] - ref[j]);
  const double u = a.u_prev - gains_.ks * e - gains_.kx.dot(a.x - a.x_prev) - preview;
  a.x_prev = a.x;
  a.x = a_ * a.x + b_ * u;
  a.u_prev = u;
}

void PreviewController::Update(const double* ref_x, const double* ref_y) {
  Step(ax_, ref_x);
  Step(ay_, ref_y);
}

Eigen::Vector2d PreviewController::zmp() const { return {c_.dot(ax_.x), c_.dot(ay_.x)}; }

}  // namespace footfall::control
