// Fuzz target: the launch-config parser (footfall run CONFIG), on any text.
// Contract (launch_config.hpp): a config is accepted or refused with LaunchConfigError
// ("file:line:col: key: what"); anything else escaping, or a crash, is a bug.
// Host names in dds.discovery are resolved with getaddrinfo: scripts/run_fuzz.sh runs this
// target in a private network namespace, so a fuzzed name never leaves the machine.
#include <cstddef>
#include <cstdint>
#include <string>

#include "footfall/runtime/launch_config.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    footfall::runtime::ParseLaunchConfig(text, "fuzz.yaml", {{"seed", "1"}});
  } catch (const footfall::runtime::LaunchConfigError&) {
    // refused with a reason: the contract
  } catch (...) {
    footfall::fuzz::UnexpectedException("ParseLaunchConfig", text);
  }
  return 0;
}
