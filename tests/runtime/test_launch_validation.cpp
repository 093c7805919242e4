// The launch config's validation holes (issue 9): each mistake below used to escape
// without a location, crash, or pass silently. Each is now an error naming file:line:col
// and the key, and numbers out of range name the range.
#include <gtest/gtest.h>

#include "footfall/runtime/launch_config.hpp"

namespace fr = footfall::runtime;

namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    fr::ParseLaunchConfig(yaml, "bad.yaml");
  } catch (const fr::LaunchConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a LaunchConfigError: ") + e.what();
  }
  return "";
}

// A one-component config whose only parameter `x` has the value text `value` (line 5, col 57).
std::string WithParam(const std::string& value) {
  return "launch:\n  - node_container:\n      name: a\n      composable_node:\n"
         "        - {plugin: P, name: n, param: [{name: x, value: " + value + "}]}\n";
}

std::string WithDds(const std::string& dds) {
  return "launch:\n  - dds: " + dds + "\n  - node_container: {name: a, composable_node: []}\n";
}

const std::string kParamKey = "bad.yaml:5:57: launch[0].node_container.composable_node[0].param[0].value: ";

}  // namespace

TEST(LaunchValidation, IntegerBeyond64BitsNamesTheRange) {
  EXPECT_EQ(ErrorOf(WithParam("99999999999999999999")),
            kParamKey + "integer 99999999999999999999 is outside [-9223372036854775808, 9223372036854775807] "
                        "(64-bit); write it as 99999999999999999999.0 for a double");
  EXPECT_EQ(ErrorOf(WithDds("{domain_id: 99999999999999999999}")),
            "bad.yaml:2:22: launch[0].dds.domain_id: must be in [0, 232], got 99999999999999999999");
  // The largest int64 itself is fine.
  EXPECT_EQ(ErrorOf(WithParam("9223372036854775807")), "");
}

TEST(LaunchValidation, DoubleBeyondRangeNamesTheRange) {
  EXPECT_EQ(ErrorOf(WithParam("1e400")),
            kParamKey + "number 1e400 is outside the range of a double (magnitude up to 1.79769e+308; .inf for "
                        "infinity)");
  EXPECT_NE(ErrorOf(WithParam("[1, -1e400]")).find("number -1e400 is outside the range of a double"), std::string::npos);
  EXPECT_EQ(ErrorOf(WithParam("1e-400")), "");  // underflow rounds to 0: a value, not an error
  EXPECT_EQ(ErrorOf(WithParam(".inf")), "");
}

TEST(LaunchValidation, NonScalarKeyIsAnErrorWithLocation) {
  EXPECT_EQ(ErrorOf("launch:\n  - {[a, b]: 1}\n"), "bad.yaml:2:6: launch[0]: a key must be a plain name, not a list or mapping");
  EXPECT_EQ(ErrorOf("{[launch]: 1}\n"), "bad.yaml:1:2: : a key must be a plain name, not a list or mapping");
  EXPECT_EQ(ErrorOf("launch:\n  - node_container: {name: a, composable_node: [{plugin: P, name: n, {x: 1}: 2}]}\n"),
            "bad.yaml:2:70: launch[0].node_container.composable_node[0]: a key must be a plain name, not a list or mapping");
}

TEST(LaunchValidation, DiscoveryServerAddressIsCheckedAndResolved) {
  auto server = [](const std::string& s) { return WithDds("{discovery: {mode: server, server: \"" + s + "\"}}"); };
  const std::string key = "bad.yaml:2:45: launch[0].dds.discovery.server: ";
  EXPECT_EQ(ErrorOf(server("127.0.0.1:abc")), key + "port 'abc' in '127.0.0.1:abc' is not a number");
  EXPECT_EQ(ErrorOf(server("127.0.0.1:70000")), key + "port 70000 in '127.0.0.1:70000' must be in [1, 65535]");
  EXPECT_EQ(ErrorOf(server("127.0.0.1:99999999999999999999")),
            key + "port 99999999999999999999 in '127.0.0.1:99999999999999999999' must be in [1, 65535]");
  EXPECT_EQ(ErrorOf(server("127.0.0.1")), key + "must be address:port, got '127.0.0.1'");
  EXPECT_EQ(ErrorOf(server(":11811")), key + "':11811' has no host before the ':'");
  // .invalid never resolves (RFC 2606); the error says so instead of Fast DDS failing silently.
  EXPECT_EQ(ErrorOf(server("no-such-host.invalid:11811")).rfind(key + "cannot resolve host 'no-such-host.invalid' to an "
                                                                     "IPv4 address (", 0),
            0u)
      << ErrorOf(server("no-such-host.invalid:11811"));
  // A name is resolved here, once: Fast DDS gets the address.
  EXPECT_EQ(fr::ParseLaunchConfig(server("localhost:11811"), "g.yaml").dds.server, "127.0.0.1:11811");
  EXPECT_EQ(fr::ParseLaunchConfig(server("10.1.2.3:11811"), "g.yaml").dds.server, "10.1.2.3:11811");
}

TEST(LaunchValidation, DiscoveryPeersAreCheckedAndResolved) {
  auto peers = [](const std::string& list) { return WithDds("{discovery: {mode: peers, peers: [" + list + "]}}"); };
  const auto ok = fr::ParseLaunchConfig(peers("10.0.0.2, \"localhost:7412\""), "g.yaml");
  EXPECT_EQ(ok.dds.peers, (std::vector<std::string>{"10.0.0.2", "127.0.0.1:7412"}));
  EXPECT_EQ(ErrorOf(peers("10.0.0.2, \"10.0.0.3:x\"")),
            "bad.yaml:2:54: launch[0].dds.discovery.peers[1]: port 'x' in '10.0.0.3:x' is not a number");
  EXPECT_NE(ErrorOf(peers("no-such-host.invalid")).find("launch[0].dds.discovery.peers[0]: cannot resolve host"),
            std::string::npos);
  // Keys of another mode are read by nobody: refused.
  EXPECT_EQ(ErrorOf(WithDds("{discovery: {mode: multicast, peers: [10.0.0.2]}}")),
            "bad.yaml:2:47: launch[0].dds.discovery.peers: is not used with mode multicast");
}

TEST(LaunchValidation, LongUnquotedValuesNeedNoRegexRecursion) {
  // std::regex recursed once per character and overflowed the stack on values like these.
  const std::string digits(200000, '7');
  EXPECT_NE(ErrorOf(WithParam(digits)).find("is outside [-9223372036854775808, 9223372036854775807]"), std::string::npos);
  const std::string word(1000000, 'a');
  EXPECT_EQ(ErrorOf(WithParam(word)), "");
  const std::string fraction = "0." + std::string(200000, '5');
  EXPECT_EQ(ErrorOf(WithParam(fraction)), "");
  const std::string name(100000, 'n');
  EXPECT_EQ(ErrorOf("launch:\n  - node_container: {name: a, composable_node: [{plugin: P, name: " + name + "}]}\n"), "");
  EXPECT_NE(ErrorOf("launch:\n  - node_container: {name: a, composable_node: [{plugin: P, name: " + name + "-}]}\n")
                .find("is not a valid name"),
            std::string::npos);
}

TEST(LaunchValidation, QosDurationsAreBoundedByDds32BitSeconds) {
  auto qos = [](const std::string& field) {
    return "launch:\n  - node_container:\n      name: a\n      composable_node:\n"
           "        - {plugin: P, name: n, qos: [{topic: /t, " + field + "}]}\n";
  };
  EXPECT_EQ(ErrorOf(qos("deadline_s: .inf")),
            "bad.yaml:5:62: launch[0].node_container.composable_node[0].qos[0].deadline_s: must be in [0, 2147483647] s "
            "(DDS durations are 32-bit seconds), got .inf");
  EXPECT_EQ(ErrorOf(qos("liveliness_lease_s: 3e9")),
            "bad.yaml:5:70: launch[0].node_container.composable_node[0].qos[0].liveliness_lease_s: must be in "
            "[0, 2147483647] s (DDS durations are 32-bit seconds), got 3e9");
  EXPECT_NE(ErrorOf(qos("deadline_s: -1")).find("must be in [0, 2147483647] s"), std::string::npos);
  EXPECT_EQ(ErrorOf(qos("deadline_s: 2147483647")), "");
}

TEST(LaunchValidation, RosContainerKeysAreRefused) {
  auto container = [](const std::string& key) {
    return "launch:\n  - node_container: {name: a, " + key + ": x, composable_node: []}\n";
  };
  EXPECT_EQ(ErrorOf(container("namespace")),
            "bad.yaml:2:42: launch[0].node_container.namespace: is not supported (Footfall has no namespaces: use "
            "absolute topic names and remap)");
  for (const char* key : {"pkg", "exec"})
    EXPECT_NE(ErrorOf(container(key)).find(std::string("launch[0].node_container.") + key +
                                           ": is not supported (the container is the `footfall run` process itself"),
              std::string::npos)
        << key;
}

TEST(LaunchValidation, RepeatedDdsOrClockEntryNamesBoth) {
  EXPECT_EQ(ErrorOf("launch:\n  - dds: {domain_id: 1}\n  - clock: {type: sim}\n  - dds: {domain_id: 2}\n"
                    "  - node_container: {name: a, composable_node: []}\n"),
            "bad.yaml:4:5: launch[2].dds: a second dds entry (the first is at bad.yaml:2:5)");
  EXPECT_EQ(ErrorOf("launch:\n  - clock: {type: sim}\n  - clock: {type: wall}\n"
                    "  - node_container: {name: a, composable_node: []}\n"),
            "bad.yaml:3:5: launch[1].clock: a second clock entry (the first is at bad.yaml:2:5)");
}

TEST(LaunchValidation, RemapOrQosGivenTwiceForOneTopicIsAnError) {
  EXPECT_EQ(ErrorOf("launch:\n  - node_container:\n      name: a\n      composable_node:\n"
                    "        - {plugin: P, name: n, remap: [{from: /a, to: /b}, {from: /a, to: /c}]}\n"),
            "bad.yaml:5:67: launch[0].node_container.composable_node[0].remap[1].from: topic '/a' is remapped twice "
            "(first at bad.yaml:5:47: launch[0].node_container.composable_node[0].remap[0].from)");
  EXPECT_NE(ErrorOf("launch:\n  - node_container:\n      name: a\n      composable_node:\n"
                    "        - {plugin: P, name: n, qos: [{topic: /a, depth: 1}, {topic: /a, depth: 2}]}\n")
                .find("qos[1].topic: topic '/a' has two QoS overrides (first at bad.yaml:5:46"),
            std::string::npos);
}
