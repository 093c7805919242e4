#include "footfall/runtime/dds_security.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace footfall::runtime {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> Env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr) return std::nullopt;
  return std::string(v);
}

bool IsSegmentChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

SecurityEnvironment SecurityEnvironment::FromProcess() {
  return {Env("ROS_SECURITY_ENABLE"), Env("ROS_SECURITY_KEYSTORE"), Env("ROS_SECURITY_STRATEGY"),
          Env("ROS_SECURITY_ENCLAVE_OVERRIDE")};
}

std::string NormalizeEnclaveName(const std::string& name) {
  const std::string n = !name.empty() && name[0] == '/' ? name : "/" + name;
  // Segments between slashes: non-empty, letters, digits, '_' (ROS 2's enclave names are
  // fully qualified names; this also keeps '..' from leaving the keystore).
  bool segment_empty = true;
  for (std::size_t i = 1; i <= n.size(); ++i) {
    if (i == n.size() || n[i] == '/') {
      if (segment_empty)
        throw SecurityError(fmt::format("enclave name '{}' must be one or more '/'-separated names of letters, "
                                        "digits and _ (e.g. /vision_host)", name));
      segment_empty = true;
    } else if (!IsSegmentChar(n[i])) {
      throw SecurityError(fmt::format("enclave name '{}': '{}' is not allowed (letters, digits, _ and '/')", name,
                                      n[i]));
    } else {
      segment_empty = false;
    }
  }
  return n;
}

std::string DdsSecurity::Validate() const {
  if (!enabled) return "";
  std::vector<std::string> missing;
  for (const char* f : kEnclaveFiles) {
    const fs::path p = fs::path(enclave_dir) / f;
    std::error_code ec;
    // A file, or a link to one (SROS2 links the CA certificates and the governance).
    if (!fs::is_regular_file(p, ec) || !std::ifstream(p).good()) missing.push_back(f);
  }
  if (missing.empty()) return "";
  std::error_code ec;
  if (!fs::is_directory(enclave_dir, ec))
    return fmt::format("enclave {}: no folder {} (make a keystore with scripts/make_security_keys.sh DIR)", enclave,
                       enclave_dir);
  return fmt::format("enclave {}: {} missing or unreadable in {}", enclave, fmt::join(missing, ", "), enclave_dir);
}

std::vector<std::pair<std::string, std::string>> DdsSecurity::ParticipantProperties() const {
  if (!enabled) return {};
  const std::string uri = "file://" + enclave_dir + "/";
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri + "identity_ca.cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri + "cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri + "key.pem"},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri + "permissions_ca.cert.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri + "governance.p7s"},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri + "permissions.p7s"},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

std::string DdsSecurity::Describe() const {
  if (!enabled) return "off";
  return fmt::format("enclave {} ({})", enclave, enclave_dir);
}

DdsSecurity ResolveSecurity(const SecurityConfig& config, const std::string& default_enclave,
                            const SecurityEnvironment& env, std::string* warning) {
  if (warning) warning->clear();
  bool on = config.present;
  if (env.enable) {
    if (*env.enable == "true") {
      on = true;
    } else if (*env.enable == "false") {
      if (config.present && warning)
        *warning = fmt::format("ROS_SECURITY_ENABLE=false: running WITHOUT DDS Security although {} asks for it",
                               config.where);
      on = false;
    } else {
      throw SecurityError(fmt::format("ROS_SECURITY_ENABLE='{}' must be true or false", *env.enable));
    }
  }
  SecurityStrategy strategy = config.present ? SecurityStrategy::kEnforce : SecurityStrategy::kPermissive;
  if (env.strategy) {
    if (*env.strategy == "Enforce") strategy = SecurityStrategy::kEnforce;
    else if (*env.strategy == "Permissive") strategy = SecurityStrategy::kPermissive;
    else throw SecurityError(fmt::format("ROS_SECURITY_STRATEGY='{}' must be Enforce or Permissive", *env.strategy));
  }
  if (!on) return {};
  const std::string asked_by = config.present ? config.where : "ROS_SECURITY_ENABLE=true";

  std::string enclave;
  if (env.enclave_override && !env.enclave_override->empty()) {
    enclave = NormalizeEnclaveName(*env.enclave_override);
  } else if (!config.enclave.empty()) {
    enclave = NormalizeEnclaveName(config.enclave);
  } else if (!default_enclave.empty()) {
    enclave = NormalizeEnclaveName(default_enclave);
  } else {
    throw SecurityError(fmt::format("DDS Security ({}): no enclave: name it in the config's security entry "
                                    "(security: {{enclave: /vision_host}}), run one container (--container NAME "
                                    "uses enclave /NAME) or set ROS_SECURITY_ENCLAVE_OVERRIDE",
                                    asked_by));
  }
  std::string keystore = config.keystore;
  if (keystore.empty() && env.keystore) keystore = *env.keystore;
  if (keystore.empty())
    throw SecurityError(fmt::format("DDS Security ({}, enclave {}): no keystore: set ROS_SECURITY_KEYSTORE or the "
                                    "config's security.keystore (make one with scripts/make_security_keys.sh DIR)",
                                    asked_by, enclave));
  std::error_code ec;
  const fs::path abs = fs::absolute(keystore, ec);
  DdsSecurity s;
  s.enabled = true;
  s.enclave = enclave;
  s.enclave_dir = ((ec ? fs::path(keystore) : abs) / "enclaves" / enclave.substr(1)).lexically_normal().string();
  if (const std::string err = s.Validate(); !err.empty()) {
    if (strategy == SecurityStrategy::kEnforce)
      throw SecurityError(fmt::format("DDS Security ({}, strategy Enforce): {}", asked_by, err));
    if (warning)
      *warning = fmt::format("DDS Security ({}, strategy Permissive): {}; running WITHOUT security", asked_by, err);
    return {};
  }
  return s;
}

}  // namespace footfall::runtime
