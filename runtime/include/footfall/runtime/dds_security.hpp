// DDS Security (OMG DDS Security 1.1) with Fast DDS's built-in plugins: PKI-DH
// authentication, Access-Permissions (signed governance and permissions documents) and
// AES-GCM-GMAC encryption, set as participant properties.
//
// ROS 2's conventions, so a ROS 2 user's keystore and habits carry over:
//   - the SROS2 keystore layout: KEYSTORE/enclaves/<enclave>/{cert.pem, key.pem,
//     identity_ca.cert.pem, permissions_ca.cert.pem, governance.p7s, permissions.p7s}
//     (`scripts/make_security_keys.sh DIR` makes one for the two hosts);
//   - ROS_SECURITY_ENABLE=true turns security on, ROS_SECURITY_KEYSTORE names the keystore,
//     ROS_SECURITY_STRATEGY is Enforce (missing files are an error) or Permissive (missing
//     files: run without security, with a warning), ROS_SECURITY_ENCLAVE_OVERRIDE names the
//     enclave whatever the config says.
// Footfall's additions: a launch config's `security:` entry names the enclave and may
// name the keystore; such a config is secured without ROS_SECURITY_ENABLE, and Enforce is
// its default strategy (the file asked for security: a typo in a path must not run the
// host unprotected). ROS_SECURITY_ENABLE=false still turns it off, with a warning.
//
// The in-process path is untouched: samples between components of one process are handed
// over by pointer, never serialised, so never encrypted (only the DDS copies are).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace footfall::runtime {

class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class SecurityStrategy { kEnforce, kPermissive };

/// The files of an enclave, in the order Fast DDS's plugins take them.
inline constexpr const char* kEnclaveFiles[] = {"identity_ca.cert.pem", "cert.pem",        "key.pem",
                                                "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};

/// What a participant is secured with. Disabled by default.
struct DdsSecurity {
  bool enabled = false;
  std::string enclave;      ///< "/vision_host"
  std::string enclave_dir;  ///< KEYSTORE/enclaves/vision_host (absolute)

  /// "" when usable (disabled, or every file of the enclave is a readable file), otherwise
  /// which files are missing and where they were looked for.
  std::string Validate() const;
  /// The participant properties (name, value) that turn the built-in plugins on; empty
  /// when disabled.
  std::vector<std::pair<std::string, std::string>> ParticipantProperties() const;
  /// "enclave /vision_host (KEYSTORE/enclaves/vision_host)" or "off".
  std::string Describe() const;
};

/// A launch config's `security:` entry.
struct SecurityConfig {
  bool present = false;
  std::string enclave;   ///< as written and checked ("/vision_host"); "" = not given
  std::string keystore;  ///< absolute (relative paths are the config file's folder's); "" = not given
  std::string where;     ///< "file:line:col" of the entry
};

/// The ROS_SECURITY_* variables; unset ones are nullopt.
struct SecurityEnvironment {
  std::optional<std::string> enable;            ///< ROS_SECURITY_ENABLE
  std::optional<std::string> keystore;          ///< ROS_SECURITY_KEYSTORE
  std::optional<std::string> strategy;          ///< ROS_SECURITY_STRATEGY
  std::optional<std::string> enclave_override;  ///< ROS_SECURITY_ENCLAVE_OVERRIDE
  static SecurityEnvironment FromProcess();
};

/// "/a/b" for "a/b" or "/a/b"; throws SecurityError naming the rule when `name` is not one
/// or more '/'-separated segments of letters, digits and '_'.
std::string NormalizeEnclaveName(const std::string& name);

/// Decides how a participant is secured:
///   on      when `config.present` or ROS_SECURITY_ENABLE is "true" (and it is not "false");
///   enclave ROS_SECURITY_ENCLAVE_OVERRIDE, else the config's, else "/" + `default_enclave`
///           (the one container a process runs: one enclave per host), else an error;
///   keystore the config's, else ROS_SECURITY_KEYSTORE, else an error;
///   strategy ROS_SECURITY_STRATEGY, else Enforce with a config entry, Permissive without.
/// Missing enclave files throw under Enforce; under Permissive the result is disabled and
/// `*warning` says why. `*warning` also says when ROS_SECURITY_ENABLE=false overrode a
/// config. Throws SecurityError for an unknown ROS_SECURITY_ENABLE or _STRATEGY value.
DdsSecurity ResolveSecurity(const SecurityConfig& config, const std::string& default_enclave,
                            const SecurityEnvironment& env, std::string* warning);

}  // namespace footfall::runtime
