// Fuzz target: the CDR decoder behind `footfall topic echo` and the bounds check every
// bounded topic runs on arrival (idl_schema.hpp). Both read whatever arrives from the
// network. The first byte picks one of the built-in IDL types, the rest is the payload
// (encapsulation header included). Contract: a result, or IdlError; nothing else.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "footfall/runtime/idl_schema.hpp"
#include "fuzz_check.hpp"

namespace {
const footfall::runtime::IdlSchema& Schema() {
  static const footfall::runtime::IdlSchema schema = footfall::runtime::IdlSchema::BuiltIn();
  return schema;
}
const std::vector<std::string>& Names() {
  static const std::vector<std::string> names = Schema().Names();
  return names;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string& type = Names()[data[0] % Names().size()];
  const std::uint8_t* payload = data + 1;
  const std::size_t n = size - 1;
  try {
    Schema().CheckBounds(type, payload, n);
  } catch (const footfall::runtime::IdlError&) {
  } catch (...) {
    footfall::fuzz::UnexpectedException("CheckBounds " + type, std::string(payload, payload + n));
  }
  try {
    Schema().DecodeToYaml(type, payload, n, 32);
  } catch (const footfall::runtime::IdlError&) {
  } catch (...) {
    footfall::fuzz::UnexpectedException("DecodeToYaml " + type, std::string(payload, payload + n));
  }
  return 0;
}
