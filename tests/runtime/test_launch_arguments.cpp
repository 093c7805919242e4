// Launch arguments: `- arg:` declarations, NAME:=VALUE from the command line, `$(var NAME)`
// anywhere in a value; every mistake is an error with file:line:col; every parameter says
// where its value came from.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"

namespace fr = footfall::runtime;

namespace {

// Declares one parameter of each kind.
class ArgTarget : public fr::Component {
 public:
  explicit ArgTarget(const fr::ComponentOptions& o) : Component(o) {
    rate = declare_parameter<double>("rate_hz", 30.0, {"frame rate", 1.0, 100.0});
    width = declare_parameter<int>("width", 512, {"pixels", 1, 4096});
    label = declare_parameter<std::string>("label", "none");
    enabled = declare_parameter<bool>("enabled", true);
    untouched = declare_parameter<int>("untouched", 7);
  }
  double rate;
  int width;
  std::string label;
  bool enabled;
  int untouched;
};

// Line 2 declares `rate` (line 2), `on` (3), `tag` (4), `width` without default (5).
const std::string kArgs = R"yaml(launch:
  - arg: {name: rate, default: 15, description: "camera rate"}
  - arg: {name: on, default: "false"}
  - arg: {name: tag, default: cam}
  - arg: {name: width}
  - dds: {enabled: false}
  - node_container:
      name: host
      executor: {threads: 0}
      composable_node:
        - plugin: ArgTarget
          name: cam
          param:
            - {name: rate_hz, value: $(var rate)}
            - {name: enabled, value: $(var on)}
            - {name: label, value: "/data/$(var tag)_$(var width)"}
            - {name: width, value: $(var width)}
)yaml";

std::string ErrorOf(const std::string& yaml, const std::map<std::string, std::string>& args = {}) {
  try {
    fr::ParseLaunchConfig(yaml, "args.yaml", args);
  } catch (const fr::LaunchConfigError& e) {
    return e.what();
  }
  return "";
}

fr::DeclaredParameter Declared(const fr::Component& c, const std::string& name) {
  for (const auto& p : c.parameters().Declared())
    if (p.name == name) return p;
  ADD_FAILURE() << "no declared parameter " << name;
  return {};
}

}  // namespace

FOOTFALL_REGISTER_COMPONENT(ArgTarget)

TEST(LaunchArguments, DefaultsAndCommandLineAreTypedWhereUsed) {
  const auto cfg = fr::ParseLaunchConfig(kArgs, "args.yaml", {{"width", "256"}});
  fr::Graph graph(cfg);
  auto* cam = dynamic_cast<ArgTarget*>(graph.Find("cam"));
  ASSERT_NE(cam, nullptr);
  EXPECT_DOUBLE_EQ(cam->rate, 15.0);   // "15" from the default: an int, a fine double
  EXPECT_FALSE(cam->enabled);          // "false" (quoted default): typed as a bool where used
  EXPECT_EQ(cam->width, 256);          // "256" from the command line: an int
  EXPECT_EQ(cam->label, "/data/cam_256");  // inside a string: text
  ASSERT_EQ(cfg.args.size(), 4u);
  EXPECT_EQ(cfg.Arg("rate")->value, "15");
  EXPECT_EQ(cfg.Arg("rate")->Source(), "default in args.yaml:2");
  EXPECT_EQ(cfg.Arg("width")->Source(), "command line");
  EXPECT_EQ(cfg.Arg("rate")->description, "camera rate");
  EXPECT_EQ(cfg.ArgsSummary(),
            "rate:=15 (default in args.yaml:2), on:=false (default in args.yaml:3), tag:=cam (default in args.yaml:4), "
            "width:=256 (command line)");
}

TEST(LaunchArguments, EveryParameterRecordsItsSource) {
  const auto cfg = fr::ParseLaunchConfig(kArgs, "args.yaml", {{"width", "256"}, {"rate", "20.5"}});
  fr::Graph graph(cfg);
  const auto* cam = graph.Find("cam");
  ASSERT_NE(cam, nullptr);
  const auto rate = Declared(*cam, "rate_hz");
  EXPECT_EQ(rate.origin, fr::ParameterOrigin::kArgument);
  EXPECT_EQ(std::get<double>(rate.value), 20.5);
  EXPECT_EQ(std::get<double>(rate.default_value), 30.0);
  EXPECT_EQ(rate.where.rfind("args.yaml:14:38 ($(var rate) = 20.5 from the command line): "
                             "launch[5].node_container.composable_node[0].param[0].value", 0), 0u)
      << rate.where;
  const auto on = Declared(*cam, "enabled");
  EXPECT_NE(on.where.find("($(var on) = false by default in args.yaml:3)"), std::string::npos) << on.where;
  const auto label = Declared(*cam, "label");
  EXPECT_NE(label.where.find("$(var tag) = cam by default in args.yaml:4; $(var width) = 256 from the command line"),
            std::string::npos)
      << label.where;
  const auto untouched = Declared(*cam, "untouched");
  EXPECT_EQ(untouched.origin, fr::ParameterOrigin::kDefault);
  EXPECT_EQ(untouched.where, "");
  EXPECT_EQ(std::get<std::int64_t>(untouched.value), 7);
}

TEST(LaunchArguments, EffectiveParametersJsonListsValuesAndSources) {
  std::string yaml = kArgs;
  yaml.replace(yaml.find("            - {name: width, value: $(var width)}\n"),
               std::string("            - {name: width, value: $(var width)}\n").size(),
               "            - {name: width, value: 64}\n");
  const auto cfg = fr::ParseLaunchConfig(yaml, "args.yaml", {{"width", "9"}});
  fr::Graph graph(cfg);
  const auto j = nlohmann::json::parse(fr::EffectiveParametersJson(graph));
  EXPECT_EQ(j["file"], "args.yaml");
  ASSERT_EQ(j["args"].size(), 4u);
  EXPECT_EQ(j["args"][3]["name"], "width");
  EXPECT_EQ(j["args"][3]["source"], "command line");
  ASSERT_EQ(j["components"].size(), 1u);
  const auto& c = j["components"][0];
  EXPECT_EQ(c["name"], "cam");
  EXPECT_EQ(c["plugin"], "ArgTarget");
  EXPECT_EQ(c["container"], "host");
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& p : c["parameters"]) by_name[p["name"]] = p;
  ASSERT_EQ(by_name.size(), 5u);
  EXPECT_EQ(by_name["rate_hz"]["source"], "arg");
  EXPECT_EQ(by_name["rate_hz"]["value"], 15.0);
  EXPECT_EQ(by_name["rate_hz"]["min"], 1.0);
  EXPECT_EQ(by_name["rate_hz"]["description"], "frame rate");
  EXPECT_EQ(by_name["width"]["source"], "config");
  EXPECT_EQ(by_name["width"]["value"], 64);
  EXPECT_EQ(by_name["width"]["default"], 512);
  EXPECT_EQ(by_name["width"]["where"], "args.yaml:17:36: launch[5].node_container.composable_node[0].param[3].value");
  EXPECT_EQ(by_name["untouched"]["source"], "default");
  EXPECT_EQ(by_name["untouched"]["value"], 7);
  EXPECT_FALSE(by_name["untouched"].contains("where"));
  EXPECT_EQ(by_name["label"]["value"], "/data/cam_9");
  EXPECT_EQ(by_name["label"]["type"], "string");
  // The text form says the same, one line per parameter.
  const std::string text = fr::EffectiveParametersText(graph);
  EXPECT_NE(text.find("cam (ArgTarget, container host)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  rate_hz = 15.0  [arg: args.yaml:14:38 ($(var rate) = 15 by default in args.yaml:2)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  untouched = 7  [default of the component]\n"), std::string::npos) << text;
}

TEST(LaunchArguments, UndeclaredVarIsAnErrorWithLocation) {
  std::string yaml = kArgs;
  yaml.replace(yaml.find("$(var rate)"), 11, "$(var rat)");
  EXPECT_EQ(ErrorOf(yaml, {{"width", "1"}}),
            "args.yaml:14:38: launch[5].node_container.composable_node[0].param[0].value: $(var rat): no launch "
            "argument 'rat' is declared (declared: rate, on, tag, width)");
}

TEST(LaunchArguments, ArgumentWithoutDefaultMustBeGiven) {
  EXPECT_EQ(ErrorOf(kArgs), "args.yaml:5:10: launch[3].arg: launch argument 'width' has no default and was not given "
                            "(add width:=VALUE)");
}

TEST(LaunchArguments, GivenArgumentMustBeDeclared) {
  EXPECT_EQ(ErrorOf(kArgs, {{"width", "1"}, {"speed", "2"}}),
            "args.yaml: launch argument 'speed' (given as speed:=2) is not declared (declared: rate, on, tag, width)");
  EXPECT_EQ(ErrorOf("launch:\n  - node_container: {name: a, composable_node: []}\n", {{"x", "1"}}),
            "args.yaml: launch argument 'x' (given as x:=1) is not declared (the file declares none)");
}

TEST(LaunchArguments, MalformedSubstitutionsAreErrors) {
  const std::map<std::string, std::string> cases = {
      {"$(var rate", "unclosed '$(' at offset 0"},
      {"x$(env HOME)", "'$(env HOME)' at offset 1: unsupported substitution (only $(var NAME))"},
      {"$(var 1x)", "'$(var 1x)' at offset 0: malformed"},
      {"$(var a b)", "'$(var a b)' at offset 0: malformed"},
      {"$(var)", "'$(var)' at offset 0: malformed"},
  };
  for (const auto& [value, what] : cases) {
    std::string yaml = kArgs;
    yaml.replace(yaml.find("$(var rate)"), 11, value);
    const std::string e = ErrorOf(yaml, {{"width", "1"}});
    EXPECT_EQ(e.rfind("args.yaml:14:38: launch[5].node_container.composable_node[0].param[0].value: ", 0), 0u) << e;
    EXPECT_NE(e.find(what), std::string::npos) << value << ": " << e;
  }
}

TEST(LaunchArguments, DeclarationMistakesAreErrors) {
  const std::string twice = "launch:\n  - arg: {name: a, default: 1}\n  - arg: {name: a, default: 2}\n"
                            "  - node_container: {name: c, composable_node: []}\n";
  EXPECT_EQ(ErrorOf(twice), "args.yaml:3:17: launch[1].arg.name: launch argument 'a' is declared twice (first at args.yaml:2:10)");
  EXPECT_NE(ErrorOf("launch:\n  - arg: {name: a, default: [1, 2]}\n  - node_container: {name: c, composable_node: []}\n")
                .find("args.yaml:2:29: launch[0].arg.default: must be a scalar"),
            std::string::npos);
  EXPECT_NE(ErrorOf("launch:\n  - arg: {name: a-b}\n  - node_container: {name: c, composable_node: []}\n")
                .find("launch[0].arg.name: 'a-b' is not a valid name"),
            std::string::npos);
  EXPECT_NE(ErrorOf("launch:\n  - arg: {name: a, value: 1}\n  - node_container: {name: c, composable_node: []}\n")
                .find("args.yaml:2:20: launch[0].arg.value: unknown key (allowed: default, description, name)"),
            std::string::npos);
}

TEST(LaunchArguments, SubstitutedValuesAreValidatedWithTheirOrigin) {
  const std::string yaml = "launch:\n  - arg: {name: domain, default: 3}\n  - dds: {domain_id: $(var domain)}\n"
                           "  - node_container: {name: c, composable_node: []}\n";
  EXPECT_EQ(fr::ParseLaunchConfig(yaml, "args.yaml").dds.domain_id, 3);
  EXPECT_EQ(ErrorOf(yaml, {{"domain", "999"}}),
            "args.yaml:3:22 ($(var domain) = 999 from the command line): launch[1].dds.domain_id: must be in [0, 232], "
            "got 999");
  // A substitution in a key is refused.
  EXPECT_NE(ErrorOf("launch:\n  - arg: {name: k, default: x}\n  - dds: {$(var k): 1}\n"
                    "  - node_container: {name: c, composable_node: []}\n")
                .find("args.yaml:3:11: launch[1].dds.$(var k): substitutions are allowed in values, not keys"),
            std::string::npos);
}

TEST(LaunchArguments, CommandLineWordsInRosSyntax) {
  const auto args = fr::ParseLaunchArguments({"scenario:=flat.yaml", "walk_speed:=0.2", "empty:="});
  EXPECT_EQ(args.at("scenario"), "flat.yaml");
  EXPECT_EQ(args.at("walk_speed"), "0.2");
  EXPECT_EQ(args.at("empty"), "");
  auto error = [](const std::vector<std::string>& words) {
    try {
      fr::ParseLaunchArguments(words);
    } catch (const fr::LaunchConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({"seed=3"}), "launch argument 'seed=3' must be NAME:=VALUE");
  EXPECT_EQ(error({"a:=1", "a:=2"}), "launch argument 'a' is given twice");
  EXPECT_EQ(error({"2a:=1"}), "launch argument '2a:=1': '2a' is not a valid name (letters, digits, _)");
}

TEST(LaunchArguments, DefaultGraphDeclaresTheRunSettingsAsArguments) {
  // The issue "Online as the paper ran it": one file, no hidden overrides. Each setting
  // the scenario runner used to patch in is an argument of default.yaml with the paper's
  // value as default, and reaches its component's parameter.
  const std::string file = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";
  auto param = [](const fr::LaunchConfig& cfg, const std::string& node, const std::string& name) {
    for (const auto& c : cfg.containers)
      for (const auto& n : c.nodes)
        if (n.name == node) {
          fr::ParameterSet p = n.parameters;
          return p.Get<std::string>(node, name, "", {});
        }
    return std::string("no such node");
  };
  auto number = [](const fr::LaunchConfig& cfg, const std::string& node, const std::string& name) {
    for (const auto& c : cfg.containers)
      for (const auto& n : c.nodes)
        if (n.name == node) {
          fr::ParameterSet p = n.parameters;
          return p.Get<double>(node, name, -1.0, {});
        }
    return -2.0;
  };
  const auto defaults = fr::LoadLaunchConfig(file);
  EXPECT_EQ(param(defaults, "robot", "scenario"), "stepping_stones.yaml");
  EXPECT_EQ(param(defaults, "terrain_mapper", "floor_policy"), "forbid_lowest");
  EXPECT_DOUBLE_EQ(number(defaults, "walking_controller", "walk_speed"), 0.3);
  EXPECT_DOUBLE_EQ(number(defaults, "depth_camera", "seed"), 1);
  EXPECT_DOUBLE_EQ(number(defaults, "vio", "seed"), 1);
  EXPECT_DOUBLE_EQ(number(defaults, "footstep_planner", "time_budget_us"), 1500);
  {
    fr::ParameterSet p;
    for (const auto& c : defaults.containers)
      for (const auto& n : c.nodes)
        if (n.name == "robot") p = n.parameters;
    EXPECT_TRUE(p.Get<bool>("robot", "realtime", false, {}));
  }
  const auto given = fr::LoadLaunchConfig(file, {{"scenario", "flat.yaml"}, {"floor_policy", "steppable"},
                                                 {"walk_speed", "0.2"}, {"seed", "5"}, {"realtime", "false"},
                                                 {"planner_time_budget_us", "1e7"}, {"trial", "3"}});
  EXPECT_EQ(param(given, "robot", "scenario"), "flat.yaml");
  EXPECT_EQ(param(given, "terrain_mapper", "floor_policy"), "steppable");
  EXPECT_DOUBLE_EQ(number(given, "walking_controller", "walk_speed"), 0.2);
  EXPECT_DOUBLE_EQ(number(given, "depth_camera", "seed"), 5);
  EXPECT_DOUBLE_EQ(number(given, "vio", "seed"), 5);
  EXPECT_DOUBLE_EQ(number(given, "footstep_planner", "time_budget_us"), 1e7);
  EXPECT_DOUBLE_EQ(number(given, "robot", "trial"), 3);
  for (const auto& a : given.args) EXPECT_EQ(a.Source(), "command line") << a.name;
}
