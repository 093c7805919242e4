#include "scenario_video.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace footfall::sim {
namespace {

// The plan starting at planned[begin]: the entries up to the next index 0.
void AddPlan(const std::vector<PlannedStep>& planned, std::size_t begin, viz::FootMark::Kind kind,
             std::vector<viz::FootMark>* marks) {
  for (std::size_t i = begin; i < planned.size() && (i == begin || planned[i].index != 0); ++i)
    marks->push_back({planned[i].world, planned[i].yaw, kind});
}

}  // namespace

std::vector<viz::FootMark> VideoFootMarks(const std::vector<PlannedStep>& planned, const std::vector<Touchdown>& touchdowns) {
  std::vector<viz::FootMark> marks;
  std::size_t plan = planned.size(), revision = planned.size();
  for (std::size_t i = planned.size(); i-- > 0;) {
    if (planned[i].index != 0) continue;
    if (planned[i].unsolicited) {
      if (revision == planned.size()) revision = i;  // the newest revision
    } else {
      plan = i;
      break;
    }
  }
  if (plan < planned.size()) AddPlan(planned, plan, viz::FootMark::Kind::kPlanned, &marks);
  if (revision < planned.size()) AddPlan(planned, revision, viz::FootMark::Kind::kRevision, &marks);
  for (const auto& t : touchdowns) marks.push_back({t.sole, t.yaw, viz::FootMark::Kind::kExecuted});
  return marks;
}

viz::Caption VideoCaption(const std::string& scenario, std::uint64_t seed, double time_s, int steps, const std::string& outcome) {
  viz::Caption c;
  // A long reason would run off the frame; the report has it whole.
  const std::string shown = outcome.size() > 56 ? outcome.substr(0, 53) + "..." : outcome;
  c.rows = {{"time", fmt::format("{:.2f} s", time_s)}, {"step", std::to_string(steps)}, {"outcome", shown}};
  c.footer = fmt::format("{}, seed {}\nblue: plan   orange: revision   green: executed", scenario, seed);
  return c;
}

std::string VideoPath(const std::string& dir, std::uint64_t seed) {
  const std::string name = fmt::format("trial_{}.mp4", seed);
  return dir.empty() ? name : (std::filesystem::path(dir) / name).string();
}

}  // namespace footfall::sim
