// `footfall scenario FILE`: runs a scenario with the whole graph in one process, judges
// each trial, and writes a report (the `footfall` tool hands `scenario` to this program).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>

#include "footfall/sim/scenario.hpp"
#include "scenario_report.hpp"
#include "scenario_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"footfall scenario: run a scenario (the whole graph in one process), judge it, report"};
  footfall::sim::ScenarioRunOptions o;
  int trials = 1;
  int seed_offset = 0;
  std::string report_dir;
  bool lockstep = false;
  std::vector<std::string> params;
  o.graph_path = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";
  app.add_option("file", o.scenario_path, "scenario file (YAML)")->required();
  app.add_option("--trials", trials, "trials; trial i uses sensor seed S + i")->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed_offset, "first trial index (added to the scenario's seed)")->check(CLI::NonNegativeNumber);
  app.add_flag("--lockstep", lockstep, "as fast as the computer goes (the default)");
  app.add_flag("--realtime", o.realtime,
               "free-running, as deployed: executor threads, the robot's 500 Hz wall-clock loop, the planner's time budget");
  app.add_option("--dump-params", o.dump_params_path, "write every component's effective parameters (JSON) of the first trial");
  app.add_flag("--dry-run", o.dry_run, "build the graph of trial 1, print its launch arguments (and --dump-params), run nothing");
  app.add_flag("--two-host", o.two_host,
               "vision host as a separate process over DDS/UDP, in two network namespaces when root (implies --realtime)");
  bool loopback = false;
  app.add_flag("--loopback", loopback, "--two-host without network namespaces, even as root");
  app.add_option("--discovery", o.discovery, "--two-host discovery: multicast or server (a fastdds discovery server)")
      ->check(CLI::IsMember({"multicast", "server"}));
  app.add_option("--report", report_dir, "write report.json and pictures here");
  app.add_option("--graph", o.graph_path, "launch config with the components")->check(CLI::ExistingFile);
  app.add_option("--param", params, "component.param=value, over the graph's (repeatable)");
  app.add_flag("--dds", o.dds, "keep DDS on, to watch the run with `footfall topic`");
  app.add_option("--domain", o.domain_id, "DDS domain with --dds")->check(CLI::Range(0, 232));
  CLI11_PARSE(app, argc, argv);
  o.use_netns = !loopback;
  o.work_dir = report_dir.empty() ? "" : report_dir;
  if (lockstep && (o.realtime || o.two_host)) {
    fmt::print(stderr, "footfall scenario: --lockstep and --realtime exclude each other\n");
    return 2;
  }
  for (const auto& p : params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || p.find('.') > eq) {
      fmt::print(stderr, "footfall scenario: --param '{}' must be component.param=value\n", p);
      return 2;
    }
    o.params[p.substr(0, eq)] = p.substr(eq + 1);
  }
  std::vector<footfall::sim::ScenarioRunResult> runs;
  try {
    for (int i = 0; i < trials; ++i) {
      o.trial = seed_offset + i;
      o.on_setup = [&](const footfall::sim::ScenarioRunResult& r) {
        if (i > 0) return;
        // No hidden overrides: everything the scenario sets in the graph, and why.
        fmt::print("{} ({}), graph {}; launch arguments of trial 1 (trial i adds i to trial and seed):\n", r.scenario, r.mode,
                   o.graph_path);
        for (const auto& a : r.graph_args) fmt::print("  {} := {}  ({})\n", a.name, a.value, a.why);
        for (const auto& [k, v] : o.params) fmt::print("  --param {}={}\n", k, v);
        if (o.realtime && !o.two_host)
          fmt::print("  the same graph by hand: {}\n", footfall::sim::FootfallRunCommand(o.graph_path, r.graph_args));
        if (o.two_host) fmt::print("  vision host: {}\n", r.vision_host_command);
        std::fflush(stdout);
      };
      runs.push_back(footfall::sim::RunScenario(o));
      o.dump_params_path.clear();
      if (o.dry_run) return 0;
      const auto& r = runs.back();
      fmt::print("trial {} (seed {}): {}{} | {:.2f} m in {:.1f} s sim ({:.1f} s wall), {} steps, {} plans, {} replans\n", i + 1,
                 r.seed, r.outcome, r.reason.empty() ? "" : " (" + r.reason + ")", r.distance_m, r.sim_time_s, r.wall_time_s,
                 r.steps, r.plans, r.replans);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall scenario: {}\n", e.what());
    return 2;
  }
  const auto ok = std::count_if(runs.begin(), runs.end(), [](const auto& r) { return r.outcome == "success"; });
  fmt::print("{}: {} of {} trials succeeded\n", runs.front().scenario, ok, runs.size());
  if (!report_dir.empty()) {
    footfall::sim::WriteScenarioReport(report_dir, runs);
    fmt::print("report: {}/report.json\n", report_dir);
  }
  return ok == static_cast<long>(runs.size()) ? 0 : 1;
}
