// What a subscriber can learn of a sample besides its content: which writer sent it and
// when it was sent and received. One form for both transports, so a component can bind a
// reply to the writer of a request whether that writer is in this process or another.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace footfall::runtime {

/// A DDS GUID: 12 bytes of participant prefix, 4 bytes of entity id.
using Guid = std::array<std::uint8_t, 16>;

struct MessageInfo {
  /// The writer. From DDS: SampleInfo's writer GUID. In the process: the local Publisher's
  /// GUID, of the same form: this process's participant GUID prefix (a random prefix
  /// when DDS is off) and an entity id unique in the process whose kind byte is
  /// vendor-specific (0x43), so it never equals a DataWriter's GUID.
  Guid publisher_guid{};
  bool from_dds = false;  ///< true: the sample came from another participant over DDS
  /// The sender's CLOCK_REALTIME (ns) when it published (DDS: SampleInfo's
  /// source_timestamp). In the process it is only read when some subscription of the
  /// topic takes MessageInfo (or the topic is latched); otherwise 0.
  std::int64_t source_timestamp_ns = 0;
  /// This process's CLOCK_REALTIME (ns) when the sample arrived in the process (in the
  /// process: the same reading as source_timestamp_ns); 0 where source is 0.
  std::int64_t reception_timestamp_ns = 0;
};

/// "01.0f.a2.33.00.00.00.00.01.00.00.00|00.00.01.03": prefix, then entity id, in hex.
std::string GuidToString(const Guid& guid);

}  // namespace footfall::runtime
