// Samples carried as the bytes on the wire: a Fast DDS type that keeps a serialized
// payload (its 4-byte encapsulation header included) as it arrived, and sends such bytes
// as they are. The recorder and the player use it with the runtime's DdsParticipant, for
// any type name, without generated code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "footfall/runtime/dds_participant.hpp"

namespace footfall::bag {

/// One serialized sample: encapsulation header, then the CDR body.
using RawSample = std::vector<std::uint8_t>;

/// A TypeFactory for `dds_type` whose samples are RawSample. Its size hint is the
/// generated type's when Footfall ships that type, else 64 KiB (payloads grow as needed).
runtime::TypeFactory RawTypeFactory(const std::string& dds_type);

}  // namespace footfall::bag
