// The scenario runner's two-host mode: the vision host's container as a separate
// `footfall run GRAPH --container vision_host name:=value...` process, optionally in its own
// network namespace, talking to the runner's motion host over DDS/UDP only. Its launch
// config is the runner's graph with only the `dds` entry rewritten (domain, UDP only,
// discovery), written beside the report so the run can be repeated by hand.
#pragma once

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

#include "footfall/runtime/dds_participant.hpp"
#include "scenario_graph_args.hpp"

namespace footfall::sim {

/// Writes `graph_path` with its `dds` entry replaced by `dds` (YAML, comments dropped) to
/// `out_path`, and each `component.param` of `params` (the runner's --param) set in that
/// component's param list, so both hosts run what the command line said. Throws
/// std::runtime_error naming the file when it cannot.
void WriteGraphWithDds(const std::string& graph_path, const runtime::DdsOptions& dds, const std::string& out_path,
                       const std::map<std::string, std::string>& params = {});

class ChildHost {
 public:
  /// Starts `argv` (stdout and stderr to `log_path`) in its own process group.
  ChildHost(const std::vector<std::string>& argv, std::string log_path);
  /// SIGTERM, then SIGKILL after 5 s.
  ~ChildHost();
  ChildHost(const ChildHost&) = delete;
  ChildHost& operator=(const ChildHost&) = delete;

  bool running();
  const std::string& log_path() const { return log_path_; }
  std::string command() const;

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  std::vector<std::string> argv_;
  std::string log_path_;
};

/// The command line of the vision host for `graph` with `args`, run through
/// `ip netns exec NS` when `netns` is not empty.
std::vector<std::string> VisionHostCommand(const std::string& footfall_binary, const std::string& graph,
                                           const std::vector<GraphArg>& args, const std::string& netns);

}  // namespace footfall::sim
