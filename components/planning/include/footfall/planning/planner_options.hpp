// Every tunable of the footstep planner (paper Sec. V, Algorithm 1, Eq. 1-2), one struct per
// concern, with defaults and units. FootstepPlanner's constructor validates them.
#pragma once

#include <cstdint>

namespace footfall::planning {

/// Largest plan the planner returns (FootstepPlan.idl bounds steps to 8).
inline constexpr int kMaxPlanSteps = 8;

/// The rectangular sole.
struct FootGeometry {
  double length = 0.22;  ///< m, along the foot's x (toe direction), > 0
  double width = 0.12;   ///< m, > 0
};

/// The kinematic reachable region of one step (Sec. V, Fig. 3a), in the support foot's
/// frame, written for a LEFT swing foot over a right support foot; a right swing foot
/// mirrors it (y and yaw negated).
struct KinematicLimits {
  double min_step_x = -0.10;     ///< m, swing sole centre along the support foot's x
  double max_step_x = 0.35;      ///< m
  double min_step_width = 0.10;  ///< m, lateral centre distance toward the swing side; > 0
                                 ///< keeps the swing foot on its own side (no leg crossing)
  double max_step_width = 0.32;  ///< m
  double max_yaw_out = 0.35;     ///< rad, toe-out of the swing foot relative to the support
  double max_yaw_in = 0.10;      ///< rad, toe-in
  double max_step_up = 0.15;     ///< m, landing surface above the support sole
  double max_step_down = 0.15;   ///< m, below
  double max_slope = 0.26;       ///< rad (15 deg), steepest region a foot may land on
  double foot_clearance = 0.02;  ///< m, smallest gap between the swing and support soles
};

/// Where the test points x_k of Eq. 2 sit, relative to the sole centre (Fig. 3c).
struct TestPointOptions {
  int validity_nx = 3;       ///< validity points: nx x ny grid spanning the sole exactly
  int validity_ny = 3;       ///< (3 x 3 = corners, edge midpoints, centre), each >= 2
  int score_nx = 5;          ///< safety points: nx x ny grid spanning the sole grown by
  int score_ny = 5;          ///< score_margin on every side, each >= 1
  double score_margin = 0.02;  ///< m, >= 0
  double rbf_sigma = 0.30;   ///< m, width of the RBF weight w_k = exp(-|x_k|^2 / (2 sigma^2));
                             ///< wide, so the points near the sole's outline count (docs)
};

/// How a test point scores in Eq. 2.
enum class SafetyMode : std::uint8_t {
  kIndicator = 0,     ///< the paper: w_k * 1(x_k on the foot's region)
  kEdgeDistance = 1,  ///< Footfall: w_k * min(1, edge_distance(x_k) / edge_saturation),
                      ///< a graded indicator from the grid's edge-distance layer
};

struct SafetyOptions {
  SafetyMode mode = SafetyMode::kEdgeDistance;
  double edge_saturation = 0.04;  ///< m, edge distance that counts as fully safe (> 0)
};

/// The path objective J after "more steps first" (Eq. 1 with a forward bias, Sec. VI).
struct ObjectiveOptions {
  double forward_weight = 1.0;         ///< J per step that advances the desired advance along
                                       ///< the command (each step's share saturates at 1)
  double desired_step_advance = 0.25;  ///< m, advance of a foot over its support foot along
                                       ///< the command; more earns nothing (a request may
                                       ///< override it), > 0
  double yaw_weight = 0.3;             ///< J lost per rad of |foot yaw - commanded heading|
};

struct PlannerOptions {
  FootGeometry foot;
  KinematicLimits limits;
  TestPointOptions test_points;
  SafetyOptions safety;
  ObjectiveOptions objective;

  int min_steps = 2;   ///< shortest plan returned as OK (preview control needs 2), >= 1
  int max_steps = 4;   ///< default plan length (a request may ask min_steps..kMaxPlanSteps)

  // Termination of Algorithm 1 (line 2): whichever comes first; the answer is anytime.
  int max_samples = 6000;        ///< RandomFootstep draws per plan, >= 1
  double time_budget_us = 1500;  ///< wall time per plan, us, > 0 (checked every 16 samples)
  /// Footfall: once a path of the full length exists, stop after this many samples without
  /// a better one (the objective rose by less than 1e-3); 0 = never (the paper's budget only).
  int stall_samples = 300;
  int max_nodes = 4096;          ///< tree capacity, preallocated; sampling stops when full
  std::uint64_t seed = 1;        ///< default RNG seed (a request may override it)

  /// Probability that RandomFootstep draws the step length from the half of the reachable
  /// region nearer the commanded direction (0 = the paper's uniform sampling), in [0, 1].
  double forward_sampling_bias = 0.5;

  /// RandomSupportFootstep: false = uniform over the tree's nodes (the paper), true =
  /// uniform over depth levels first (FootstepTree::Selection::kUniformDepth).
  bool depth_balanced_selection = true;

  /// FootholdAdjustment (Footfall, not in the paper): iterations of pulling an invalid
  /// sample whose centre is on a region toward its interior (0 = the paper), in [0, 4].
  int adjust_iterations = 2;
  double max_adjustment = 0.12;  ///< m, largest total pull, >= 0
  double adjust_depth = 0.04;    ///< m, pulled samples aim for a clearance drawn uniformly
                                 ///< in [0, adjust_depth] beyond min_edge_distance, >= 0
  double adjust_max_yaw = 0.15;  ///< rad, largest turn that squares the sole to the nearest
                                 ///< edge during the pull (0 = keep the sampled yaw), >= 0

  /// Footfall: local refinement of the chosen path p* (after BestFootstepPath): this many
  /// random perturbations of one step each (x, y within +-refine_step, yaw within
  /// +-refine_yaw), kept when the path stays valid and J rises (0 = off, the paper).
  int refine_iterations = 200;
  double refine_step = 0.02;   ///< m, >= 0
  double refine_yaw = 0.08;    ///< rad, >= 0

  double min_edge_distance = 0.01;  ///< m, each validity point this far inside its region
                                    ///< (absorbs the grid's cell size), >= 0
  double plane_tolerance = 0.02;    ///< m, surface_z of every validity point within this of
                                    ///< the region's plane ("on one plane")

  // Request validation.
  double max_map_age_s = 0.5;                 ///< reject a map older than the request by more
  double max_map_future_s = 0.05;             ///< reject a map stamped after the request
  double max_stance_distance_from_grid = 0.3; ///< m, stance foot this far outside the grid
  double replan_height_tolerance = 0.02;      ///< m, a planned step whose surface moved more
                                              ///< than this vertically is invalid (CheckPlan)
  double replan_edge_slack = 0.005;           ///< m, CheckPlan accepts validity points this much
                                              ///< nearer the edge than planning does, so a new
                                              ///< map's one-cell edge jitter does not revise a
                                              ///< plan (hysteresis), in [0, min_edge_distance]
};

/// @throws std::invalid_argument naming the first field out of range and its value.
void ValidateOptions(const PlannerOptions& options);

}  // namespace footfall::planning
