#include "footfall/runtime/launch_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace footfall::runtime {

namespace {

// Walks the YAML tree keeping the file and key path for every error.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string Where(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return file_;
    return fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1);
  }

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    throw LaunchConfigError(fmt::format("{}: {}: {}", Where(n), key, what));
  }

  void ExpectMap(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) Fail(n, key, "must be a mapping");
  }
  void ExpectSeq(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) Fail(n, key, "must be a list");
  }

  /// Rejects keys outside `allowed` (typos fail instead of being ignored).
  void OnlyKeys(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed) const {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::vector<std::string> names(allowed.begin(), allowed.end());
        Fail(kv.first, key + "." + k, fmt::format("unknown key (allowed: {})", fmt::join(names, ", ")));
      }
    }
  }

  std::string String(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "must be a string");
    return n.as<std::string>();
  }
  std::string RequiredString(const YAML::Node& parent, const std::string& field, const std::string& key) const {
    const YAML::Node n = parent[field];
    if (!n) Fail(parent, key + "." + field, "is required");
    const std::string s = String(n, key + "." + field);
    if (s.empty()) Fail(n, key + "." + field, "must not be empty");
    return s;
  }
  long Int(const YAML::Node& n, const std::string& key, long lo, long hi) const {
    long v = 0;
    if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<long>::decode(n, v))
      Fail(n, key, fmt::format("must be an integer, got '{}'", n.IsScalar() ? n.Scalar() : "a collection"));
    if (v < lo || v > hi) Fail(n, key, fmt::format("must be in [{}, {}], got {}", lo, hi, v));
    return v;
  }
  double Double(const YAML::Node& n, const std::string& key, double lo) const {
    double v = 0;
    if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<double>::decode(n, v))
      Fail(n, key, fmt::format("must be a number, got '{}'", n.IsScalar() ? n.Scalar() : "a collection"));
    if (!(v >= lo)) Fail(n, key, fmt::format("must be >= {}, got {}", lo, v));
    return v;
  }
  bool Bool(const YAML::Node& n, const std::string& key) const {
    bool v = false;
    if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<bool>::decode(n, v))
      Fail(n, key, fmt::format("must be true or false, got '{}'", n.IsScalar() ? n.Scalar() : "a collection"));
    return v;
  }

 private:
  std::string file_;
};

// A parameter value from YAML: plain scalars are typed by their text (true/false, an
// integer, a number), quoted ones are strings; lists must hold one kind.
ParameterValue ToParameter(const Reader& r, const YAML::Node& n, const std::string& key) {
  static const std::regex kInt(R"(^[-+]?[0-9]+$)");
  static const std::regex kFloat(R"(^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$|^[-+]?\.(inf|Inf|INF)$)");
  auto scalar = [&](const YAML::Node& s) -> ParameterValue {
    const std::string t = s.Scalar();
    if (s.Tag() != "!") {
      if (t == "true" || t == "True") return true;
      if (t == "false" || t == "False") return false;
      if (std::regex_match(t, kInt)) return static_cast<std::int64_t>(std::stoll(t));
      if (std::regex_match(t, kFloat)) return s.as<double>();
    }
    return t;
  };
  if (n.IsScalar()) return scalar(n);
  if (n.IsSequence()) {
    std::vector<ParameterValue> items;
    for (const auto& e : n) {
      if (!e.IsScalar()) r.Fail(e, key, "list items must be scalars");
      items.push_back(scalar(e));
    }
    bool all_int = true, all_num = true, all_str = true;
    for (const auto& v : items) {
      all_int &= std::holds_alternative<std::int64_t>(v);
      all_num &= std::holds_alternative<std::int64_t>(v) || std::holds_alternative<double>(v);
      all_str &= std::holds_alternative<std::string>(v);
    }
    if (items.empty() || all_num) {
      if (all_int && !items.empty()) {
        std::vector<std::int64_t> out;
        for (const auto& v : items) out.push_back(std::get<std::int64_t>(v));
        return out;
      }
      std::vector<double> out;
      for (const auto& v : items)
        out.push_back(std::holds_alternative<double>(v) ? std::get<double>(v)
                                                        : static_cast<double>(std::get<std::int64_t>(v)));
      return out;
    }
    if (all_str) {
      std::vector<std::string> out;
      for (const auto& v : items) out.push_back(std::get<std::string>(v));
      return out;
    }
    r.Fail(n, key, "a list must hold only numbers or only strings");
  }
  r.Fail(n, key, "must be a scalar or a list of scalars");
}

void ParseDds(const Reader& r, const YAML::Node& n, const std::string& key, LaunchConfig* out) {
  r.ExpectMap(n, key);
  r.OnlyKeys(n, key, {"domain_id", "transports", "discovery", "enabled", "participant_name"});
  if (n["enabled"]) out->dds_enabled = r.Bool(n["enabled"], key + ".enabled");
  if (n["domain_id"]) out->dds.domain_id = static_cast<int>(r.Int(n["domain_id"], key + ".domain_id", 0, 232));
  if (n["participant_name"]) out->dds.participant_name = r.String(n["participant_name"], key + ".participant_name");
  if (const auto t = n["transports"]) {
    r.ExpectSeq(t, key + ".transports");
    out->dds.shared_memory = out->dds.udpv4 = false;
    for (const auto& e : t) {
      const std::string s = r.String(e, key + ".transports");
      if (s == "shm") out->dds.shared_memory = true;
      else if (s == "udpv4") out->dds.udpv4 = true;
      else r.Fail(e, key + ".transports", fmt::format("unknown transport '{}' (shm, udpv4)", s));
    }
    if (!out->dds.shared_memory && !out->dds.udpv4) r.Fail(t, key + ".transports", "needs at least one transport");
  }
  if (const auto d = n["discovery"]) {
    const std::string k = key + ".discovery";
    r.ExpectMap(d, k);
    r.OnlyKeys(d, k, {"mode", "server", "server_id", "peers"});
    const std::string mode = d["mode"] ? r.String(d["mode"], k + ".mode") : "multicast";
    if (mode == "multicast") {
      out->dds.discovery = DdsOptions::Discovery::kMulticast;
    } else if (mode == "server") {
      out->dds.discovery = DdsOptions::Discovery::kServer;
      out->dds.server = r.RequiredString(d, "server", k);
      if (d["server_id"]) out->dds.server_id = static_cast<int>(r.Int(d["server_id"], k + ".server_id", 0, 255));
    } else if (mode == "peers") {
      out->dds.discovery = DdsOptions::Discovery::kPeers;
      if (!d["peers"]) r.Fail(d, k + ".peers", "is required with mode peers");
      r.ExpectSeq(d["peers"], k + ".peers");
      for (const auto& p : d["peers"]) out->dds.peers.push_back(r.String(p, k + ".peers"));
    } else {
      r.Fail(d["mode"], k + ".mode", fmt::format("unknown mode '{}' (multicast, server, peers)", mode));
    }
  }
  if (auto err = out->dds.Validate(); !err.empty()) r.Fail(n, key, err);
}

QosOverride ParseQos(const Reader& r, const YAML::Node& n, const std::string& key) {
  QosOverride q;
  q.where = r.Where(n);
  if (const auto v = n["reliability"]) {
    const std::string s = r.String(v, key + ".reliability");
    if (s == "reliable") q.reliability = Reliability::kReliable;
    else if (s == "best_effort") q.reliability = Reliability::kBestEffort;
    else r.Fail(v, key + ".reliability", fmt::format("unknown value '{}' (reliable, best_effort)", s));
  }
  if (const auto v = n["durability"]) {
    const std::string s = r.String(v, key + ".durability");
    if (s == "volatile") q.durability = Durability::kVolatile;
    else if (s == "transient_local") q.durability = Durability::kTransientLocal;
    else r.Fail(v, key + ".durability", fmt::format("unknown value '{}' (volatile, transient_local)", s));
  }
  if (const auto v = n["depth"]) q.depth = static_cast<int>(r.Int(v, key + ".depth", 1, 100000));
  if (const auto v = n["deadline_s"]) q.deadline_s = r.Double(v, key + ".deadline_s", 0.0);
  if (const auto v = n["liveliness_lease_s"]) q.liveliness_lease_s = r.Double(v, key + ".liveliness_lease_s", 0.0);
  if (const auto v = n["cross_process"]) q.cross_process = r.Bool(v, key + ".cross_process");
  return q;
}

NodeConfig ParseNode(const Reader& r, const YAML::Node& n, const std::string& key) {
  r.ExpectMap(n, key);
  r.OnlyKeys(n, key, {"pkg", "plugin", "name", "param", "remap", "qos"});
  NodeConfig node;
  node.where = r.Where(n);
  if (n["pkg"]) node.pkg = r.String(n["pkg"], key + ".pkg");
  node.plugin = r.RequiredString(n, "plugin", key);
  node.name = r.RequiredString(n, "name", key);
  static const std::regex kName(R"(^[A-Za-z_][A-Za-z0-9_]*$)");
  if (!std::regex_match(node.name, kName))
    r.Fail(n["name"], key + ".name", fmt::format("'{}' is not a valid name (letters, digits, _)", node.name));
  if (const auto p = n["param"]) {
    r.ExpectSeq(p, key + ".param");
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::string k = fmt::format("{}.param[{}]", key, i);
      r.ExpectMap(p[i], k);
      r.OnlyKeys(p[i], k, {"name", "value"});
      const std::string pname = r.RequiredString(p[i], "name", k);
      if (!p[i]["value"]) r.Fail(p[i], k + ".value", "is required");
      if (node.parameters.Has(pname)) r.Fail(p[i], k + ".name", fmt::format("parameter '{}' is set twice", pname));
      node.parameters.Set(pname, ToParameter(r, p[i]["value"], k + ".value"),
                          r.Where(p[i]["value"]) + ": " + k + ".value");
    }
  }
  if (const auto m = n["remap"]) {
    r.ExpectSeq(m, key + ".remap");
    for (std::size_t i = 0; i < m.size(); ++i) {
      const std::string k = fmt::format("{}.remap[{}]", key, i);
      r.ExpectMap(m[i], k);
      r.OnlyKeys(m[i], k, {"from", "to"});
      const std::string from = r.RequiredString(m[i], "from", k), to = r.RequiredString(m[i], "to", k);
      if (from[0] != '/' || to[0] != '/') r.Fail(m[i], k, "topic names must be absolute (start with '/')");
      node.remappings[from] = to;
    }
  }
  if (const auto q = n["qos"]) {
    r.ExpectSeq(q, key + ".qos");
    for (std::size_t i = 0; i < q.size(); ++i) {
      const std::string k = fmt::format("{}.qos[{}]", key, i);
      r.ExpectMap(q[i], k);
      r.OnlyKeys(q[i], k, {"topic", "reliability", "durability", "depth", "deadline_s", "liveliness_lease_s", "cross_process"});
      const std::string topic = r.RequiredString(q[i], "topic", k);
      node.qos_overrides[topic] = ParseQos(r, q[i], k);
    }
  }
  return node;
}

ContainerConfig ParseContainer(const Reader& r, const YAML::Node& n, const std::string& key) {
  r.ExpectMap(n, key);
  r.OnlyKeys(n, key, {"name", "executor", "composable_node", "pkg", "exec", "namespace"});
  ContainerConfig c;
  c.where = r.Where(n);
  c.name = r.RequiredString(n, "name", key);
  if (const auto e = n["executor"]) {
    r.ExpectMap(e, key + ".executor");
    r.OnlyKeys(e, key + ".executor", {"threads"});
    if (e["threads"]) c.threads = static_cast<int>(r.Int(e["threads"], key + ".executor.threads", 0, 64));
  }
  const auto nodes = n["composable_node"];
  if (!nodes) r.Fail(n, key + ".composable_node", "is required (a list of components)");
  r.ExpectSeq(nodes, key + ".composable_node");
  std::set<std::string> names;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string k = fmt::format("{}.composable_node[{}]", key, i);
    NodeConfig node = ParseNode(r, nodes[i], k);
    if (!names.insert(node.name).second) r.Fail(nodes[i]["name"], k + ".name", fmt::format("duplicate component name '{}'", node.name));
    c.nodes.push_back(std::move(node));
  }
  return c;
}

}  // namespace

const ContainerConfig& LaunchConfig::Container(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& c : containers) {
    if (c.name == name) return c;
    names.push_back(c.name);
  }
  throw LaunchConfigError(fmt::format("{}: no container named '{}' (containers: {})", file, name,
                                      fmt::join(names, ", ")));
}

LaunchConfig ParseLaunchConfig(const std::string& yaml_text, const std::string& file) {
  Reader r(file);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw LaunchConfigError(fmt::format("{}:{}:{}: YAML syntax error: {}", file, e.mark.line + 1,
                                        e.mark.column + 1, e.msg));
  }
  LaunchConfig cfg;
  cfg.file = file;
  if (!root || !root.IsMap()) throw LaunchConfigError(file + ": the file must be a mapping with a 'launch' list");
  r.OnlyKeys(root, "", {"launch"});
  const auto launch = root["launch"];
  if (!launch) r.Fail(root, "launch", "is required");
  r.ExpectSeq(launch, "launch");
  std::set<std::string> container_names, component_names;
  for (std::size_t i = 0; i < launch.size(); ++i) {
    const auto& entry = launch[i];
    const std::string key = fmt::format("launch[{}]", i);
    r.ExpectMap(entry, key);
    if (entry.size() != 1) r.Fail(entry, key, "each entry holds one of: dds, clock, node_container");
    const std::string kind = entry.begin()->first.as<std::string>();
    const YAML::Node body = entry.begin()->second;
    if (kind == "dds") {
      ParseDds(r, body, key + ".dds", &cfg);
    } else if (kind == "clock") {
      r.ExpectMap(body, key + ".clock");
      r.OnlyKeys(body, key + ".clock", {"type"});
      const std::string t = body["type"] ? r.String(body["type"], key + ".clock.type") : "wall";
      if (t == "wall") cfg.clock = ClockType::kWall;
      else if (t == "sim") cfg.clock = ClockType::kSimulated;
      else r.Fail(body["type"], key + ".clock.type", fmt::format("unknown clock '{}' (wall, sim)", t));
    } else if (kind == "node_container") {
      ContainerConfig c = ParseContainer(r, body, key + ".node_container");
      if (!container_names.insert(c.name).second)
        r.Fail(body["name"], key + ".node_container.name", fmt::format("duplicate container name '{}'", c.name));
      for (std::size_t j = 0; j < c.nodes.size(); ++j)
        if (!component_names.insert(c.nodes[j].name).second)
          r.Fail(body["composable_node"][j]["name"], fmt::format("{}.node_container.composable_node[{}].name", key, j),
                 fmt::format("component name '{}' is used in another container too", c.nodes[j].name));
      cfg.containers.push_back(std::move(c));
    } else {
      r.Fail(entry.begin()->first, key + "." + kind, "unknown entry (dds, clock, node_container)");
    }
  }
  if (cfg.containers.empty()) r.Fail(launch, "launch", "no node_container entry: nothing to run");
  return cfg;
}

ParameterValue ParseParameterText(const std::string& yaml_text) {
  Reader r("parameter");
  YAML::Node n;
  try {
    n = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw LaunchConfigError("parameter value '" + yaml_text + "': YAML syntax error: " + e.msg);
  }
  if (!n) return yaml_text;
  return ToParameter(r, n, "value");
}

LaunchConfig LoadLaunchConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LaunchConfigError(path + ": cannot open the launch config");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseLaunchConfig(ss.str(), path);
}

}  // namespace footfall::runtime
