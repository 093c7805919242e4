// A container builds the components of a ContainerConfig into a Context; a Graph runs one
// or more containers of a launch config in this process. Building is all or nothing: the
// first failing component (unknown plugin, bad parameter, unused parameter, a remap or QoS
// override of a topic it does not use) stops the build with an error naming the config
// location, and nothing has started; the whole graph is checked before any DDS entity
// exists (see Graph).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "footfall/runtime/component.hpp"
#include "footfall/runtime/context.hpp"
#include "footfall/runtime/launch_config.hpp"

namespace footfall::runtime {

class Container {
 public:
  /// Loads libraries and creates every component; throws LaunchConfigError on failure.
  /// `check_topics`: also build each component that has remaps or QoS overrides once more
  /// without them, in a private context, to learn the topics its code uses, and refuse
  /// remaps and overrides of topics it does not use (Graph does this in its checking pass).
  Container(Context& context, const ContainerConfig& config,
            const std::vector<std::string>& library_dirs, bool check_topics = false);
  ~Container();

  void Start();
  void Stop();
  const std::string& name() const { return name_; }
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }
  /// The component named `name`, or null.
  Component* Find(const std::string& name) const;
  /// The config entry the component at `index` of components() was built from.
  const NodeConfig& node(std::size_t index) const { return nodes_.at(index); }

 private:
  std::string name_;
  std::vector<NodeConfig> nodes_;
  std::vector<std::unique_ptr<Component>> components_;
  bool started_ = false;
};

/// A whole process: the Context the config asks for and the selected containers.
///
/// Construction is two passes. The first builds every selected component in a Context
/// with DDS off (parameters, unused parameters, QoS, topic types, remaps and QoS overrides
/// are all checked there) and destroys it; only if the whole graph passes does the second
/// build it for real, with the DDS participant the config asks for. So a bad last
/// component leaves no trace on the network: no participant, no endpoint. (Deferring
/// entity creation to Start would do the same, but every topic, publisher and the
/// remote-reader counts would need a "not yet" state; building twice keeps one path of
/// construction. Components must therefore be cheap and free of outside effects in their
/// constructors, which the runtime already asks of them: they start nothing until OnStart.
/// Their log output is silenced during the first pass.)
class Graph {
 public:
  /// `only_container` empty: all containers of the config in this process.
  Graph(const LaunchConfig& config, const std::string& only_container = "",
        std::vector<std::string> library_dirs = DefaultLibraryDirs());
  ~Graph();

  void Start();
  void Stop();
  Context& context() { return *context_; }
  Component* Find(const std::string& component_name) const;
  const std::vector<std::unique_ptr<Container>>& containers() const { return containers_; }
  /// The config's file and its launch arguments as loaded.
  const std::string& file() const { return file_; }
  const std::vector<LaunchArgument>& args() const { return args_; }

  static std::vector<std::string> DefaultLibraryDirs();

 private:
  std::string file_;
  std::vector<LaunchArgument> args_;
  std::unique_ptr<Context> context_;
  std::vector<std::unique_ptr<Container>> containers_;
};

/// Every component's effective parameters as JSON: the launch arguments, then per
/// component (container, name, plugin) each declared parameter with its type, value, the
/// component's default, its origin ("default", "config", "arg", "program") and where it
/// was set. `footfall run --dump-params` writes it; `footfall scenario` can too.
std::string EffectiveParametersJson(const Graph& graph);
/// The same as text, one line per parameter (`footfall run --print-params`).
std::string EffectiveParametersText(const Graph& graph);

}  // namespace footfall::runtime
