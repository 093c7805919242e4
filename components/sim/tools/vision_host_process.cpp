#include "vision_host_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

namespace footfall::sim {

namespace {

// Sets `component.param` = text in every composable_node named `component` (added to its
// param list when missing), so the vision host runs with the runner's --param too.
void SetNodeParams(YAML::Node launch, const std::map<std::string, std::string>& params) {
  for (const auto& [key, text] : params) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) continue;  // refused earlier, by the in-process graph
    const std::string component = key.substr(0, dot), name = key.substr(dot + 1);
    for (std::size_t i = 0; i < launch.size(); ++i) {
      YAML::Node nodes = launch[i]["node_container"] ? launch[i]["node_container"]["composable_node"] : YAML::Node();
      if (!nodes || !nodes.IsSequence()) continue;
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        YAML::Node node = nodes[k];
        if (!node["name"] || node["name"].as<std::string>() != component) continue;
        if (!node["param"]) node["param"] = YAML::Node(YAML::NodeType::Sequence);
        YAML::Node list = node["param"];
        bool set = false;
        for (std::size_t j = 0; j < list.size(); ++j) {
          if (list[j]["name"] && list[j]["name"].as<std::string>() == name) {
            list[j]["value"] = text;
            set = true;
          }
        }
        if (!set) {
          YAML::Node entry;
          entry["name"] = name;
          entry["value"] = text;
          list.push_back(entry);
        }
      }
    }
  }
}

}  // namespace

void WriteGraphWithDds(const std::string& graph_path, const runtime::DdsOptions& dds, const std::string& out_path,
                       const std::map<std::string, std::string>& params) {
  YAML::Node root = YAML::LoadFile(graph_path);
  YAML::Node launch = root["launch"];
  if (!launch || !launch.IsSequence()) throw std::runtime_error(graph_path + ": no `launch:` list");
  YAML::Node d;
  d["domain_id"] = dds.domain_id;
  YAML::Node transports(YAML::NodeType::Sequence);
  if (dds.shared_memory) transports.push_back("shm");
  if (dds.udpv4) transports.push_back("udpv4");
  d["transports"] = transports;
  YAML::Node disc;
  if (dds.discovery == runtime::DdsOptions::Discovery::kServer) {
    disc["mode"] = "server";
    disc["server"] = dds.server;
    disc["server_id"] = dds.server_id;
  } else {
    disc["mode"] = "multicast";
  }
  d["discovery"] = disc;
  bool replaced = false;
  for (std::size_t i = 0; i < launch.size(); ++i) {
    if (launch[i]["dds"]) {
      launch[i]["dds"] = d;
      replaced = true;
    }
  }
  if (!replaced) {
    YAML::Node entry;
    entry["dds"] = d;
    launch.push_back(entry);
  }
  SetNodeParams(launch, params);
  std::ofstream out(out_path);
  out << "# Written by footfall scenario --two-host from " << graph_path
      << (params.empty() ? " (only `dds` changed)" : " (`dds` changed, and the runner's --param values set)") << "\n"
      << root << "\n";
  if (!out) throw std::runtime_error("cannot write " + out_path);
}

ChildHost::ChildHost(const std::vector<std::string>& argv, std::string log_path) : argv_(argv), log_path_(std::move(log_path)) {
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed for " + command());
  if (pid_ == 0) {
    setpgid(0, 0);
    const int fd = open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    std::vector<char*> args;
    for (auto& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
}

bool ChildHost::running() {
  if (exited_ || pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) exited_ = true;
  return !exited_;
}

ChildHost::~ChildHost() {
  if (!running()) return;
  kill(-pid_, SIGTERM);
  for (int i = 0; i < 500 && running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (running()) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

std::string ChildHost::command() const {
  std::string c;
  for (const auto& a : argv_) c += (c.empty() ? "" : " ") + a;
  return c;
}

std::vector<std::string> VisionHostCommand(const std::string& footfall_binary, const std::string& graph,
                                           const std::vector<GraphArg>& args, const std::string& netns) {
  std::vector<std::string> v;
  if (!netns.empty()) v = {"ip", "netns", "exec", netns};
  v.insert(v.end(), {footfall_binary, "run", graph, "--container", "vision_host"});
  for (const auto& a : args) v.push_back(a.name + ":=" + a.value);
  return v;
}

}  // namespace footfall::sim
