// The rough edges a new user hit writing a first component (issue 13), each now an error
// that says what to do: a library that registers nothing, a library not found, a mistyped
// parameter, a remap onto a topic of another type, `footfall topic hz` giving up.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <string>

#include "child_process.hpp"
#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"

namespace fr = footfall::runtime;
namespace ft = footfall::test;
using footfall::msg::FootstepPlan;
using footfall::msg::RobotState;

namespace {

std::string BuildError(const std::string& yaml, std::vector<std::string> library_dirs = fr::Graph::DefaultLibraryDirs()) {
  try {
    fr::Graph g(fr::ParseLaunchConfig(yaml, "g.yaml"), "", std::move(library_dirs));
  } catch (const fr::LaunchConfigError& e) {
    return e.what();
  }
  return "";
}

std::string OneNode(const std::string& node) {
  return "launch:\n  - dds: {enabled: false}\n  - node_container:\n      name: host\n      executor: {threads: 0}\n"
         "      composable_node:\n" +
         node;
}

class Gains : public fr::Component {
 public:
  explicit Gains(const fr::ComponentOptions& o) : Component(o) {
    declare_parameter<double>("gain", 1.0);
    declare_parameter<double>("offset", 0.0);
    declare_parameter<int>("window", 4);
  }
};

class PlanWriter : public fr::Component {
 public:
  explicit PlanWriter(const fr::ComponentOptions& o) : Component(o) {
    pub = create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable(4));
  }
  std::shared_ptr<fr::Publisher<FootstepPlan>> pub;
};

class StateWriter : public fr::Component {
 public:
  explicit StateWriter(const fr::ComponentOptions& o) : Component(o) {
    pub = create_publisher<RobotState>("/state", fr::QosProfile::Reliable(4));
  }
  std::shared_ptr<fr::Publisher<RobotState>> pub;
};

}  // namespace

FOOTFALL_REGISTER_COMPONENT(Gains)
FOOTFALL_REGISTER_COMPONENT(PlanWriter)
FOOTFALL_REGISTER_COMPONENT(StateWriter)

TEST(NewUserErrors, AMistypedParameterGetsDidYouMeanAndTheDeclaredList) {
  const std::string e = BuildError(OneNode("        - {plugin: Gains, name: g, param: [{name: gian, value: 2.0}]}\n"));
  EXPECT_NE(e.find("g.yaml:7:64: launch[1].node_container.composable_node[0].param[0].value: parameter 'gian' is not "
                   "declared by Gains; did you mean 'gain'? (it declares: gain, offset, window)"),
            std::string::npos)
      << e;
}

TEST(NewUserErrors, AParameterNothingLikeAnyDeclaredOneGetsTheListAlone) {
  const std::string e = BuildError(OneNode("        - {plugin: Gains, name: g, param: [{name: frobnicate, value: 2}]}\n"));
  EXPECT_NE(e.find("parameter 'frobnicate' is not declared by Gains (it declares: gain, offset, window)"), std::string::npos)
      << e;
  EXPECT_EQ(e.find("did you mean"), std::string::npos) << e;
}

TEST(NewUserErrors, ARemapOntoATopicOfAnotherTypePointsAtTheRemap) {
  const std::string e = BuildError(OneNode(
      "        - {plugin: PlanWriter, name: planner}\n"
      "        - {plugin: StateWriter, name: robot, remap: [{from: /state, to: /plans}]}\n"));
  EXPECT_NE(e.find("g.yaml:8:61: launch[1].node_container.composable_node[1].remap[0].from: remapping '/state' -> "
                   "'/plans' of component 'robot' (StateWriter): topic '/plans' has type "
                   "footfall::msg::dds_::FootstepPlan_, not footfall::msg::dds_::RobotState_"),
            std::string::npos)
      << e;
}

TEST(NewUserErrors, ALibraryThatRegistersNothingIsNamedAsSuch) {
  const std::string e = BuildError(
      OneNode("        - {pkg: footfall_test_registers_nothing, plugin: footfall::test::Forgotten, name: f}\n"),
      {FOOTFALL_BINARY_DIR "/lib"});
  EXPECT_NE(e.find("component library 'footfall_test_registers_nothing' (" FOOTFALL_BINARY_DIR
                   "/lib/libfootfall_test_registers_nothing.so) loaded but registered no component: put "
                   "FOOTFALL_REGISTER_COMPONENT(your_ns::YourClass) at the end of the component's .cpp"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("unknown component"), std::string::npos) << e;
}

TEST(NewUserErrors, AMissingLibraryNamesTheFoldersSearchedAndFootfallComponentPath) {
  const std::string node = "        - {pkg: my_missing_components, plugin: my::Thing, name: t}\n";
  unsetenv("FOOTFALL_COMPONENT_PATH");
  std::string e = BuildError(OneNode(node), {"/opt/a", "/opt/b"});
  EXPECT_NE(e.find("cannot load component library 'my_missing_components': libmy_missing_components.so searched "
                   "/opt/a, /opt/b (FOOTFALL_COMPONENT_PATH is not set, "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("add the folder holding libmy_missing_components.so to FOOTFALL_COMPONENT_PATH"), std::string::npos) << e;
  setenv("FOOTFALL_COMPONENT_PATH", "/opt/mine", 1);
  e = BuildError(OneNode(node));
  unsetenv("FOOTFALL_COMPONENT_PATH");
  EXPECT_NE(e.find("searched /opt/mine, "), std::string::npos) << e;
  EXPECT_NE(e.find("(FOOTFALL_COMPONENT_PATH is '/opt/mine', "), std::string::npos) << e;
}

TEST(NewUserErrors, TopicHzWaitsTenSecondsAndNamesTheDomainWhenItGivesUp) {
  const std::string dir = ft::TempDir("new_user_errors");
  ft::ChildProcess hz({FOOTFALL_BINARY_DIR "/bin/footfall", "topic", "hz", "/nobody/publishes/this", "--domain", "57"},
                      dir + "/hz.log");
  ASSERT_TRUE(hz.Wait(60));
  EXPECT_EQ(hz.exit_code(), 1);
  EXPECT_NE(hz.Output().find("footfall topic hz: no publisher of '/nobody/publishes/this' seen on domain 57 within 10 s"),
            std::string::npos)
      << hz.Output();
  EXPECT_NE(hz.Output().find("--domain N or ROS_DOMAIN_ID"), std::string::npos) << hz.Output();
}
