// The scenario judge (issue 3): decides, from the simulator's truth, whether a run has
// fallen, misstepped, succeeded or timed out.
//   fall:    the pelvis is less than min_pelvis_height_m above the lower sole, or below
//            min_pelvis_z_m in the world, or a link other than a foot touches terrain;
//   misstep: a foot touches forbidden ground (the floor when the scenario forbids it, or
//            a box marked forbidden);
//   success: the pelvis reaches the goal with both feet on (allowed) terrain: past goal.x
//            for a line goal, within goal.radius of (goal.x, goal.y) in the x-y plane for
//            a point goal;
//   timeout: time_limit_s passed first.
// The first verdict other than kRunning sticks.
#pragma once

#include <optional>
#include <string>

#include "footfall/sim/depth_camera.hpp"
#include "footfall/sim/robot_io.hpp"
#include "footfall/sim/scenario.hpp"

namespace footfall::sim {

enum class Outcome { kRunning, kSuccess, kFall, kMisstep, kTimeout };

/// "running", "success", "fall", "misstep", "timeout" (the report's `outcome` strings).
const char* OutcomeName(Outcome outcome);

struct JudgeOptions {
  double min_pelvis_height_m = 0.45;  ///< pelvis above the lower sole, m (standing: 0.768)
  double min_pelvis_z_m = 0.35;       ///< absolute pelvis height floor, m
  /// Ignore a misstep or a non-foot contact shorter than this, s (0 = judge at once).
  double grace_s = 0.0;

  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

struct Verdict {
  Outcome outcome = Outcome::kRunning;
  std::string reason;   ///< human readable, "" while running
  double time_s = 0.0;  ///< when the verdict was reached
};

class Judge {
 public:
  Judge(const Scenario& scenario, const JudgeOptions& options = {});

  /// Judges one sample; returns the (sticky) verdict. Allocates only when the verdict
  /// changes (the reason string).
  const Verdict& Update(double time_s, const GroundTruth& truth, const ContactState& contacts,
                        const std::vector<Box>* boxes = nullptr);
  const Verdict& verdict() const { return verdict_; }
  /// Largest pelvis x seen, m (the report's distance_m is this minus the start x).
  double max_pelvis_x() const { return max_x_; }

 private:
  void Decide(Outcome o, double t, std::string reason);
  bool GoalReached(const Eigen::Vector3d& pelvis) const;

  double goal_x_, time_limit_s_;
  std::optional<double> goal_y_;  ///< set: a point goal
  double goal_radius_m_;
  JudgeOptions options_;
  Verdict verdict_;
  double max_x_;
  double misstep_since_ = -1, non_foot_since_ = -1;
};

}  // namespace footfall::sim
