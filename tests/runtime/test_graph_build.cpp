// Building a graph: remaps and QoS overrides must name topics the component uses, and the
// whole graph is validated before any DDS participant exists.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/ostream_sink.h>

#include <sstream>

#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"

namespace fr = footfall::runtime;

namespace {

constexpr int kDomain = 57;

// Counts, when constructed, the Fast DDS participants this process has on kDomain: the
// graph's participant exists iff an earlier component's topics created it.
class ParticipantProbe : public fr::Component {
 public:
  explicit ParticipantProbe(const fr::ComponentOptions& o) : Component(o) {
    seen.push_back(eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->lookup_participants(kDomain).size());
    logger()->info("probe built");
  }
  static inline std::vector<std::size_t> seen;
};

std::string ErrorOfGraph(const std::string& yaml) {
  try {
    fr::Graph g(fr::ParseLaunchConfig(yaml, "g.yaml"));
  } catch (const fr::LaunchConfigError& e) {
    return e.what();
  }
  return "";
}

// PlanTalker publishes /test/plans; `extra` goes into its entry.
std::string Talker(const std::string& extra) {
  return "launch:\n  - dds: {enabled: false}\n  - node_container:\n      name: host\n      composable_node:\n"
         "        - pkg: footfall_test_components\n          plugin: footfall::test::PlanTalker\n          name: talker\n" +
         extra;
}

}  // namespace

FOOTFALL_REGISTER_COMPONENT(ParticipantProbe)

TEST(GraphBuild, RemapOfATopicTheComponentDoesNotUseIsAnError) {
  EXPECT_EQ(ErrorOfGraph(Talker("          remap: [{from: /test/plan, to: /x}]\n")),
            "g.yaml:9:26: launch[1].node_container.composable_node[0].remap[0].from: component 'talker' "
            "(footfall::test::PlanTalker) uses no topic '/test/plan' to remap (it uses: /test/plans)");
  EXPECT_EQ(ErrorOfGraph(Talker("          remap: [{from: /test/plans, to: /x}]\n")), "");
}

TEST(GraphBuild, QosOverrideOfATopicTheComponentDoesNotUseIsAnError) {
  EXPECT_EQ(ErrorOfGraph(Talker("          qos: [{topic: /test/plan, depth: 3}]\n")),
            "g.yaml:9:25: launch[1].node_container.composable_node[0].qos[0].topic: component 'talker' "
            "(footfall::test::PlanTalker) uses no topic '/test/plan' to override its QoS (it uses: /test/plans)");
  EXPECT_EQ(ErrorOfGraph(Talker("          qos: [{topic: /test/plans, depth: 3}]\n")), "");
  // Overrides name the topic after remapping.
  const std::string remapped = "          remap: [{from: /test/plans, to: /x}]\n";
  EXPECT_EQ(ErrorOfGraph(Talker(remapped + "          qos: [{topic: /x, depth: 3}]\n")), "");
  EXPECT_NE(ErrorOfGraph(Talker(remapped + "          qos: [{topic: /test/plans, depth: 3}]\n"))
                .find("uses no topic '/test/plans' to override its QoS (it uses, after its remaps: /x)"),
            std::string::npos);
}

TEST(GraphBuild, NoDdsParticipantExistsUntilTheWholeGraphIsValid) {
  // The talker creates a DDS writer when built; the probe after it counts participants; the
  // last component has a bad parameter. Validated whole first, the graph never creates one.
  auto graph = [](int count) {
    return fmt::format(R"(launch:
  - dds: {{domain_id: {}, transports: [udpv4]}}
  - node_container:
      name: host
      executor: {{threads: 0}}
      composable_node:
        - {{pkg: footfall_test_components, plugin: footfall::test::PlanTalker, name: talker}}
        - {{plugin: ParticipantProbe, name: probe}}
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: last
          param: [{{name: count, value: {}}}]
)",
                       kDomain, count);
  };
  ParticipantProbe::seen.clear();
  const std::string bad = ErrorOfGraph(graph(-3));
  EXPECT_NE(bad.find("parameter 'count' = -3 is outside [0, 1000000]"), std::string::npos) << bad;
  EXPECT_EQ(ParticipantProbe::seen, (std::vector<std::size_t>{0})) << "the probe was built in a graph with DDS";
  EXPECT_TRUE(eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->lookup_participants(kDomain).empty());

  // The control: the same graph, valid, is built twice; the real pass has the participant,
  // so the probe can see one.
  ParticipantProbe::seen.clear();
  {
    fr::Graph ok(fr::ParseLaunchConfig(graph(3), "g.yaml"));
    EXPECT_NE(ok.context().dds(), nullptr);
  }
  EXPECT_EQ(ParticipantProbe::seen, (std::vector<std::size_t>{0, 1}));
}

TEST(GraphBuild, ComponentLogsArePrintedOnceThoughBuiltTwice) {
  // The checking pass silences the component loggers and gives their levels back after.
  auto logger = fr::GetLogger("probe");
  std::ostringstream captured;
  logger->sinks().push_back(std::make_shared<spdlog::sinks::ostream_sink_mt>(captured));
  logger->set_level(spdlog::level::debug);
  {
    fr::Graph g(fr::ParseLaunchConfig(
        "launch:\n  - dds: {enabled: false}\n  - node_container:\n      name: host\n      composable_node:\n"
        "        - {plugin: ParticipantProbe, name: probe}\n",
        "g.yaml"));
  }
  logger->sinks().pop_back();
  const std::string out = captured.str();
  std::size_t n = 0;
  for (auto at = out.find("probe built"); at != std::string::npos; at = out.find("probe built", at + 1)) ++n;
  EXPECT_EQ(n, 1u) << out;
  EXPECT_EQ(logger->level(), spdlog::level::debug);
  logger->set_level(spdlog::level::info);
}
