// Launch configs: YAML shaped like ROS 2's launch files for composable node containers,
// plus the process-wide DDS and clock settings:
//
//   launch:
//     - arg: {name: walk_speed, default: 0.3, description: "m/s"}   # DeclareLaunchArgument
//     - dds: {domain_id: 0, transports: [shm, udpv4], discovery: {mode: multicast}}
//     - security: {enclave: /motion_host, keystore: keys}   # DDS Security (dds_security.hpp)
//     - clock: {type: wall}            # or sim (simulated time, /clock across hosts)
//     - node_container:
//         name: motion_host
//         executor: {threads: 2}
//         composable_node:
//           - pkg: footfall_sim_components   # the library that holds the plugin
//             plugin: footfall::sim::RobotComponent
//             name: robot
//             param: [{name: rate_hz, value: 500.0}]
//             remap: [{from: /robot/state, to: /robot2/state}]
//             qos: [{topic: /robot/state, reliability: best_effort, depth: 1}]
//
// Launch arguments (ROS 2's DeclareLaunchArgument and `$(var NAME)`): an `arg` entry
// declares NAME with an optional default; the command line gives `NAME:=VALUE`. Any scalar
// value may hold `$(var NAME)`: as the whole plain value it is typed as if the argument's
// text were written there ("0.3" a double, "true" a bool); inside a longer or quoted value
// the result is a string. Undeclared, missing, extra and malformed arguments are errors.
//
// Every unknown key, wrong type or bad value is an error naming the file, the line and
// the key; the loader checks the whole file before anything is created.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/dds_security.hpp"

namespace footfall::runtime {

class LaunchConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeConfig {
  std::string pkg;     ///< component library to load ("" = already linked in)
  std::string plugin;  ///< registered class name
  std::string name;
  ParameterSet parameters;
  std::map<std::string, std::string> remappings;
  std::map<std::string, QosOverride> qos_overrides;
  std::string where;   ///< "file:line:col" of the node's entry
  /// "file:line:col: key" of each remap (by `from`) and QoS override (by topic), for the
  /// graph's check that the component uses the topic.
  std::map<std::string, std::string> remap_where;
  std::map<std::string, std::string> qos_where;
};

struct ContainerConfig {
  std::string name;
  int threads = 2;
  std::vector<NodeConfig> nodes;
  std::string where;
};

/// A declared launch argument and the value it has in this load.
struct LaunchArgument {
  std::string name;
  std::optional<std::string> default_value;
  std::string description;
  std::string where;  ///< "file:line:col" of the declaration
  std::string value;  ///< effective (text; typed where it is used)
  bool from_command_line = false;
  /// "command line", or "default in FILE:LINE".
  std::string Source() const;
};

struct LaunchConfig {
  std::string file;
  std::vector<LaunchArgument> args;  ///< in declaration order
  DdsOptions dds;
  bool dds_enabled = true;
  /// The `security:` entry; the Graph resolves it with the ROS_SECURITY_* variables
  /// (ResolveSecurity) into dds.security when DDS is on.
  SecurityConfig security;
  ClockType clock = ClockType::kWall;
  std::vector<ContainerConfig> containers;

  /// The container named `name`; throws LaunchConfigError listing the names if absent.
  const ContainerConfig& Container(const std::string& name) const;
  /// The argument `name`, or null if the file does not declare it.
  const LaunchArgument* Arg(const std::string& name) const;
  /// One line: "scenario:=flat.yaml (command line), seed:=1 (default in g.yaml:5)", or
  /// "none declared".
  std::string ArgsSummary() const;
};

/// Launch arguments given as they are on a ROS 2 command line ("name:=value" words).
/// Throws LaunchConfigError for a word without ":=", a bad name or a name given twice.
std::map<std::string, std::string> ParseLaunchArguments(const std::vector<std::string>& words);

/// A parameter value from YAML text, typed as the launch config would type it ("3" is an
/// int, "0.5" a double, "true" a bool, "[1, 2]" a list, anything else a string).
ParameterValue ParseParameterText(const std::string& yaml_text);

/// Parses and validates `path` with the launch arguments `args` (name -> value text).
/// Throws LaunchConfigError("file:line:col: key: what").
LaunchConfig LoadLaunchConfig(const std::string& path, const std::map<std::string, std::string>& args = {});
/// Same, from text; `file` names it in errors.
LaunchConfig ParseLaunchConfig(const std::string& yaml_text, const std::string& file,
                               const std::map<std::string, std::string>& args = {});

}  // namespace footfall::runtime
