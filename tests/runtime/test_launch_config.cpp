// Launch configs: good files build a graph; every mistake names the file, line and key,
// and nothing starts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"

namespace fr = footfall::runtime;

namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    fr::ParseLaunchConfig(yaml, "bad.yaml");
  } catch (const fr::LaunchConfigError& e) {
    return e.what();
  }
  return "";
}

// A component declaring one parameter of each kind, linked into this test.
class Configurable : public fr::Component {
 public:
  explicit Configurable(const fr::ComponentOptions& o) : Component(o) {
    rate = declare_parameter<double>("rate_hz", 30.0, {"frame rate", 1.0, 100.0});
    width = declare_parameter<int>("width", 512, {"pixels", 1, 4096});
    mode = declare_parameter<std::string>("mode", "fast", {"", {}, {}, {"fast", "exact"}});
    gains = declare_parameter<std::vector<double>>("gains", {1.0, 2.0});
    enabled = declare_parameter<bool>("enabled", true);
  }
  double rate;
  int width;
  std::string mode;
  std::vector<double> gains;
  bool enabled;
};

const std::string kGood = R"(launch:
  - dds: {enabled: false}
  - node_container:
      name: host
      executor: {threads: 0}
      composable_node:
        - plugin: Configurable
          name: cam
          param:
            - {name: rate_hz, value: 15}
            - {name: width, value: 256}
            - {name: mode, value: exact}
            - {name: gains, value: [0.5, 1, 2]}
            - {name: enabled, value: false}
)";

}  // namespace

FOOTFALL_REGISTER_COMPONENT(Configurable)

TEST(LaunchConfig, GoodConfigBuildsComponentsWithTheirParameters) {
  const auto cfg = fr::ParseLaunchConfig(kGood, "good.yaml");
  fr::Graph graph(cfg);
  auto* cam = dynamic_cast<Configurable*>(graph.Find("cam"));
  ASSERT_NE(cam, nullptr);
  EXPECT_DOUBLE_EQ(cam->rate, 15.0);  // an int is a fine double
  EXPECT_EQ(cam->width, 256);
  EXPECT_EQ(cam->mode, "exact");
  EXPECT_EQ(cam->gains, (std::vector<double>{0.5, 1.0, 2.0}));
  EXPECT_FALSE(cam->enabled);
}

TEST(LaunchConfig, UnknownKeyNamesFileLineAndKey) {
  const std::string e = ErrorOf("launch:\n  - node_container:\n      name: a\n      composable_nodes: []\n");
  EXPECT_NE(e.find("bad.yaml:4:7: launch[0].node_container.composable_nodes: unknown key"), std::string::npos) << e;
}

TEST(LaunchConfig, WrongTypeNamesTheKey) {
  const std::string e = ErrorOf(
      "launch:\n  - dds: {domain_id: seven}\n  - node_container: {name: a, composable_node: []}\n");
  EXPECT_NE(e.find("bad.yaml:2:22: launch[0].dds.domain_id: must be an integer, got 'seven'"), std::string::npos) << e;
}

TEST(LaunchConfig, MissingPluginIsRequired) {
  const std::string e = ErrorOf("launch:\n  - node_container:\n      name: a\n      composable_node:\n        - {name: x}\n");
  EXPECT_NE(e.find("bad.yaml:5:11: launch[0].node_container.composable_node[0].plugin: is required"), std::string::npos) << e;
}

TEST(LaunchConfig, DuplicateComponentNamesAcrossContainersFail) {
  const std::string e = ErrorOf(R"(launch:
  - node_container: {name: a, composable_node: [{plugin: P, name: x}]}
  - node_container: {name: b, composable_node: [{plugin: P, name: x}]}
)");
  EXPECT_NE(e.find("component name 'x' is used in another container too"), std::string::npos) << e;
}

TEST(LaunchConfig, YamlSyntaxErrorHasALine) {
  const std::string e = ErrorOf("launch:\n  - node_container: {name: a\n");
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos);
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(LaunchConfig, UnknownComponentNamesItAndTheLocation) {
  const auto cfg = fr::ParseLaunchConfig(
      "launch:\n  - dds: {enabled: false}\n  - node_container:\n      name: a\n      composable_node:\n"
      "        - {plugin: no::Such, name: x}\n",
      "graph.yaml");
  try {
    fr::Graph g(cfg);
    FAIL() << "built";
  } catch (const fr::LaunchConfigError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("graph.yaml:6:11: container 'a', component 'x' (no::Such): unknown component 'no::Such'"),
              std::string::npos)
        << s;
  }
}

TEST(LaunchConfig, OutOfRangeParameterNamesLineAndRange) {
  std::string bad = kGood;
  bad.replace(bad.find("value: 15"), 9, "value: 500");
  try {
    fr::Graph g(fr::ParseLaunchConfig(bad, "g.yaml"));
    FAIL();
  } catch (const fr::LaunchConfigError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("g.yaml:10:38: launch[1].node_container.composable_node[0].param[0].value: component 'cam': "
                     "parameter 'rate_hz' = 500 is outside [1, 100] (frame rate)"),
              std::string::npos)
        << s;
  }
}

TEST(LaunchConfig, MistypedParameterIsAnError) {
  std::string bad = kGood;
  bad.replace(bad.find("value: 256"), 10, "value: wide");
  try {
    fr::Graph g(fr::ParseLaunchConfig(bad, "g.yaml"));
    FAIL();
  } catch (const fr::LaunchConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'width' must be int, got string"), std::string::npos) << e.what();
  }
}

TEST(LaunchConfig, UndeclaredParameterIsAnError) {
  std::string bad = kGood + "            - {name: rate, value: 3}\n";
  try {
    fr::Graph g(fr::ParseLaunchConfig(bad, "g.yaml"));
    FAIL();
  } catch (const fr::LaunchConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("g.yaml:15:35: launch[1].node_container.composable_node[0].param[5].value: "
                                         "parameter 'rate' is not declared by Configurable"),
              std::string::npos)
        << e.what();
  }
}

TEST(LaunchConfig, EveryShippedConfigLoads) {
  // Cartographer's habit: a test loads every config file the project ships.
  int n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(FOOTFALL_SOURCE_DIR "/launch_configs")) {
    // Scenario and course files (launch_configs/scenarios, launch_configs/courses) are not launch configs.
    if (entry.path().extension() != ".yaml" || entry.path().string().find("/scenarios/") != std::string::npos ||
        entry.path().string().find("/launch_configs/courses/") != std::string::npos)
      continue;
    EXPECT_NO_THROW(fr::LoadLaunchConfig(entry.path().string())) << entry.path();
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(LaunchConfig, ContainerSelectionByName) {
  const auto cfg = fr::ParseLaunchConfig(kGood, "good.yaml");
  EXPECT_EQ(cfg.Container("host").nodes.size(), 1u);
  EXPECT_THROW(cfg.Container("nope"), fr::LaunchConfigError);
}
