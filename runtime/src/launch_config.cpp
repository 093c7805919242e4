#include "footfall/runtime/launch_config.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netdb.h>
#include <yaml-cpp/yaml.h>

#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "launch_scanner.hpp"

namespace footfall::runtime {

namespace {

namespace ls = launch_scanner;

// DDS durations hold 32-bit signed seconds (Duration_t); a longer deadline or lease would
// wrap around in Fast DDS.
constexpr double kMaxDdsSeconds = 2147483647.0;

// Walks the YAML tree keeping the file and key path for every error. Values that came
// from a launch argument carry a note ("$(var x) = 3 from the command line") that every
// location naming them shows.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string Where(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return file_;
    std::string w = fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1);
    if (n.IsScalar())
      if (auto it = notes_.find({m.line, m.column}); it != notes_.end()) w += " (" + it->second + ")";
    return w;
  }
  /// Where(n) without the note: the position alone.
  std::string Position(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return m.line < 0 ? file_ : fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1);
  }
  void Note(const YAML::Node& n, std::string note) { notes_[{n.Mark().line, n.Mark().column}] = std::move(note); }
  bool HasNote(const YAML::Node& n) const { return notes_.count({n.Mark().line, n.Mark().column}) > 0; }
  const std::string& file() const { return file_; }

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    throw LaunchConfigError(fmt::format("{}: {}: {}", Where(n), key, what));
  }

  void ExpectMap(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) Fail(n, key, "must be a mapping");
  }
  void ExpectSeq(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) Fail(n, key, "must be a list");
  }

  /// A mapping key as text; a list or mapping used as a key is an error (yaml-cpp would
  /// throw a bare conversion error without a location).
  std::string Key(const YAML::Node& k, const std::string& key) const {
    if (!k.IsScalar()) Fail(k, key, "a key must be a plain name, not a list or mapping");
    return k.Scalar();
  }

  /// Rejects keys outside `allowed` (typos fail instead of being ignored).
  void OnlyKeys(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed) const {
    for (const auto& kv : n) {
      const std::string k = Key(kv.first, key);
      if (!allowed.count(k)) {
        std::vector<std::string> names(allowed.begin(), allowed.end());
        Fail(kv.first, key + "." + k, fmt::format("unknown key (allowed: {})", fmt::join(names, ", ")));
      }
    }
  }

  std::string String(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "must be a string");
    return n.Scalar();
  }
  std::string RequiredString(const YAML::Node& parent, const std::string& field, const std::string& key) const {
    const YAML::Node n = parent[field];
    if (!n) Fail(parent, key + "." + field, "is required");
    const std::string s = String(n, key + "." + field);
    if (s.empty()) Fail(n, key + "." + field, "must not be empty");
    return s;
  }
  long Int(const YAML::Node& n, const std::string& key, long lo, long hi) const {
    std::int64_t v = 0;
    const auto status = n.IsScalar() && n.Tag() != "!" ? ls::ParseInteger(n.Scalar(), &v) : ls::NumberStatus::kNotANumber;
    if (status == ls::NumberStatus::kNotANumber)
      Fail(n, key, fmt::format("must be an integer, got '{}'", n.IsScalar() ? n.Scalar() : "a collection"));
    if (status == ls::NumberStatus::kOutOfRange || v < lo || v > hi)
      Fail(n, key, fmt::format("must be in [{}, {}], got {}", lo, hi, n.Scalar()));
    return static_cast<long>(v);
  }
  double Double(const YAML::Node& n, const std::string& key, double lo, double hi, const char* unit = "") const {
    double v = 0;
    const auto status = n.IsScalar() && n.Tag() != "!" ? ls::ParseDouble(n.Scalar(), &v) : ls::NumberStatus::kNotANumber;
    if (status == ls::NumberStatus::kNotANumber)
      Fail(n, key, fmt::format("must be a number, got '{}'", n.IsScalar() ? n.Scalar() : "a collection"));
    if (status == ls::NumberStatus::kOutOfRange || !(v >= lo && v <= hi))
      Fail(n, key, fmt::format("must be in [{}, {}]{}, got {}", lo, hi, unit, n.Scalar()));
    return v;
  }
  bool Bool(const YAML::Node& n, const std::string& key) const {
    if (n.IsScalar() && n.Tag() != "!") {
      const std::string& t = n.Scalar();
      if (t == "true" || t == "True" || t == "TRUE") return true;
      if (t == "false" || t == "False" || t == "FALSE") return false;
    }
    Fail(n, key, fmt::format("must be true or false, got '{}'", n.IsScalar() ? n.Scalar() : "a collection"));
  }

 private:
  std::string file_;
  std::map<std::pair<int, int>, std::string> notes_;  // by (line, column) of a scalar
};

// A parameter value from YAML: plain scalars are typed by their text (true/false, an
// integer, a number), quoted ones are strings; lists must hold one kind.
ParameterValue ToParameter(const Reader& r, const YAML::Node& n, const std::string& key) {
  auto scalar = [&](const YAML::Node& s) -> ParameterValue {
    const std::string& t = s.Scalar();
    if (s.Tag() != "!") {
      if (t == "true" || t == "True") return true;
      if (t == "false" || t == "False") return false;
      if (ls::IsIntegerText(t)) {
        std::int64_t i = 0;
        if (ls::ParseInteger(t, &i) != ls::NumberStatus::kOk)
          r.Fail(s, key, fmt::format("integer {} is outside [{}, {}] (64-bit); write it as {}.0 for a double", t,
                                     INT64_MIN, INT64_MAX, t));
        return i;
      }
      if (ls::IsFloatText(t)) {
        double d = 0;
        if (ls::ParseDouble(t, &d) != ls::NumberStatus::kOk)
          r.Fail(s, key, fmt::format("number {} is outside the range of a double (magnitude up to {:g}; .inf for "
                                     "infinity)", t, std::numeric_limits<double>::max()));
        return d;
      }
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

// ---- launch arguments --------------------------------------------------------------

std::string DeclaredNames(const std::vector<LaunchArgument>& args) {
  if (args.empty()) return "the file declares none";
  std::vector<std::string> names;
  for (const auto& a : args) names.push_back(a.name);
  return "declared: " + fmt::format("{}", fmt::join(names, ", "));
}

// Reads every `- arg:` entry of the launch list and gives each its value: the command
// line's, else the default. Arguments may be declared anywhere in the list.
std::vector<LaunchArgument> ReadArguments(const Reader& r, const YAML::Node& launch,
                                          const std::map<std::string, std::string>& given) {
  std::vector<LaunchArgument> args;
  std::map<std::string, std::string> declared_at;
  for (std::size_t i = 0; i < launch.size(); ++i) {
    const YAML::Node entry = launch[i];
    if (!entry.IsMap() || entry.size() != 1 || !entry.begin()->first.IsScalar() ||
        entry.begin()->first.Scalar() != "arg")
      continue;  // the main pass reports malformed entries
    const std::string key = fmt::format("launch[{}].arg", i);
    const YAML::Node body = entry.begin()->second;
    r.ExpectMap(body, key);
    r.OnlyKeys(body, key, {"name", "default", "description"});
    LaunchArgument a;
    a.name = r.RequiredString(body, "name", key);
    a.where = r.Position(body);
    if (!ls::IsName(a.name))
      r.Fail(body["name"], key + ".name", fmt::format("'{}' is not a valid name (letters, digits, _)", a.name));
    if (auto [it, fresh] = declared_at.emplace(a.name, r.Position(body)); !fresh)
      r.Fail(body["name"], key + ".name", fmt::format("launch argument '{}' is declared twice (first at {})", a.name, it->second));
    if (const YAML::Node d = body["default"]) {
      if (!d.IsScalar()) r.Fail(d, key + ".default", "must be a scalar (a launch argument is one value)");
      if (d.Scalar().find("$(") != std::string::npos)
        r.Fail(d, key + ".default", "a default may not hold a substitution");
      a.default_value = d.Scalar();
    }
    if (const YAML::Node d = body["description"]) a.description = r.String(d, key + ".description");
    if (auto g = given.find(a.name); g != given.end()) {
      a.value = g->second;
      a.from_command_line = true;
    } else if (a.default_value) {
      a.value = *a.default_value;
    } else {
      r.Fail(body, key, fmt::format("launch argument '{}' has no default and was not given (add {}:=VALUE){}", a.name,
                                    a.name, a.description.empty() ? "" : ": " + a.description));
    }
    args.push_back(std::move(a));
  }
  for (const auto& [name, value] : given) {
    // A structured binding cannot be captured in C++17 (clang refuses it; the fuzz preset).
    const std::string& given_name = name;
    if (std::none_of(args.begin(), args.end(), [&](const LaunchArgument& a) { return a.name == given_name; }))
      throw LaunchConfigError(fmt::format("{}: launch argument '{}' (given as {}:={}) is not declared ({})", r.file(),
                                          name, name, value, DeclaredNames(args)));
    if (value.find("$(") != std::string::npos)
      throw LaunchConfigError(fmt::format("{}: launch argument {}:={}: a value may not hold a substitution",
                                          r.file(), name, value));
  }
  return args;
}

// Replaces every `$(var NAME)` in the scalar values under `n` (not in keys, not in the
// `arg` entries themselves) and notes where each substituted value came from.
void Substitute(Reader& r, YAML::Node n, const std::string& key, const std::vector<LaunchArgument>& args) {
  if (n.IsMap()) {
    for (auto kv : n) {
      const std::string k = r.Key(kv.first, key);
      if (k.find("$(") != std::string::npos) r.Fail(kv.first, key + "." + k, "substitutions are allowed in values, not keys");
      Substitute(r, kv.second, key.empty() ? k : key + "." + k, args);
    }
    return;
  }
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node e = n[i];
      if (key == "launch" && e.IsMap() && e.size() == 1 && e.begin()->first.IsScalar() &&
          e.begin()->first.Scalar() == "arg")
        continue;
      Substitute(r, e, fmt::format("{}[{}]", key, i), args);
    }
    return;
  }
  if (!n.IsScalar() || n.Scalar().find("$(") == std::string::npos) return;
  std::vector<ls::Piece> pieces;
  try {
    pieces = ls::ScanSubstitutions(n.Scalar());
  } catch (const std::invalid_argument& e) {
    r.Fail(n, key, e.what());
  }
  std::string value;
  std::vector<std::string> notes;
  for (const auto& p : pieces) {
    if (!p.is_var) {
      value += p.text;
      continue;
    }
    const auto a = std::find_if(args.begin(), args.end(), [&](const LaunchArgument& x) { return x.name == p.text; });
    if (a == args.end())
      r.Fail(n, key, fmt::format("$(var {}): no launch argument '{}' is declared ({})", p.text, p.text, DeclaredNames(args)));
    value += a->value;
    notes.push_back(fmt::format("$(var {}) = {} {}", a->name, a->value,
                                a->from_command_line ? "from the command line" : "by " + a->Source()));
  }
  const bool whole = pieces.size() == 1;
  n = value;
  // The whole plain value: typed as if the text were written there. Part of a value: a string.
  if (!whole) n.SetTag("!");
  r.Note(n, fmt::format("{}", fmt::join(notes, "; ")));
}

// ---- DDS ---------------------------------------------------------------------------

// "host" or "host:port" to "a.b.c.d[:port]": the host as an IPv4 address, or a name
// resolved here (getaddrinfo, IPv4) so that a typo fails now rather than silently in
// Fast DDS, which takes only IPv4 addresses. Throws LaunchConfigError via r.Fail.
std::string CheckHostPort(const Reader& r, const YAML::Node& n, const std::string& key, bool port_required) {
  const std::string text = r.String(n, key);
  std::string host = text, port_text;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos) {
    host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
  }
  if (port_required && colon == std::string::npos)
    r.Fail(n, key, fmt::format("must be address:port, got '{}'", text));
  if (host.empty()) r.Fail(n, key, fmt::format("'{}' has no host before the ':'", text));
  if (host.find(':') != std::string::npos)
    r.Fail(n, key, fmt::format("'{}': only IPv4 addresses or host names are supported", text));
  if (colon != std::string::npos) {
    std::int64_t port = 0;
    if (ls::ParseInteger(port_text, &port) == ls::NumberStatus::kNotANumber || port_text[0] == '-' || port_text[0] == '+')
      r.Fail(n, key, fmt::format("port '{}' in '{}' is not a number", port_text, text));
    if (ls::ParseInteger(port_text, &port) == ls::NumberStatus::kOutOfRange || port < 1 || port > 65535)
      r.Fail(n, key, fmt::format("port {} in '{}' must be in [1, 65535]", port_text, text));
    port_text = std::to_string(port);
  }
  in_addr addr{};
  std::string ip = host;
  if (inet_pton(AF_INET, host.c_str(), &addr) != 1) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    addrinfo* res = nullptr;
    const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &res);
    if (rc != 0 || res == nullptr)
      r.Fail(n, key, fmt::format("cannot resolve host '{}' to an IPv4 address ({})", host, gai_strerror(rc)));
    char buf[INET_ADDRSTRLEN] = {0};
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr, buf, sizeof(buf));
    freeaddrinfo(res);
    ip = buf;
  }
  return port_text.empty() ? ip : ip + ":" + port_text;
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
      r.RequiredString(d, "server", k);
      out->dds.server = CheckHostPort(r, d["server"], k + ".server", true);
      if (d["server_id"]) out->dds.server_id = static_cast<int>(r.Int(d["server_id"], k + ".server_id", 0, 255));
    } else if (mode == "peers") {
      out->dds.discovery = DdsOptions::Discovery::kPeers;
      if (!d["peers"]) r.Fail(d, k + ".peers", "is required with mode peers");
      r.ExpectSeq(d["peers"], k + ".peers");
      for (std::size_t i = 0; i < d["peers"].size(); ++i)
        out->dds.peers.push_back(CheckHostPort(r, d["peers"][i], fmt::format("{}.peers[{}]", k, i), false));
    } else {
      r.Fail(d["mode"], k + ".mode", fmt::format("unknown mode '{}' (multicast, server, peers)", mode));
    }
    for (const char* only : {"server", "server_id", "peers"}) {
      const bool fits = (std::string(only) == "peers") == (mode == "peers") && mode != "multicast";
      if (d[only] && !fits) r.Fail(d[only], k + "." + only, fmt::format("is not used with mode {}", mode));
    }
  }
  if (auto err = out->dds.Validate(); !err.empty()) r.Fail(n, key, err);
}

// `security: {enclave: /vision_host, keystore: keys}`: the enclave is required (one per
// host), the keystore optional (else ROS_SECURITY_KEYSTORE); a relative keystore is the
// config file's folder's, so a config and its keys can move together.
void ParseSecurity(const Reader& r, const YAML::Node& n, const std::string& key, SecurityConfig* out) {
  r.ExpectMap(n, key);
  r.OnlyKeys(n, key, {"enclave", "keystore"});
  out->present = true;
  out->where = r.Position(n);
  const std::string enclave = r.RequiredString(n, "enclave", key);
  try {
    out->enclave = NormalizeEnclaveName(enclave);
  } catch (const SecurityError& e) {
    r.Fail(n["enclave"], key + ".enclave", e.what());
  }
  if (const auto k = n["keystore"]) {
    const std::string path = r.String(k, key + ".keystore");
    if (path.empty()) r.Fail(k, key + ".keystore", "must not be empty (leave it out to use ROS_SECURITY_KEYSTORE)");
    const std::filesystem::path p(path);
    out->keystore = p.is_absolute() ? path
                                    : (std::filesystem::absolute(r.file()).parent_path() / p).lexically_normal().string();
    std::error_code ec;
    if (!std::filesystem::is_directory(out->keystore, ec))
      r.Fail(k, key + ".keystore", fmt::format("'{}' is not a folder{} (make a keystore with "
                                               "scripts/make_security_keys.sh DIR)", path,
                                               p.is_absolute() ? "" : " (relative to the config's folder: " + out->keystore + ")"));
  }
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
  if (const auto v = n["deadline_s"])
    q.deadline_s = r.Double(v, key + ".deadline_s", 0.0, kMaxDdsSeconds, " s (DDS durations are 32-bit seconds)");
  if (const auto v = n["liveliness_lease_s"])
    q.liveliness_lease_s =
        r.Double(v, key + ".liveliness_lease_s", 0.0, kMaxDdsSeconds, " s (DDS durations are 32-bit seconds)");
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
  if (!ls::IsName(node.name))
    r.Fail(n["name"], key + ".name", fmt::format("'{}' is not a valid name (letters, digits, _)", node.name));
  if (const auto p = n["param"]) {
    r.ExpectSeq(p, key + ".param");
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::string k = fmt::format("{}.param[{}]", key, i);
      r.ExpectMap(p[i], k);
      r.OnlyKeys(p[i], k, {"name", "value"});
      const std::string pname = r.RequiredString(p[i], "name", k);
      const YAML::Node value = p[i]["value"];
      if (!value) r.Fail(p[i], k + ".value", "is required");
      if (node.parameters.Has(pname)) r.Fail(p[i], k + ".name", fmt::format("parameter '{}' is set twice", pname));
      node.parameters.Set(pname, ToParameter(r, value, k + ".value"), r.Where(value) + ": " + k + ".value",
                          r.HasNote(value) ? ParameterOrigin::kArgument : ParameterOrigin::kConfig);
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
      if (auto it = node.remap_where.find(from); it != node.remap_where.end())
        r.Fail(m[i]["from"], k + ".from", fmt::format("topic '{}' is remapped twice (first at {})", from, it->second));
      node.remappings[from] = to;
      node.remap_where[from] = r.Where(m[i]["from"]) + ": " + k + ".from";
    }
  }
  if (const auto q = n["qos"]) {
    r.ExpectSeq(q, key + ".qos");
    for (std::size_t i = 0; i < q.size(); ++i) {
      const std::string k = fmt::format("{}.qos[{}]", key, i);
      r.ExpectMap(q[i], k);
      r.OnlyKeys(q[i], k, {"topic", "reliability", "durability", "depth", "deadline_s", "liveliness_lease_s", "cross_process"});
      const std::string topic = r.RequiredString(q[i], "topic", k);
      if (auto it = node.qos_where.find(topic); it != node.qos_where.end())
        r.Fail(q[i]["topic"], k + ".topic", fmt::format("topic '{}' has two QoS overrides (first at {})", topic, it->second));
      node.qos_overrides[topic] = ParseQos(r, q[i], k);
      node.qos_where[topic] = r.Where(q[i]["topic"]) + ": " + k + ".topic";
    }
  }
  return node;
}

ContainerConfig ParseContainer(const Reader& r, const YAML::Node& n, const std::string& key) {
  r.ExpectMap(n, key);
  // ROS 2's container entries name the container executable and its namespace; here the
  // container is always the `footfall run` process and there are no namespaces, so these
  // keys would be read by nobody: refuse them rather than ignore them.
  for (const char* ros_only : {"pkg", "exec", "namespace"})
    if (n[ros_only])
      r.Fail(n[ros_only], key + "." + ros_only,
             std::string(ros_only) == "namespace"
                 ? "is not supported (Footfall has no namespaces: use absolute topic names and remap)"
                 : "is not supported (the container is the `footfall run` process itself; a component's library "
                   "is its composable_node[].pkg)");
  r.OnlyKeys(n, key, {"name", "executor", "composable_node"});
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

std::string LaunchArgument::Source() const {
  if (from_command_line) return "command line";
  // "file:line:col" -> "file:line"
  const auto last = where.rfind(':');
  return "default in " + (last == std::string::npos ? where : where.substr(0, last));
}

const ContainerConfig& LaunchConfig::Container(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& c : containers) {
    if (c.name == name) return c;
    names.push_back(c.name);
  }
  throw LaunchConfigError(fmt::format("{}: no container named '{}' (containers: {})", file, name,
                                      fmt::join(names, ", ")));
}

const LaunchArgument* LaunchConfig::Arg(const std::string& name) const {
  for (const auto& a : args)
    if (a.name == name) return &a;
  return nullptr;
}

std::string LaunchConfig::ArgsSummary() const {
  if (args.empty()) return "none declared";
  std::vector<std::string> parts;
  for (const auto& a : args) parts.push_back(fmt::format("{}:={} ({})", a.name, a.value, a.Source()));
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::map<std::string, std::string> ParseLaunchArguments(const std::vector<std::string>& words) {
  std::map<std::string, std::string> out;
  for (const auto& w : words) {
    const auto at = w.find(":=");
    if (at == std::string::npos)
      throw LaunchConfigError(fmt::format("launch argument '{}' must be NAME:=VALUE", w));
    const std::string name = w.substr(0, at);
    if (!ls::IsName(name))
      throw LaunchConfigError(fmt::format("launch argument '{}': '{}' is not a valid name (letters, digits, _)", w, name));
    if (!out.emplace(name, w.substr(at + 2)).second)
      throw LaunchConfigError(fmt::format("launch argument '{}' is given twice", name));
  }
  return out;
}

LaunchConfig ParseLaunchConfig(const std::string& yaml_text, const std::string& file,
                               const std::map<std::string, std::string>& given_args) {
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
  cfg.args = ReadArguments(r, launch, given_args);
  Substitute(r, launch, "launch", cfg.args);
  std::set<std::string> container_names, component_names;
  std::string dds_at, clock_at, security_at;
  for (std::size_t i = 0; i < launch.size(); ++i) {
    const auto& entry = launch[i];
    const std::string key = fmt::format("launch[{}]", i);
    r.ExpectMap(entry, key);
    if (entry.size() != 1) r.Fail(entry, key, "each entry holds one of: arg, dds, security, clock, node_container");
    const std::string kind = r.Key(entry.begin()->first, key);
    const YAML::Node body = entry.begin()->second;
    if (kind == "arg") {
      continue;  // read by ReadArguments
    } else if (kind == "dds") {
      if (!dds_at.empty()) r.Fail(entry, key + ".dds", fmt::format("a second dds entry (the first is at {})", dds_at));
      dds_at = r.Where(entry);
      ParseDds(r, body, key + ".dds", &cfg);
    } else if (kind == "security") {
      if (!security_at.empty())
        r.Fail(entry, key + ".security", fmt::format("a second security entry (the first is at {})", security_at));
      security_at = r.Where(entry);
      ParseSecurity(r, body, key + ".security", &cfg.security);
    } else if (kind == "clock") {
      if (!clock_at.empty()) r.Fail(entry, key + ".clock", fmt::format("a second clock entry (the first is at {})", clock_at));
      clock_at = r.Where(entry);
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
      r.Fail(entry.begin()->first, key + "." + kind, "unknown entry (arg, dds, security, clock, node_container)");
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

LaunchConfig LoadLaunchConfig(const std::string& path, const std::map<std::string, std::string>& args) {
  std::ifstream in(path);
  if (!in) throw LaunchConfigError(path + ": cannot open the launch config");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseLaunchConfig(ss.str(), path, args);
}

}  // namespace footfall::runtime
