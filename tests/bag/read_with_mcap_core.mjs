// Reads MCAP files with @mcap/core (Foxglove's reader, installed from npm by
// test_external_reader.cpp) and prints what it found as JSON: channels, schemas, message
// counts through the index and through a full stream read with every CRC checked; and the
// first message of each footfall/ channel decoded as Foxglove decodes it (its ros2idl
// schema parsed by @foxglove/ros2idl-parser, the CDR read by @foxglove/rosmsg2-serialization).
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseRos2idl } from "@foxglove/ros2idl-parser";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { loadDecompressHandlers } from "@mcap/support";
import { crc32 } from "@foxglove/crc";
import { readFileSync } from "node:fs";

const decompressHandlers = await loadDecompressHandlers();
const out = {};
for (const path of process.argv.slice(2)) {
  const bytes = readFileSync(path);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  // Indexed: footer, summary (its CRC checked), chunk indexes, message indexes.
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const counts = {};
  const decoded = {};
  let indexed = 0;
  let lastTime = -1n;
  let ordered = true;
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    counts[m.channelId] = (counts[m.channelId] ?? 0) + 1;
    const channel = reader.channelsById.get(m.channelId);
    const schema = reader.schemasById.get(channel.schemaId);
    if (schema && schema.name.startsWith("footfall/") && !(channel.topic in decoded)) {
      const definitions = parseRos2idl(new TextDecoder().decode(schema.data));
      decoded[channel.topic] = new MessageReader(definitions).readMessage(m.data);
    }
    if (m.logTime < lastTime) ordered = false;
    lastTime = m.logTime;
    ++indexed;
  }
  // Streamed: every record in file order, chunk CRCs checked.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true, includeChunks: true });
  stream.append(bytes);
  const recordTypes = {};
  let dataEndCrc = null;
  let record;
  while ((record = stream.nextRecord())) {
    recordTypes[record.type] = (recordTypes[record.type] ?? 0) + 1;
    if (record.type === "DataEnd") dataEndCrc = record.dataSectionCrc;
  }
  // The data section CRC: every byte before the Data End (13 bytes before the summary).
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const summaryStart = Number(view.getBigUint64(bytes.length - 8 - 29 + 9, true));
  out[path] = {
    profile: reader.header.profile,
    channels: [...reader.channelsById.values()].map((c) => ({
      id: c.id, topic: c.topic, messageEncoding: c.messageEncoding, schemaId: c.schemaId,
    })),
    schemas: [...reader.schemasById.values()].map((s) => ({
      id: s.id, name: s.name, encoding: s.encoding, data: new TextDecoder().decode(s.data),
    })),
    counts,
    decoded: JSON.parse(JSON.stringify(decoded, (k, v) => (typeof v === "bigint" ? Number(v) : v))),
    indexedMessages: indexed,
    orderedByLogTime: ordered,
    statisticsMessages: reader.statistics ? Number(reader.statistics.messageCount) : -1,
    chunkIndexes: reader.chunkIndexes.length,
    streamDone: stream.done(),
    recordTypes,
    dataEndCrc,
    dataCrc: crc32(bytes.subarray(0, summaryStart - 13)),
  };
}
console.log(JSON.stringify(out));
