// Fuzz target: the scenario parser (footfall scenario FILE), on any text.
// Contract (scenario.hpp): accepted, or refused with ScenarioError ("FILE:LINE:COLUMN: key
// 'K': reason"); anything else escaping, or a crash, is a bug. An accepted scenario must
// also survive its own round trip through ScenarioToYaml.
#include <cstddef>
#include <cstdint>
#include <string>

#include "footfall/sim/scenario.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  footfall::sim::Scenario s;
  try {
    s = footfall::sim::ParseScenario(text, "fuzz.yaml");
  } catch (const footfall::sim::ScenarioError&) {
    return 0;  // refused with a reason: the contract
  } catch (...) {
    footfall::fuzz::UnexpectedException("ParseScenario", text);
  }
  // What was accepted is written back and must parse again (the report and --dump-params
  // depend on it).
  const std::string again = footfall::sim::ScenarioToYaml(s);
  try {
    footfall::sim::ParseScenario(again, "round_trip.yaml");
  } catch (...) {
    footfall::fuzz::UnexpectedException("ParseScenario(ScenarioToYaml(accepted))", again);
  }
  return 0;
}
