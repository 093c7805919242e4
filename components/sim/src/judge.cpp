#include "footfall/sim/judge.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "footfall/sim/depth_camera.hpp"

namespace footfall::sim {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kSuccess: return "success";
    case Outcome::kFall: return "fall";
    case Outcome::kMisstep: return "misstep";
    case Outcome::kTimeout: return "timeout";
  }
  return "error";
}

void JudgeOptions::Validate() const {
  auto reject = [](const char* field, double v, const char* why) {
    std::ostringstream os;
    os << "JudgeOptions." << field << " = " << v << ": " << why;
    throw std::invalid_argument(os.str());
  };
  if (!(min_pelvis_height_m > 0)) reject("min_pelvis_height_m", min_pelvis_height_m, "must be > 0");
  if (!(grace_s >= 0)) reject("grace_s", grace_s, "must be >= 0");
}

Judge::Judge(const Scenario& scenario, const JudgeOptions& options)
    : goal_x_(scenario.goal_x), time_limit_s_(scenario.time_limit_s), goal_y_(scenario.goal_y),
      goal_radius_m_(scenario.goal_radius_m), options_(options), max_x_(scenario.robot.x) {
  options_.Validate();
}

bool Judge::GoalReached(const Eigen::Vector3d& pelvis) const {
  if (!goal_y_) return pelvis.x() > goal_x_;
  return std::hypot(pelvis.x() - goal_x_, pelvis.y() - *goal_y_) <= goal_radius_m_;
}

void Judge::Decide(Outcome o, double t, std::string reason) {
  verdict_.outcome = o;
  verdict_.time_s = t;
  verdict_.reason = std::move(reason);
}

const Verdict& Judge::Update(double t, const GroundTruth& truth, const ContactState& c,
                             const std::vector<Box>* boxes) {
  if (verdict_.outcome != Outcome::kRunning) return verdict_;
  const Eigen::Vector3d pelvis = truth.pelvis.translation();
  max_x_ = std::max(max_x_, pelvis.x());
  const double lower_sole =
      std::min(truth.left_sole.translation().z(), truth.right_sole.translation().z());
  auto box_name = [boxes](int i) -> std::string {
    return boxes && i >= 0 && i < static_cast<int>(boxes->size()) ? (*boxes)[i].name
                                                                  : std::to_string(i);
  };

  if (pelvis.z() - lower_sole < options_.min_pelvis_height_m || pelvis.z() < options_.min_pelvis_z_m) {
    std::ostringstream os;
    os << "pelvis at z = " << pelvis.z() << " m, " << pelvis.z() - lower_sole
       << " m above the lower sole";
    Decide(Outcome::kFall, t, os.str());
    return verdict_;
  }
  if (c.non_foot_on_terrain) {
    if (non_foot_since_ < 0) non_foot_since_ = t;
    if (t - non_foot_since_ >= options_.grace_s) {
      Decide(Outcome::kFall, t,
             std::string(c.non_foot_link) + " touches terrain '" + box_name(c.non_foot_box) + "'");
      return verdict_;
    }
  } else {
    non_foot_since_ = -1;
  }
  if (c.foot_on_forbidden[0] || c.foot_on_forbidden[1]) {
    if (misstep_since_ < 0) misstep_since_ = t;
    if (t - misstep_since_ >= options_.grace_s) {
      Decide(Outcome::kMisstep, t,
             std::string(c.foot_on_forbidden[0] ? "left" : "right") + " foot touches forbidden ground");
      return verdict_;
    }
  } else {
    misstep_since_ = -1;
  }
  if (GoalReached(pelvis) && c.foot_on_terrain[0] && c.foot_on_terrain[1]) {
    std::ostringstream os;
    if (goal_y_)
      os << "pelvis within " << goal_radius_m_ << " m of the goal (" << goal_x_ << ", " << *goal_y_
         << ") with both feet on terrain";
    else
      os << "pelvis past goal x = " << goal_x_ << " m with both feet on terrain";
    Decide(Outcome::kSuccess, t, os.str());
    return verdict_;
  }
  if (t >= time_limit_s_) {
    std::ostringstream os;
    os << "time limit " << time_limit_s_ << " s reached at pelvis x = " << pelvis.x() << " m";
    Decide(Outcome::kTimeout, t, os.str());
  }
  return verdict_;
}

}  // namespace footfall::sim
