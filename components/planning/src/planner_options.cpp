#include "footfall/planning/planner_options.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace footfall::planning {
namespace {

void Check(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "PlannerOptions.%s = %g is invalid: %s", field, value, rule);
  throw std::invalid_argument(buf);
}
bool Finite(double v) { return std::isfinite(v); }

}  // namespace

void ValidateOptions(const PlannerOptions& o) {
  Check(Finite(o.foot.length) && o.foot.length > 0, "foot.length", o.foot.length, "must be > 0");
  Check(Finite(o.foot.width) && o.foot.width > 0, "foot.width", o.foot.width, "must be > 0");

  const KinematicLimits& k = o.limits;
  Check(Finite(k.min_step_x), "limits.min_step_x", k.min_step_x, "must be finite");
  Check(Finite(k.max_step_x) && k.max_step_x > k.min_step_x, "limits.max_step_x", k.max_step_x,
        "must be > limits.min_step_x");
  Check(Finite(k.min_step_width) && k.min_step_width > 0, "limits.min_step_width",
        k.min_step_width, "must be > 0 (the swing foot stays on its own side)");
  Check(Finite(k.max_step_width) && k.max_step_width > k.min_step_width, "limits.max_step_width",
        k.max_step_width, "must be > limits.min_step_width");
  Check(Finite(k.max_yaw_out) && k.max_yaw_out >= 0 && k.max_yaw_out < M_PI / 2,
        "limits.max_yaw_out", k.max_yaw_out, "must be in [0, pi/2)");
  Check(Finite(k.max_yaw_in) && k.max_yaw_in >= 0 && k.max_yaw_in < M_PI / 2,
        "limits.max_yaw_in", k.max_yaw_in, "must be in [0, pi/2)");
  Check(k.max_yaw_in + k.max_yaw_out > 0, "limits.max_yaw_out", k.max_yaw_out,
        "max_yaw_in + max_yaw_out must be > 0");
  Check(Finite(k.max_step_up) && k.max_step_up >= 0, "limits.max_step_up", k.max_step_up,
        "must be >= 0");
  Check(Finite(k.max_step_down) && k.max_step_down >= 0, "limits.max_step_down",
        k.max_step_down, "must be >= 0");
  Check(Finite(k.max_slope) && k.max_slope >= 0 && k.max_slope < M_PI / 2, "limits.max_slope",
        k.max_slope, "must be in [0, pi/2)");
  Check(Finite(k.foot_clearance) && k.foot_clearance >= 0, "limits.foot_clearance",
        k.foot_clearance, "must be >= 0");

  const TestPointOptions& t = o.test_points;
  Check(t.validity_nx >= 2 && t.validity_nx <= 16, "test_points.validity_nx", t.validity_nx,
        "must be in [2, 16] (the corners are always tested)");
  Check(t.validity_ny >= 2 && t.validity_ny <= 16, "test_points.validity_ny", t.validity_ny,
        "must be in [2, 16]");
  Check(t.score_nx >= 1 && t.score_nx <= 32, "test_points.score_nx", t.score_nx,
        "must be in [1, 32]");
  Check(t.score_ny >= 1 && t.score_ny <= 32, "test_points.score_ny", t.score_ny,
        "must be in [1, 32]");
  Check(Finite(t.score_margin) && t.score_margin >= 0, "test_points.score_margin",
        t.score_margin, "must be >= 0");
  Check(Finite(t.rbf_sigma) && t.rbf_sigma > 0, "test_points.rbf_sigma", t.rbf_sigma,
        "must be > 0");
  Check(o.safety.mode == SafetyMode::kIndicator || o.safety.mode == SafetyMode::kEdgeDistance,
        "safety.mode", static_cast<double>(o.safety.mode), "must be kIndicator or kEdgeDistance");
  Check(Finite(o.safety.edge_saturation) && o.safety.edge_saturation > 0,
        "safety.edge_saturation", o.safety.edge_saturation, "must be > 0");

  const ObjectiveOptions& j = o.objective;
  Check(Finite(j.forward_weight) && j.forward_weight >= 0, "objective.forward_weight",
        j.forward_weight, "must be >= 0");
  Check(Finite(j.desired_step_advance) && j.desired_step_advance > 0,
        "objective.desired_step_advance", j.desired_step_advance, "must be > 0");
  Check(Finite(j.yaw_weight) && j.yaw_weight >= 0, "objective.yaw_weight", j.yaw_weight,
        "must be >= 0");

  Check(o.min_steps >= 1 && o.min_steps <= kMaxPlanSteps, "min_steps", o.min_steps,
        "must be in [1, 8]");
  Check(o.max_steps >= o.min_steps && o.max_steps <= kMaxPlanSteps, "max_steps", o.max_steps,
        "must be in [min_steps, 8]");
  Check(o.max_samples >= 1, "max_samples", o.max_samples, "must be >= 1");
  Check(Finite(o.time_budget_us) && o.time_budget_us > 0, "time_budget_us", o.time_budget_us,
        "must be > 0");
  Check(o.stall_samples >= 0, "stall_samples", o.stall_samples, "must be >= 0");
  Check(o.max_nodes >= 2 && o.max_nodes <= 10000000, "max_nodes", o.max_nodes,
        "must be in [2, 1e7]");
  Check(Finite(o.forward_sampling_bias) && o.forward_sampling_bias >= 0 &&
            o.forward_sampling_bias <= 1,
        "forward_sampling_bias", o.forward_sampling_bias, "must be in [0, 1]");
  Check(o.adjust_iterations >= 0 && o.adjust_iterations <= 4, "adjust_iterations",
        o.adjust_iterations, "must be in [0, 4]");
  Check(Finite(o.max_adjustment) && o.max_adjustment >= 0, "max_adjustment", o.max_adjustment,
        "must be >= 0");
  Check(Finite(o.adjust_depth) && o.adjust_depth >= 0, "adjust_depth", o.adjust_depth,
        "must be >= 0");
  Check(Finite(o.adjust_max_yaw) && o.adjust_max_yaw >= 0 && o.adjust_max_yaw <= M_PI / 4,
        "adjust_max_yaw", o.adjust_max_yaw, "must be in [0, pi/4]");
  Check(o.refine_iterations >= 0, "refine_iterations", o.refine_iterations, "must be >= 0");
  Check(Finite(o.refine_step) && o.refine_step >= 0, "refine_step", o.refine_step, "must be >= 0");
  Check(Finite(o.refine_yaw) && o.refine_yaw >= 0 && o.refine_yaw < 0.5, "refine_yaw",
        o.refine_yaw, "must be in [0, 0.5)");
  Check(Finite(o.min_edge_distance) && o.min_edge_distance >= 0, "min_edge_distance",
        o.min_edge_distance, "must be >= 0");
  Check(Finite(o.plane_tolerance) && o.plane_tolerance > 0, "plane_tolerance",
        o.plane_tolerance, "must be > 0");
  Check(Finite(o.max_map_age_s) && o.max_map_age_s > 0, "max_map_age_s", o.max_map_age_s,
        "must be > 0");
  Check(Finite(o.max_map_future_s) && o.max_map_future_s >= 0, "max_map_future_s",
        o.max_map_future_s, "must be >= 0");
  Check(Finite(o.max_stance_distance_from_grid) && o.max_stance_distance_from_grid >= 0,
        "max_stance_distance_from_grid", o.max_stance_distance_from_grid, "must be >= 0");
  Check(Finite(o.replan_edge_slack) && o.replan_edge_slack >= 0 &&
            o.replan_edge_slack <= o.min_edge_distance,
        "replan_edge_slack", o.replan_edge_slack, "must be in [0, min_edge_distance]");
  Check(Finite(o.replan_height_tolerance) && o.replan_height_tolerance > 0,
        "replan_height_tolerance", o.replan_height_tolerance, "must be > 0");
}

}  // namespace footfall::planning
