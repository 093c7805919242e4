// The scenario runner's report: DIR/report.json (DESIGN.md "Scenario files" format, extra
// keys welcome) and pictures per trial: a top-down map with the planned and executed
// footsteps (the paper's Fig. 1), and CoM and ZMP against their references (Figs. 8, 10).
#pragma once

#include <string>
#include <vector>

#include "scenario_run.hpp"

namespace footfall::sim {

/// Writes report.json, trial_<seed>_footsteps.png and trial_<seed>_com_zmp.png into `dir`
/// (created if missing; with runs of several scenarios, a folder of courses, the pictures
/// are <scenario>_trial_<seed>_*.png and report.json has one `courses` entry per scenario).
/// Throws std::runtime_error if a file cannot be written.
void WriteScenarioReport(const std::string& dir, const std::vector<ScenarioRunResult>& runs);

/// The JSON text of the report (for tests and stdout).
std::string ScenarioReportJson(const std::vector<ScenarioRunResult>& runs);

}  // namespace footfall::sim
