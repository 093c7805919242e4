// Launch configs: YAML shaped like ROS 2's launch files for composable node containers,
// plus the process-wide DDS and clock settings:
//
//   launch:
//     - dds: {domain_id: 0, transports: [shm, udpv4], discovery: {mode: multicast}}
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
// Every unknown key, wrong type or bad value is an error naming the file, the line and
// the key; the loader checks the whole file before anything is created.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/dds_participant.hpp"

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
};

struct ContainerConfig {
  std::string name;
  int threads = 2;
  std::vector<NodeConfig> nodes;
  std::string where;
};

struct LaunchConfig {
  std::string file;
  DdsOptions dds;
  bool dds_enabled = true;
  ClockType clock = ClockType::kWall;
  std::vector<ContainerConfig> containers;

  /// The container named `name`; throws LaunchConfigError listing the names if absent.
  const ContainerConfig& Container(const std::string& name) const;
};

/// A parameter value from YAML text, typed as the launch config would type it ("3" is an
/// int, "0.5" a double, "true" a bool, "[1, 2]" a list, anything else a string).
ParameterValue ParseParameterText(const std::string& yaml_text);

/// Parses and validates `path`. Throws LaunchConfigError("file:line:col: key: what").
LaunchConfig LoadLaunchConfig(const std::string& path);
/// Same, from text; `file` names it in errors.
LaunchConfig ParseLaunchConfig(const std::string& yaml_text, const std::string& file);

}  // namespace footfall::runtime
