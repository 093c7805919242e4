// A container builds the components of a ContainerConfig into a Context; a Graph runs one
// or more containers of a launch config in this process. Building is all or nothing: the
// first failing component (unknown plugin, bad parameter, unused parameter) stops the
// build with an error naming the config location, and nothing has started.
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
  Container(Context& context, const ContainerConfig& config,
            const std::vector<std::string>& library_dirs);
  ~Container();

  void Start();
  void Stop();
  const std::string& name() const { return name_; }
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }
  /// The component named `name`, or null.
  Component* Find(const std::string& name) const;

 private:
  std::string name_;
  std::vector<std::unique_ptr<Component>> components_;
  bool started_ = false;
};

/// A whole process: the Context the config asks for and the selected containers.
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

  static std::vector<std::string> DefaultLibraryDirs();

 private:
  std::unique_ptr<Context> context_;
  std::vector<std::unique_ptr<Container>> containers_;
};

}  // namespace footfall::runtime
