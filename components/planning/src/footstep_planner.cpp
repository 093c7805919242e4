#include "footfall/planning/footstep_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/grid_lookup.hpp"

namespace footfall::planning {
namespace {

double NowUs() {
  return std::chrono::duration<double, std::micro>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void Format(char* buf, std::size_t size, const char* fmt, ...) {
  if (size == 0) return;
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, size, fmt, args);
  va_end(args);
}

bool Finite(double v) { return std::isfinite(v); }

// Clears what a previous plan left in *out (no allocation: fixed arrays).
void ResetResult(PlanResult* out) {
  out->status = PlanStatus::kNoFeasiblePlan;
  out->num_steps = 0;
  out->reason[0] = '\0';
  out->objective = 0.0;
  out->safety = 0.0;
  out->samples = 0;
  out->valid_samples = 0;
  out->tree_nodes = 0;
  out->planning_time_us = 0.0;
  out->time_budget_hit = false;
  out->revised = false;
  out->first_invalid = -1;
  out->kept_steps = 0;
  out->rejections.fill(0);
}

}  // namespace

const char* ToString(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kNoFeasiblePlan: return "no feasible plan";
    case PlanStatus::kRejected: return "rejected";
  }
  return "unknown";
}

namespace {
const PlannerOptions& Validated(const PlannerOptions& o) {
  ValidateOptions(o);
  return o;
}
}  // namespace

FootstepPlanner::FootstepPlanner(const PlannerOptions& options)
    : options_(Validated(options)),
      points_(options_.foot, options_.test_points),
      region_(options_.limits, options_.forward_sampling_bias),
      validity_(options_, points_),
      adjustment_(options_),
      safety_(options_.safety, points_),
      tree_(options_.max_nodes, kMaxPlanSteps,
            options_.depth_balanced_selection ? FootstepTree::Selection::kUniformDepth
                                              : FootstepTree::Selection::kUniformNode),
      rng_(options_.seed) {
  candidates_.reserve(static_cast<std::size_t>(options_.max_nodes));
}

bool FootstepPlanner::ValidateRequest(const PlanRequest& r, const terrain::SteppableGeometry& map,
                                      char* reason, std::size_t n) const {
  const Footstep& s = r.stance;
  if (!Finite(s.x) || !Finite(s.y) || !Finite(s.z) || !Finite(s.yaw)) {
    Format(reason, n, "request.stance pose is not finite (x %g, y %g, z %g, yaw %g)", s.x, s.y,
           s.z, s.yaw);
    return false;
  }
  if (s.side != Side::kLeft && s.side != Side::kRight) {
    Format(reason, n, "request.stance.side = %d is neither left (0) nor right (1)",
           static_cast<int>(s.side));
    return false;
  }
  if (!Finite(r.command_vx) || !Finite(r.command_vy)) {
    Format(reason, n, "request.command is not finite (vx %g, vy %g)", r.command_vx, r.command_vy);
    return false;
  }
  if (!Finite(r.time_s)) {
    Format(reason, n, "request.time_s = %g is not finite", r.time_s);
    return false;
  }
  if (!Finite(r.desired_step_advance) || r.desired_step_advance < 0) {
    Format(reason, n, "request.desired_step_advance = %g must be >= 0 (0 = default)",
           r.desired_step_advance);
    return false;
  }
  if (r.max_steps != 0 && (r.max_steps < options_.min_steps || r.max_steps > kMaxPlanSteps)) {
    Format(reason, n, "request.max_steps = %d must be 0 (default %d) or in [%d, %d]", r.max_steps,
           options_.max_steps, options_.min_steps, kMaxPlanSteps);
    return false;
  }
  const terrain::TerrainGrid& g = map.grid;
  if (g.empty()) {
    Format(reason, n, "terrain map has no grid cells (width %d, height %d)", g.width, g.height);
    return false;
  }
  const std::size_t cells = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  if (!Finite(g.resolution) || g.resolution <= 0 || !Finite(g.origin_x) || !Finite(g.origin_y) ||
      g.region.size() != cells || g.surface_z.size() != cells || g.edge_distance.size() != cells) {
    Format(reason, n,
           "terrain map grid is inconsistent (resolution %g, %d x %d cells, layers %zu/%zu/%zu)",
           g.resolution, g.width, g.height, g.region.size(), g.surface_z.size(),
           g.edge_distance.size());
    return false;
  }
  if (!Finite(map.stamp_s)) {
    Format(reason, n, "terrain map stamp %g is not finite", map.stamp_s);
    return false;
  }
  const double age = r.time_s - map.stamp_s;
  if (age > options_.max_map_age_s) {
    Format(reason, n, "terrain map is %.3f s old (stamp %.3f s, request %.3f s), limit %.3f s", age,
           map.stamp_s, r.time_s, options_.max_map_age_s);
    return false;
  }
  if (-age > options_.max_map_future_s) {
    Format(reason, n, "terrain map stamp %.3f s is %.3f s after the request (%.3f s), limit %.3f s",
           map.stamp_s, -age, r.time_s, options_.max_map_future_s);
    return false;
  }
  const double x1 = g.origin_x + g.width * g.resolution, y1 = g.origin_y + g.height * g.resolution;
  const double ox = std::max({g.origin_x - s.x, 0.0, s.x - x1});
  const double oy = std::max({g.origin_y - s.y, 0.0, s.y - y1});
  const double off = std::hypot(ox, oy);
  if (off > options_.max_stance_distance_from_grid) {
    Format(reason, n,
           "request.stance (%.3f, %.3f) is %.3f m outside the map grid [%.3f, %.3f] x [%.3f, %.3f],"
           " limit %.3f m",
           s.x, s.y, off, g.origin_x, x1, g.origin_y, y1, options_.max_stance_distance_from_grid);
    return false;
  }
  return true;
}

FootstepPlanner::Direction FootstepPlanner::CommandDirection(const PlanRequest& r) const {
  Direction d;
  const double v = std::hypot(r.command_vx, r.command_vy);
  if (v > 1e-6) {
    d.fx = r.command_vx / v;
    d.fy = r.command_vy / v;
    d.heading = std::atan2(d.fy, d.fx);
  } else {
    d.heading = r.stance.yaw;  // no command: keep the feet's heading, no forward bias
  }
  d.advance = r.desired_step_advance > 0 ? r.desired_step_advance
                                         : options_.objective.desired_step_advance;
  return d;
}

double FootstepPlanner::Objective(const FootstepTree::Node& n) const {
  // J = f_safety (Eq. 2) + forward bias - yaw cost (see ForwardTerm).
  const ObjectiveOptions& o = options_.objective;
  return n.safety_sum + o.forward_weight * n.forward_sum - o.yaw_weight * n.yaw_cost_sum;
}

double FootstepPlanner::ForwardTerm(const Footstep& support, const Footstep& step,
                                    const Direction& d) const {
  // The forward bias per step: the advance of the new foot over its support foot along the
  // commanded direction, in units of the desired advance and saturated at 1, so a step
  // longer than asked earns nothing and a short (shuffling) step loses.
  if (d.fx == 0.0 && d.fy == 0.0) return 0.0;
  const double a = (step.x - support.x) * d.fx + (step.y - support.y) * d.fy;
  return std::min(a / d.advance, 1.0);
}

double FootstepPlanner::StepTerm(const Footstep& support, const Footstep& step,
                                  const Direction& d) const {
  const ObjectiveOptions& o = options_.objective;
  return step.safety + o.forward_weight * ForwardTerm(support, step, d) -
         o.yaw_weight * std::abs(WrapAngle(step.yaw - d.heading));
}

void FootstepPlanner::RefinePath(const Footstep& root, Footstep* steps, int n, const Direction& d,
                                 const terrain::SteppableGeometry& map) {
  // Random local search on p*: move one step a little; keep the move when the step stays
  // reachable and valid from its predecessor, its successor from it, and J rises. The tree's
  // samples are coarse (one in a few hundred lands on a stone); this polishes the winner.
  if (n <= 0) return;
  for (int it = 0; it < options_.refine_iterations; ++it) {
    const int m = rng_.Index(n);
    const Footstep& prev = m == 0 ? root : steps[m - 1];
    Footstep q = steps[m];
    q.x += rng_.Uniform(-options_.refine_step, options_.refine_step);
    q.y += rng_.Uniform(-options_.refine_step, options_.refine_step);
    q.yaw = WrapAngle(q.yaw + rng_.Uniform(-options_.refine_yaw, options_.refine_yaw));
    if (!region_.Contains(prev, q) || validity_.Test(&q, prev, map) != Validity::kValid) continue;
    q.safety = safety_.Score(q, map);
    double gain = StepTerm(prev, q, d) - StepTerm(prev, steps[m], d);
    Footstep next;
    if (m + 1 < n) {
      next = steps[m + 1];
      if (!region_.Contains(q, next) || validity_.Test(&next, q, map) != Validity::kValid) continue;
      next.safety = steps[m + 1].safety;
      gain += StepTerm(q, next, d) - StepTerm(steps[m], steps[m + 1], d);
    }
    if (gain <= 1e-9) continue;
    steps[m] = q;
    if (m + 1 < n) steps[m + 1] = next;  // same pose; its z is re-read against the new support
  }
}

int FootstepPlanner::GrowAndSelect(const Footstep& root, int steps_wanted, const Direction& dir,
                                   std::uint64_t seed, const terrain::SteppableGeometry& map,
                                   PlanResult* out, const Footstep* hint) {
  tree_.Reset(root, steps_wanted);  // Algorithm 1, line 1
  rng_.Seed(seed);
  adjusted_ = 0;
  const double t0 = NowUs();
  int samples = 0, valid = 0;
  int best_depth = 0, last_gain = 0;
  double best_j = 0.0;
  if (hint != nullptr && steps_wanted > 0) {
    // A known candidate (the old landing carried with its stone): in T from the start, so
    // the sampling grows paths from it too. Not a sample: the counts stay the draws'.
    Footstep q = *hint;
    q.side = root.side == Side::kLeft ? Side::kRight : Side::kLeft;
    const Heading h_root = tree_.node(0).heading, h_q = Heading::Of(q.yaw);
    if (region_.Contains(root, h_root, q) && validity_.Test(&q, h_q, root, h_root, map) == Validity::kValid) {
      q.safety = safety_.Score(q, h_q, map);
      const int id = tree_.Insert(0, q, h_q, std::abs(WrapAngle(q.yaw - dir.heading)), ForwardTerm(root, q, dir));
      tree_.node(id).objective = Objective(tree_.node(id));
      best_depth = 1;
      best_j = tree_.node(id).objective;
    }
  }
  // Algorithm 1, line 2: the termination condition (sample budget, tree capacity, time).
  for (; samples < options_.max_samples && !tree_.full(); ++samples) {
    if ((samples & 15) == 15 && NowUs() - t0 > options_.time_budget_us) {
      out->time_budget_hit = true;
      break;
    }
    if (options_.stall_samples > 0 && best_depth == steps_wanted &&
        samples - last_gain >= options_.stall_samples) {
      break;  // anytime answer good enough: no gain for stall_samples samples
    }
    const int sup = tree_.RandomSupportFootstep(rng_);                          // line 3
    const Footstep& q_sup = tree_.node(sup).step;
    const Heading h_sup = tree_.node(sup).heading;
    Heading h_rand;
    Footstep q_rand = region_.RandomFootstep(q_sup, h_sup, dir.fx, dir.fy, rng_, &h_rand);  // 4
    Validity v = validity_.Test(&q_rand, h_rand, q_sup, h_sup, map);            // line 5
    if (v != Validity::kValid && v != Validity::kSolesOverlap && options_.adjust_iterations > 0) {
      // Footfall: pull the sample inside its stone, aiming a random depth in; if that fails
      // (overshoot on a narrow stone, or a sole skewed to the stone), once more from the
      // drawn sample, aiming just inside and squaring the sole to the nearest edge.
      const double depth = rng_.Uniform(0.0, options_.adjust_depth);
      const Footstep drawn = q_rand;
      const Heading drawn_h = h_rand;
      if (adjustment_.PullInside(&q_rand, &h_rand, map, depth) &&
          region_.Contains(q_sup, h_sup, q_rand)) {
        v = validity_.Test(&q_rand, h_rand, q_sup, h_sup, map);
      }
      if (v != Validity::kValid && (depth > 0.0 || options_.adjust_max_yaw > 0.0)) {
        q_rand = drawn;
        h_rand = drawn_h;
        if (adjustment_.PullInside(&q_rand, &h_rand, map, 0.0, true) &&
            region_.Contains(q_sup, h_sup, q_rand)) {
          v = validity_.Test(&q_rand, h_rand, q_sup, h_sup, map);
        }
      }
      if (v == Validity::kValid) ++adjusted_;
    }
    if (v != Validity::kValid) {
      ++out->rejections[static_cast<std::size_t>(v)];
      continue;
    }
    q_rand.safety = safety_.Score(q_rand, h_rand, map);  // Eq. 2, this foot's term
    const double yaw_cost = std::abs(WrapAngle(q_rand.yaw - dir.heading));
    const double forward = ForwardTerm(q_sup, q_rand, dir);
    const int id = tree_.Insert(sup, q_rand, h_rand, yaw_cost, forward);        // lines 6-7
    const FootstepTree::Node& n = tree_.node(id);
    tree_.node(id).objective = Objective(n);
    if (n.depth > best_depth || (n.depth == best_depth && n.objective > best_j + 1e-3)) {
      best_depth = n.depth;
      best_j = n.objective;
      last_gain = samples;
    }
    ++valid;
  }
  out->samples += samples;
  out->valid_samples += valid;
  out->tree_nodes = tree_.size();
  tree_.FootstepPathCandidates(&candidates_);                                   // line 10
  const int best = tree_.BestFootstepPath(candidates_);                         // line 11
  const int added = tree_.ExtractPath(best, &out->steps[static_cast<std::size_t>(out->num_steps)],
                                      kMaxPlanSteps - out->num_steps);
  Footstep* first = &out->steps[static_cast<std::size_t>(out->num_steps)];
  if (options_.refine_iterations > 0 && added > 0) RefinePath(root, first, added, dir, map);
  out->num_steps += added;
  out->objective = 0.0;
  const Footstep* prev = &root;
  for (int i = 0; i < added; ++i) {
    out->objective += StepTerm(*prev, first[i], dir);
    prev = &first[i];
  }
  return added;
}

namespace {

// "most rejections: <reason> (<count>)", for a no-feasible-plan message.
Validity MostRejections(const PlanResult& r) {
  int best = 1;
  for (int i = 2; i < static_cast<int>(Validity::kCount); ++i) {
    if (r.rejections[static_cast<std::size_t>(i)] > r.rejections[static_cast<std::size_t>(best)]) best = i;
  }
  return static_cast<Validity>(best);
}

void FinishSteps(PlanResult* out) {
  out->safety = 0.0;
  for (int i = 0; i < out->num_steps; ++i) out->safety += out->steps[static_cast<std::size_t>(i)].safety;
}

}  // namespace

PlanStatus FootstepPlanner::Plan(const PlanRequest& request, const terrain::SteppableGeometry& map,
                                 PlanResult* out) {
  const double t0 = NowUs();
  ResetResult(out);
  if (!ValidateRequest(request, map, out->reason.data(), out->reason.size())) {
    out->status = PlanStatus::kRejected;
    out->planning_time_us = NowUs() - t0;
    return out->status;
  }
  const int wanted = request.max_steps > 0 ? request.max_steps : options_.max_steps;
  const std::uint64_t seed = request.seed != 0 ? request.seed : options_.seed;
  const Direction dir = CommandDirection(request);
  GrowAndSelect(request.stance, wanted, dir, seed, map, out);
  if (out->num_steps < options_.min_steps) {
    const Validity most = MostRejections(*out);
    Format(out->reason.data(), out->reason.size(),
           "no feasible plan: the best footstep path has %d step(s), at least %d needed "
           "(%d samples, %d valid%s; most rejected: %s, %d)",
           out->num_steps, options_.min_steps, out->samples, out->valid_samples,
           map.empty ? ", map has nothing steppable" : "", ToString(most),
           out->rejections[static_cast<std::size_t>(most)]);
    out->num_steps = 0;
    out->status = PlanStatus::kNoFeasiblePlan;
  } else {
    out->status = PlanStatus::kOk;
    FinishSteps(out);
  }
  out->planning_time_us = NowUs() - t0;
  return out->status;
}

Validity FootstepPlanner::CheckStep(const Footstep& prev, const Footstep& step,
                                    const terrain::SteppableGeometry& map, Footstep* tested) const {
  *tested = step;
  if (!region_.Contains(prev, step)) return Validity::kOutOfReach;
  Validity v = validity_.Test(tested, Heading::Of(step.yaw), prev, Heading::Of(prev.yaw), map,
                              options_.min_edge_distance - options_.replan_edge_slack);
  if (v == Validity::kValid && std::abs(tested->z - step.z) > options_.replan_height_tolerance) {
    v = Validity::kSurfaceMoved;
  }
  return v;
}

PlanCheck FootstepPlanner::CheckPlan(const Footstep& stance, const Footstep* steps, int n,
                                     const terrain::SteppableGeometry& map) const {
  PlanCheck c;
  const Footstep* prev = &stance;
  for (int i = 0; i < n; ++i) {
    Footstep q;
    const Validity v = CheckStep(*prev, steps[i], map, &q);
    if (v != Validity::kValid) {
      c.valid = false;
      c.first_invalid = i;
      c.why = v;
      return c;
    }
    prev = &steps[i];
  }
  return c;
}

double FootstepPlanner::Overhang(const Footstep& step, const terrain::SteppableGeometry& map) const {
  // The sole shrunk by `inset` on every side, sampled at the validity points scaled toward
  // the centre; a point is carried by any steppable cell at the planned height (region ids
  // are ignored: they are per map). A point outside the map's grid was not seen and counts
  // as carried: a landing sliding out of the camera's view is not a stone moving away. The first inset at which every point is carried is the
  // overhang; 5 mm steps (half a map cell) up to half the sole's width.
  const terrain::TerrainGrid& grid = map.grid;
  const GridLookup lookup(grid);
  const Heading h = Heading::Of(step.yaw);
  const double half_l = 0.5 * options_.foot.length, half_w = 0.5 * options_.foot.width;
  const double tol = options_.replan_height_tolerance;
  constexpr double kStep = 0.005;
  const int levels = static_cast<int>(std::floor(half_w / kStep + 1e-9));
  for (int k = 0; k <= levels; ++k) {
    const double inset = k * kStep;
    const double sx = std::max(0.0, half_l - inset) / half_l, sy = std::max(0.0, half_w - inset) / half_w;
    bool carried = true;
    for (const TestPoints::Point& p : points_.validity()) {
      const double px = p.x * sx, py = p.y * sy;
      const int i = lookup.Index(step.x + h.c * px - h.s * py, step.y + h.s * px + h.c * py);
      if (i < 0) continue;  // outside the map: not seen, no evidence either way
      const std::size_t idx = static_cast<std::size_t>(i);
      const float z = grid.surface_z[idx];
      if (grid.region[idx] == terrain::TerrainGrid::kNoRegion || !std::isfinite(z) ||
          std::abs(static_cast<double>(z) - step.z) > tol) {
        carried = false;
        break;
      }
    }
    if (carried) return inset;
  }
  return half_w;
}

SupportReach FootstepPlanner::Reach(const Footstep& step, const terrain::SteppableGeometry& map) const {
  // Rays from the sole's centre along its axes, in 5 mm steps (half a 1 cm cell), carried
  // as in Overhang: steppable, at the planned height, any region.
  SupportReach r;
  const terrain::TerrainGrid& grid = map.grid;
  const GridLookup lookup(grid);
  const double tol = options_.replan_height_tolerance;
  auto carried = [&](double x, double y, bool* outside) {
    const int i = lookup.Index(x, y);
    *outside = i < 0;
    if (i < 0) return false;
    const std::size_t idx = static_cast<std::size_t>(i);
    const float z = grid.surface_z[idx];
    return grid.region[idx] != terrain::TerrainGrid::kNoRegion && std::isfinite(z) &&
           std::abs(static_cast<double>(z) - step.z) <= tol;
  };
  bool outside = false;
  if (!carried(step.x, step.y, &outside)) return r;  // nothing under the centre: no evidence
  const Heading h = Heading::Of(step.yaw);
  const double ux[4] = {h.c, -h.c, -h.s, h.s}, uy[4] = {h.s, -h.s, h.c, -h.c};
  constexpr double kStep = 0.005;
  const int n = static_cast<int>(std::floor(SupportReach::kMaxReach / kStep + 1e-9));
  for (int k = 0; k < 4; ++k) {
    for (int j = 1; j <= n; ++j) {
      const double d = j * kStep;
      if (carried(step.x + d * ux[k], step.y + d * uy[k], &outside)) continue;
      if (!outside) {
        r.m[static_cast<std::size_t>(k)] = d;
        r.seen[static_cast<std::size_t>(k)] = true;
      }
      break;
    }
  }
  return r;
}

void FootstepPlanner::AssessPlan(const Footstep& stance, const Footstep* steps, int n,
                                 const terrain::SteppableGeometry& map, PlanAssessment* out) const {
  out->n = std::clamp(n, 0, kMaxPlanSteps);
  out->first_invalid = -1;
  const Footstep* prev = &stance;
  for (int i = 0; i < out->n; ++i) {
    StepAssessment& a = out->steps[static_cast<std::size_t>(i)];
    Footstep q;
    a.why = CheckStep(*prev, steps[i], map, &q);
    if (a.why != Validity::kValid && out->first_invalid < 0) out->first_invalid = i;
    a.overhang_m = Overhang(steps[i], map);
    a.reach = Reach(steps[i], map);
    // Eq. 2 on the region the new map has under the sole centre (the step's own when valid).
    if (a.why != Validity::kValid) {
      const int c = GridLookup(map.grid).Index(q.x, q.y);
      q.region = c < 0 ? terrain::TerrainGrid::kNoRegion : map.grid.region[static_cast<std::size_t>(c)];
    }
    a.safety = q.region < 0 ? 0.0 : safety_.Score(q, map);
    prev = &steps[i];
  }
}

PlanStatus FootstepPlanner::Replan(const PlanRequest& request, const Footstep* previous, int n,
                                   const terrain::SteppableGeometry& map, PlanResult* out,
                                   int replan_from, const Footstep* landing_hint) {
  const double t0 = NowUs();
  ResetResult(out);
  if (!ValidateRequest(request, map, out->reason.data(), out->reason.size())) {
    out->status = PlanStatus::kRejected;
    out->planning_time_us = NowUs() - t0;
    return out->status;
  }
  const int wanted = request.max_steps > 0 ? request.max_steps : options_.max_steps;
  n = std::clamp(n, 0, kMaxPlanSteps);
  PlanCheck check = CheckPlan(request.stance, previous, n, map);
  if (replan_from >= 0 && replan_from < n && (check.valid || replan_from < check.first_invalid)) {
    check.valid = false;  // asked to replan from a step that still stands
    check.first_invalid = replan_from;
    check.why = Validity::kValid;
  }
  // The steps that still stand, re-scored on the new map (their region ids are per map).
  int kept = check.valid ? n : check.first_invalid;
  kept = std::min(kept, wanted);
  const Footstep* prev = &request.stance;
  for (int i = 0; i < kept; ++i) {
    Footstep q = previous[i];
    validity_.Test(&q, Heading::Of(q.yaw), *prev, Heading::Of(prev->yaw), map,
                   options_.min_edge_distance - options_.replan_edge_slack);  // as CheckPlan
    q.z = previous[i].z;
    q.safety = safety_.Score(q, map);
    out->steps[static_cast<std::size_t>(i)] = q;
    prev = &previous[i];
  }
  out->num_steps = kept;
  out->kept_steps = kept;
  if (check.valid && kept == n && kept >= options_.min_steps) {
    out->status = PlanStatus::kOk;
    FinishSteps(out);
    out->planning_time_us = NowUs() - t0;
    return out->status;
  }
  out->revised = true;
  out->first_invalid = check.valid ? n : check.first_invalid;
  const std::uint64_t seed = request.seed != 0 ? request.seed : options_.seed;
  const Direction dir = CommandDirection(request);
  // The hint is a candidate for the first replanned step, step `kept`: from the last kept
  // step, or from the stance foot when nothing is kept (then also in the fallback below).
  const Footstep* hint = landing_hint != nullptr && Finite(landing_hint->x) && Finite(landing_hint->y) &&
                                 Finite(landing_hint->z) && Finite(landing_hint->yaw)
                             ? landing_hint
                             : nullptr;
  if (kept > 0 && kept < wanted) {
    GrowAndSelect(out->steps[static_cast<std::size_t>(kept - 1)], wanted - kept, dir, seed, map, out, hint);
  }
  if (out->num_steps < std::max(options_.min_steps, std::min(wanted, kept + 1))) {
    // Keeping the valid steps did not lead anywhere: replan everything from the stance foot.
    const bool hint_is_landing = kept == 0;
    out->num_steps = 0;
    out->kept_steps = 0;
    GrowAndSelect(request.stance, wanted, dir, seed, map, out, hint_is_landing ? hint : nullptr);
  }
  if (out->num_steps < options_.min_steps) {
    const Validity most = MostRejections(*out);
    Format(out->reason.data(), out->reason.size(),
           "no feasible plan on the new map: step %d of the previous plan is %s (%s) and "
           "the best new path has %d step(s), at least %d needed (%d samples; most rejected: %s)",
           out->first_invalid, check.why == Validity::kValid ? "to be replanned" : "invalid",
           check.why == Validity::kValid ? "asked" : ToString(check.why), out->num_steps, options_.min_steps,
           out->samples, ToString(most));
    out->num_steps = 0;
    out->status = PlanStatus::kNoFeasiblePlan;
  } else {
    out->status = PlanStatus::kOk;
    FinishSteps(out);
    // J of the whole plan, kept steps included.
    out->objective = 0.0;
    const Footstep* p = &request.stance;
    for (int i = 0; i < out->num_steps; ++i) {
      out->objective += StepTerm(*p, out->steps[static_cast<std::size_t>(i)], dir);
      p = &out->steps[static_cast<std::size_t>(i)];
    }
  }
  out->planning_time_us = NowUs() - t0;
  return out->status;
}

}  // namespace footfall::planning
