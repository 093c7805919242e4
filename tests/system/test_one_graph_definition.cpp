// One graph definition, no hidden overrides (issue 10): a free-running run is what its
// launch config and scenario say, whichever command starts it. `footfall scenario FILE
// --realtime` passes the scenario to the graph as launch arguments only, and prints the
// `footfall run` command that gives the same graph; that command, run, must build
// components with exactly the same effective parameters. And default.yaml run bare is the
// default scenario's graph: the forbidden floor that was once set behind the user's back
// (floor_policy) now comes from the file itself.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "child_process.hpp"

namespace ft = footfall::test;

namespace {

const std::string kFootfall = FOOTFALL_BINARY_DIR "/bin/footfall";
const std::string kGraph = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";

// component -> parameter -> value (as JSON text), from a --dump-params file.
std::map<std::string, std::map<std::string, std::string>> Values(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::map<std::string, std::map<std::string, std::string>> out;
  for (const auto& c : j.at("components"))
    for (const auto& p : c.at("parameters")) out[c.at("name").get<std::string>()][p.at("name").get<std::string>()] = p.at("value").dump();
  return out;
}

// The `footfall run ...` line `footfall scenario` printed, split into arguments.
std::vector<std::string> PrintedRunCommand(const std::string& output) {
  const std::string key = "the same graph by hand: footfall run ";
  const auto at = output.find(key);
  if (at == std::string::npos) return {};
  std::istringstream line(output.substr(at + key.size(), output.find('\n', at) - at - key.size()));
  std::vector<std::string> argv = {kFootfall, "run"};
  for (std::string w; line >> w;) argv.push_back(w);
  return argv;
}

void ExpectSameParameters(const std::string& scenario, const std::string& dir) {
  ft::ChildProcess sc({kFootfall, "scenario", FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/" + scenario + ".yaml", "--realtime",
                       "--dry-run", "--dump-params", dir + "/scenario.json"},
                      dir + "/scenario.log");
  ASSERT_TRUE(sc.Wait(60));
  ASSERT_EQ(sc.exit_code(), 0) << sc.Output();
  std::vector<std::string> run = PrintedRunCommand(sc.Output());
  ASSERT_FALSE(run.empty()) << "footfall scenario printed no `footfall run` command:\n" << sc.Output();
  run.insert(run.end(), {"--dump-params", dir + "/run.json"});
  ft::ChildProcess fr(run, dir + "/run.log");
  ASSERT_TRUE(fr.Wait(60));
  ASSERT_EQ(fr.exit_code(), 0) << fr.Output();
  const auto a = Values(dir + "/scenario.json"), b = Values(dir + "/run.json");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [component, params] : a) {
    ASSERT_TRUE(b.count(component)) << component;
    EXPECT_EQ(params, b.at(component)) << "component " << component << " differs between footfall scenario and footfall run";
  }
  // What the scenario requires reached the components.
  const std::string floor = scenario == "flat" ? "\"steppable\"" : "\"forbid_lowest\"";
  EXPECT_EQ(a.at("terrain_mapper").at("floor_policy"), floor);
  EXPECT_EQ(a.at("walking_controller").at("walk_speed"), "0.3");
  EXPECT_EQ(a.at("robot").at("realtime"), "true");
}

}  // namespace

TEST(OneGraphDefinition, SteppingStonesSameParametersUnderScenarioAndRun) {
  ExpectSameParameters("stepping_stones", ft::TempDir("one_graph_stones"));
}

// Flat ground allows the floor: the floor policy differs from default.yaml's default, and
// it must still reach the mapper the same way.
TEST(OneGraphDefinition, FlatSameParametersUnderScenarioAndRun) { ExpectSameParameters("flat", ft::TempDir("one_graph_flat")); }

// default.yaml run with no arguments is the default scenario's graph, forbidden floor
// included (it used to leave the floor steppable unless `footfall scenario` set it).
TEST(OneGraphDefinition, DefaultGraphBareForbidsTheFloorOfItsScenario) {
  const std::string dir = ft::TempDir("one_graph_bare");
  ft::ChildProcess fr({kFootfall, "run", kGraph, "--dump-params", dir + "/run.json"}, dir + "/run.log");
  ASSERT_TRUE(fr.Wait(60));
  ASSERT_EQ(fr.exit_code(), 0) << fr.Output();
  const auto v = Values(dir + "/run.json");
  EXPECT_EQ(v.at("robot").at("scenario"), "\"stepping_stones.yaml\"");
  EXPECT_EQ(v.at("terrain_mapper").at("floor_policy"), "\"forbid_lowest\"");
  EXPECT_EQ(v.at("footstep_planner").at("time_budget_us"), "1500.0");
}
