#include "footfall/runtime/container.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "footfall/runtime/component_registry.hpp"

namespace footfall::runtime {

Container::Container(Context& context, const ContainerConfig& config,
                     const std::vector<std::string>& library_dirs)
    : name_(config.name) {
  for (const auto& node : config.nodes) {
    try {
      if (!node.pkg.empty()) LoadComponentLibrary(node.pkg, library_dirs);
      ComponentOptions options;
      options.context = &context;
      options.name = node.name;
      options.parameters = node.parameters;
      options.remappings = node.remappings;
      options.qos_overrides = node.qos_overrides;
      auto component = ComponentRegistry::Instance().Create(node.plugin, options);
      const auto unused = component->parameters().Unused();
      if (!unused.empty()) {
        std::vector<std::string> lines;
        for (const auto& [pname, where] : unused)
          lines.push_back(fmt::format("{}: parameter '{}' is not declared by {}", where, pname, node.plugin));
        throw LaunchConfigError(fmt::format("{}", fmt::join(lines, "\n")));
      }
      components_.push_back(std::move(component));
    } catch (const LaunchConfigError&) {
      throw;
    } catch (const ParameterError& e) {
      throw LaunchConfigError(e.what());  // it names the file, line, component and parameter
    } catch (const std::exception& e) {
      throw LaunchConfigError(fmt::format("{}: container '{}', component '{}' ({}): {}", node.where,
                                          config.name, node.name, node.plugin, e.what()));
    }
  }
}

Container::~Container() {
  Stop();
  // Destroy in reverse order of creation, as the graph was built.
  while (!components_.empty()) components_.pop_back();
}

void Container::Start() {
  if (started_) return;
  started_ = true;
  for (auto& c : components_) c->OnStart();
}

void Container::Stop() {
  if (!started_) return;
  started_ = false;
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) (*it)->OnStop();
}

Component* Container::Find(const std::string& name) const {
  for (const auto& c : components_)
    if (c->name() == name) return c.get();
  return nullptr;
}

std::vector<std::string> Graph::DefaultLibraryDirs() { return DefaultComponentSearchPath(); }

Graph::Graph(const LaunchConfig& config, const std::string& only_container,
             std::vector<std::string> library_dirs) {
  std::vector<const ContainerConfig*> selected;
  if (only_container.empty()) {
    for (const auto& c : config.containers) selected.push_back(&c);
  } else {
    selected.push_back(&config.Container(only_container));
  }
  ContextOptions options;
  options.enable_dds = config.dds_enabled;
  options.dds = config.dds;
  options.clock = config.clock;
  // Containers in one process share one executor: it gets the most threads any asks for.
  options.executor_threads = 0;
  for (const auto* c : selected) options.executor_threads = std::max(options.executor_threads, c->threads);
  context_ = std::make_unique<Context>(options);
  for (const auto* c : selected)
    containers_.push_back(std::make_unique<Container>(*context_, *c, library_dirs));
}

Graph::~Graph() {
  Stop();
  containers_.clear();
  context_.reset();
}

void Graph::Start() {
  context_->Start();
  for (auto& c : containers_) c->Start();
}

void Graph::Stop() {
  for (auto it = containers_.rbegin(); it != containers_.rend(); ++it) (*it)->Stop();
  if (context_) context_->Stop();
}

Component* Graph::Find(const std::string& component_name) const {
  for (const auto& c : containers_)
    if (auto* found = c->Find(component_name)) return found;
  return nullptr;
}

}  // namespace footfall::runtime
