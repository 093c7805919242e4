#include "footfall/sim/vio_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace footfall::sim {

void VioOptions::Validate() const {
  auto check = [](const char* field, double v, bool ok) {
    if (ok) return;
    std::ostringstream os;
    os << "VioOptions." << field << " = " << v << ": must be finite and "
       << (std::string(field) == "rate_hz" ? "> 0" : ">= 0");
    throw std::invalid_argument(os.str());
  };
  check("rate_hz", rate_hz, rate_hz > 0 && std::isfinite(rate_hz));
  check("position_noise_m", position_noise_m, position_noise_m >= 0 && std::isfinite(position_noise_m));
  check("orientation_noise_rad", orientation_noise_rad,
        orientation_noise_rad >= 0 && std::isfinite(orientation_noise_rad));
  check("position_random_walk", position_random_walk,
        position_random_walk >= 0 && std::isfinite(position_random_walk));
  check("yaw_random_walk", yaw_random_walk, yaw_random_walk >= 0 && std::isfinite(yaw_random_walk));
}

VioModel::VioModel(const VioOptions& options) : options_(options) {
  options_.Validate();
  Reset(options_.seed);
}

void VioModel::Reset(std::uint64_t seed) {
  rng_.seed(seed);
  started_ = false;
  drift_t_.setZero();
  drift_yaw_ = 0;
}

// Box-Muller on the raw 64-bit stream, so the sequence is the same on every standard library.
double VioModel::Normal() {
  const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  const double u2 = static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

Eigen::Isometry3d VioModel::Update(double t, const Eigen::Isometry3d& truth) {
  if (!started_) {
    started_ = true;
    last_t_ = t;
    pivot_ = truth.translation();
  }
  const double dt = std::max(0.0, t - last_t_);
  last_t_ = std::max(last_t_, t);
  if (dt > 0) {
    const double s = std::sqrt(dt);
    for (int k = 0; k < 3; ++k) drift_t_[k] += s * options_.position_random_walk * Normal();
    drift_yaw_ += s * options_.yaw_random_walk * Normal();
  }
  Eigen::Isometry3d drift = Eigen::Isometry3d::Identity();
  drift.linear() = Eigen::AngleAxisd(drift_yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  drift.translation() = pivot_ - drift.linear() * pivot_ + drift_t_;

  Eigen::Isometry3d noise = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d w(Normal(), Normal(), Normal());
  const Eigen::Vector3d r = options_.orientation_noise_rad * w;
  if (r.norm() > 0) noise.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  const Eigen::Vector3d p(Normal(), Normal(), Normal());
  Eigen::Isometry3d out = drift * truth * noise;
  out.translation() += options_.position_noise_m * p;
  return out;
}

}  // namespace footfall::sim
