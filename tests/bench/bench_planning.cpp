// bench_planning: the footstep planner (paper Sec. V, Algorithm 1) on seeded maps.
//
// For each map: plan 4 steps with the default budgets, timed; a map counts as feasible
// when the planner or a reference (the same planner with 100x the sample budget and no
// time limit) finds a 4-step plan. Every returned step is checked against the ground-truth
// boxes. Two configurations run on the same maps: Footfall's defaults, and the paper's
// (indicator safety score of Eq. 2, uniform sampling), so the improvements are measured.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_report.hpp"
#include "footfall/planning/footstep_planner.hpp"
#include "stepping_stone_maps.hpp"

using footfall::bench::BenchReport;
using footfall::bench::NowUs;
namespace fp = footfall::planning;
namespace ft = footfall::planning::testing;

namespace {

// CPU time of this thread, us: the planner's own cost even when other processes share the
// cores (wall time, the target, also counts preemption).
double ThreadCpuUs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

struct Outcome {
  std::vector<double> time_us;
  std::vector<double> cpu_us;
  std::vector<double> samples;
  std::vector<double> edge_m;     // ground-truth edge distance at each chosen sole centre
  std::vector<double> corner_m;   // ... smallest under the chosen sole's corners
  std::vector<double> random_edge_m, random_corner_m;  // the same for a random valid path
  int maps = 0, feasible = 0, solved = 0, solved_ok_any = 0, wrong = 0, time_hits = 0;
};

fp::PlannerOptions Reference(fp::PlannerOptions o) {
  o.max_samples *= 100;
  o.max_nodes = o.max_samples + 1;
  o.time_budget_us = 1e12;
  o.stall_samples = 0;
  return o;
}

bool StepsOnGroundTruth(const ft::TestScene& s, const fp::PlanResult& r, const fp::PlannerOptions& o,
                        int box_restrict) {
  for (int i = 0; i < r.num_steps; ++i) {
    const fp::Footstep& q = r.steps[static_cast<std::size_t>(i)];
    if (q.region < 0 || q.region >= static_cast<int>(s.boxes.size())) return false;
    if (box_restrict >= 0 && q.region != box_restrict) return false;
    if (!ft::SoleInsideBox(q, s.boxes[static_cast<std::size_t>(q.region)], o.foot.length, o.foot.width)) return false;
  }
  return true;
}

double CornerClearance(const ft::TestScene& s, const fp::Footstep& q, const fp::FootGeometry& f);

void Run(const std::vector<ft::TestScene>& scenes, bool narrow, const fp::PlannerOptions& opts,
         Outcome* out) {
  fp::FootstepPlanner planner(opts);
  fp::FootstepPlanner reference(Reference(opts));
  fp::PlanResult r, rr;
  std::vector<int> candidates;
  fp::Rng pick(7);
  for (const ft::TestScene& s : scenes) {
    fp::PlanRequest req;
    req.stance = s.stance;
    req.time_s = s.map.stamp_s;
    if (narrow) {
      req.command_vx = std::cos(s.boxes[0].yaw);
      req.command_vy = std::sin(s.boxes[0].yaw);
    }
    const double c0 = ThreadCpuUs();
    const double t0 = NowUs();
    const fp::PlanStatus st = planner.Plan(req, s.map, &r);
    const double dt = NowUs() - t0;
    out->cpu_us.push_back(ThreadCpuUs() - c0);
    ++out->maps;
    out->time_us.push_back(dt);
    out->samples.push_back(r.samples);
    out->time_hits += r.time_budget_hit ? 1 : 0;
    const bool full = st == fp::PlanStatus::kOk && r.num_steps == opts.max_steps;
    if (st == fp::PlanStatus::kOk) {
      ++out->solved_ok_any;
      if (!StepsOnGroundTruth(s, r, opts, narrow ? 0 : -1)) ++out->wrong;
      for (int i = 0; i < r.num_steps; ++i) {
        out->edge_m.push_back(s.map.grid.At(r.steps[i].x, r.steps[i].y).edge_distance);
        out->corner_m.push_back(CornerClearance(s, r.steps[i], opts.foot));
      }
      // The paper's red path: any valid path of the same length from the same tree.
      planner.tree().FootstepPathCandidates(&candidates);
      fp::Footstep path[fp::kMaxPlanSteps];
      const int n = planner.tree().ExtractPath(
          candidates[static_cast<std::size_t>(pick.Index(static_cast<int>(candidates.size())))],
          path, fp::kMaxPlanSteps);
      for (int i = 0; i < n; ++i) {
        out->random_edge_m.push_back(s.map.grid.At(path[i].x, path[i].y).edge_distance);
        out->random_corner_m.push_back(CornerClearance(s, path[i], opts.foot));
      }
    }
    bool feasible = full;
    if (!full) {
      feasible = reference.Plan(req, s.map, &rr) == fp::PlanStatus::kOk &&
                 rr.num_steps == opts.max_steps;
    }
    out->feasible += feasible ? 1 : 0;
    out->solved += full ? 1 : 0;
  }
}

// Smallest ground-truth edge distance under the sole's four corners, m.
double CornerClearance(const ft::TestScene& s, const fp::Footstep& q, const fp::FootGeometry& f) {
  const double c = std::cos(q.yaw), sn = std::sin(q.yaw);
  double m = 1e9;
  for (double px : {-0.5 * f.length, 0.5 * f.length}) {
    for (double py : {-0.5 * f.width, 0.5 * f.width}) {
      m = std::min(m, static_cast<double>(
                          s.map.grid.At(q.x + c * px - sn * py, q.y + sn * px + c * py).edge_distance));
    }
  }
  return m;
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  const auto args = footfall::bench::ParseBenchArgs(
      argc, argv, "Footstep planner: time, success and step safety on seeded maps");
  const int n_stones = args.quick ? 50 : 1000;
  const int n_narrow = args.quick ? 20 : 200;
  std::vector<ft::TestScene> stones, beams;
  for (int i = 0; i < n_stones; ++i) stones.push_back(ft::MakeSteppingStones(1000 + i));
  for (int i = 0; i < n_narrow; ++i) beams.push_back(ft::MakeNarrowPath(5000 + i));

  fp::PlannerOptions footfall_opts;  // the defaults
  fp::PlannerOptions paper_opts;
  paper_opts.safety.mode = fp::SafetyMode::kIndicator;
  paper_opts.forward_sampling_bias = 0.0;
  paper_opts.adjust_iterations = 0;
  paper_opts.depth_balanced_selection = false;
  paper_opts.stall_samples = 0;
  paper_opts.refine_iterations = 0;

  { Outcome warm; std::vector<ft::TestScene> w(stones.begin(), stones.begin() + 5); Run(w, false, footfall_opts, &warm); }

  BenchReport report("bench_planning: footstep planner core (paper Sec. V, Alg. 1), one core");
  char budget[200];
  struct Config {
    const char* name;
    fp::PlannerOptions opts;
  };
  // The same planner with the time budget lifted: its success rate is the algorithm's, free
  // of what other processes on the machine do to the wall clock.
  fp::PlannerOptions samples_only = footfall_opts;
  samples_only.time_budget_us = 1e9;
  const Config configs[] = {{"footfall", footfall_opts},
                            {"paper", paper_opts},
                            {"footfall_samples_only", samples_only}};
  for (const Config& c : configs) {
    for (int kind = 0; kind < 2; ++kind) {
      const bool narrow = kind == 1;
      Outcome o;
      Run(narrow ? beams : stones, narrow, c.opts, &o);
      const std::string map_name = narrow ? "narrow" : "stones";
      const std::string prefix = std::string(c.name) + "." + map_name + ".";
      const std::string time_budget = c.opts.time_budget_us >= 1e8
                                          ? std::string("no time limit")
                                          : std::to_string(static_cast<int>(c.opts.time_budget_us)) + " us";
      std::snprintf(budget, sizeof(budget), "4 steps, budgets %d samples / %s, stall %d, %d nodes",
                    c.opts.max_samples, time_budget.c_str(), c.opts.stall_samples, c.opts.max_nodes);
      const std::string setting =
          std::string(budget) + (narrow ? ", 0.3 m beam 3 m, 5 mm grid" : ", 7-10 stones, 1 cm grid") +
          ", " + std::to_string(o.maps) + " maps";
      report.Add(prefix + "plan_time", o.time_us, "us", setting);
      report.Add(prefix + "plan_cpu_time", o.cpu_us, "us", "thread CPU time of the same plans");
      report.Add(prefix + "samples", o.samples, "samples", setting);
      report.AddValue(prefix + "feasible_solved", o.feasible ? 100.0 * o.solved / o.feasible : 0.0,
                      "%", static_cast<std::size_t>(o.feasible),
                      "4-step plan found / maps a 100x-budget reference solves (" +
                          std::to_string(o.solved) + "/" + std::to_string(o.feasible) + ")");
      report.AddValue(prefix + "feasible_maps", 100.0 * o.feasible / o.maps, "%",
                      static_cast<std::size_t>(o.maps), "maps with a 4-step plan");
      report.AddValue(prefix + "ok_any_length", 100.0 * o.solved_ok_any / o.maps, "%",
                      static_cast<std::size_t>(o.maps), "status OK (2..4 steps)");
      report.AddValue(prefix + "steps_off_ground_truth", o.wrong, "plans",
                      static_cast<std::size_t>(o.solved_ok_any), "sole corner outside its box (must be 0)");
      report.AddValue(prefix + "time_budget_hit", o.time_hits, "plans", static_cast<std::size_t>(o.maps));
      report.Add(prefix + "edge_distance", o.edge_m, "m",
                 "ground truth: chosen sole centre to its stone's edge");
      report.Add(prefix + "corner_clearance", o.corner_m, "m",
                 "ground truth: smallest edge distance under the chosen sole's corners");
      report.Add(prefix + "random_path.edge_distance", o.random_edge_m, "m",
                 "the same for a random valid path of the same length from the same tree");
      report.Add(prefix + "random_path.corner_clearance", o.random_corner_m, "m",
                 "the same for a random valid path of the same length from the same tree");
      std::printf("%s %s: mean edge distance chosen %.4f m (random valid path %.4f m), mean corner "
                  "clearance chosen %.4f m (random %.4f m), solved %d/%d feasible\n",
                  c.name, map_name.c_str(), Mean(o.edge_m), Mean(o.random_edge_m),
                  Mean(o.corner_m), Mean(o.random_corner_m), o.solved, o.feasible);
    }
  }
  // Ablation: each of Footfall's changes to the paper's Algorithm 1 switched off alone, on
  // the first maps, without the time budget (so machine load does not decide success).
  {
    const int n_ablation = args.quick ? 50 : 1000;
    std::vector<ft::TestScene> sub(stones.begin(), stones.begin() + n_ablation);
    struct Variant {
      const char* name;
      fp::PlannerOptions opts;
    };
    std::vector<Variant> variants;
    variants.push_back({"all", samples_only});
    fp::PlannerOptions v = samples_only;
    v.adjust_iterations = 0;
    variants.push_back({"no_pull_inside", v});
    v.max_samples = 10000;
    v.max_nodes = 8192;
    variants.push_back({"no_pull_inside_10k_samples", v});
    v = samples_only;
    v.adjust_depth = 0.0;
    variants.push_back({"no_pull_spread", v});
    v = samples_only;
    v.adjust_max_yaw = 0.0;
    variants.push_back({"no_yaw_square", v});
    v = samples_only;
    v.refine_iterations = 0;
    variants.push_back({"no_refine", v});
    v = samples_only;
    v.forward_sampling_bias = 0.0;
    variants.push_back({"no_forward_sampling", v});
    v = samples_only;
    v.depth_balanced_selection = false;
    variants.push_back({"no_depth_balance", v});
    v = samples_only;
    v.stall_samples = 0;
    variants.push_back({"no_stall_stop", v});
    v = samples_only;
    v.safety.mode = fp::SafetyMode::kIndicator;
    variants.push_back({"indicator_score", v});
    v = samples_only;
    v.test_points.score_margin = 0.04;
    v.test_points.rbf_sigma = 0.10;
    v.safety.edge_saturation = 0.06;
    variants.push_back({"narrow_rbf_layout", v});
    v = paper_opts;
    v.time_budget_us = 1e9;
    variants.push_back({"paper", v});
    for (const Variant& var : variants) {
      Outcome o;
      Run(sub, false, var.opts, &o);
      const std::string p = std::string("ablation.") + var.name + ".";
      const std::string setting = std::to_string(n_ablation) + " stone maps, " +
                                  std::to_string(var.opts.max_samples) + " samples, no time limit";
      report.Add(p + "plan_cpu_time", o.cpu_us, "us", setting);
      report.AddValue(p + "feasible_solved", o.feasible ? 100.0 * o.solved / o.feasible : 0.0, "%",
                      static_cast<std::size_t>(o.feasible), setting);
      report.AddValue(p + "mean_edge_distance", Mean(o.edge_m), "m", o.edge_m.size(), setting);
      report.AddValue(p + "mean_corner_clearance", Mean(o.corner_m), "m", o.corner_m.size(), setting);
    }
  }
  report.AddRatio("footfall/paper time, stones", "footfall.stones.plan_time", "paper.stones.plan_time");
  report.AddRatio("footfall/paper edge distance, stones", "footfall.stones.edge_distance",
                  "paper.stones.edge_distance");
  report.AddRatio("footfall/paper corner clearance, stones", "footfall.stones.corner_clearance",
                  "paper.stones.corner_clearance");
  report.AddRatio("footfall/paper time, narrow", "footfall.narrow.plan_time", "paper.narrow.plan_time");
  report.AddRatio("footfall/paper corner clearance, narrow", "footfall.narrow.corner_clearance",
                  "paper.narrow.corner_clearance");
  return report.Finish(args);
}
