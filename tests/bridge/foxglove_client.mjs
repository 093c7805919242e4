// A Foxglove WebSocket client nobody here wrote: @foxglove/ws-protocol's FoxgloveClient
// over the `ws` package (installed from npm by test_foxglove_client.cpp). Connects to the
// bridge, waits for each TOPIC among the advertised channels, subscribes, and prints as
// JSON the channels (with their schemas) and, per topic, the first message's bytes (hex)
// and that message decoded as Foxglove decodes it (ros2idl schema parsed by
// @foxglove/ros2idl-parser, the CDR read by @foxglove/rosmsg2-serialization; a channel
// with encoding json, as /footfall/scene, is parsed as JSON text). Exits 1
// after 60 s without a message on every topic.
import wsProtocol from "@foxglove/ws-protocol";  // CommonJS: no named exports under ESM
import { parseRos2idl } from "@foxglove/ros2idl-parser";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const [url, ...topics] = process.argv.slice(2);
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const channels = [];
let serverInfo = null;
const readers = new Map();  // subscription id -> [topic, reader]
const got = {};
const timer = setTimeout(() => {
  console.error(`no message on each of ${topics.join(", ")} within 60 s; got ${Object.keys(got).join(", ")}; ` +
                `channels: ${channels.map((c) => c.topic).join(", ")}`);
  process.exit(1);
}, 60000);

client.on("serverInfo", (info) => (serverInfo = info));
client.on("error", (e) => {
  console.error(`client error: ${e}`);
  process.exit(1);
});
client.on("advertise", (list) => {
  for (const c of list) {
    channels.push(c);
    if (!topics.includes(c.topic)) continue;
    const reader = c.encoding === "json" ? { readMessage: (b) => JSON.parse(new TextDecoder().decode(b)) }
                                         : new MessageReader(parseRos2idl(c.schema));
    readers.set(client.subscribe(c.id), [c.topic, reader]);
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const entry = readers.get(subscriptionId);
  if (!entry || got[entry[0]]) return;
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  const decoded = entry[1].readMessage(bytes);
  got[entry[0]] = {
    timestamp: timestamp.toString(),
    hex: Buffer.from(bytes).toString("hex"),
    decoded: JSON.parse(JSON.stringify(decoded, (k, v) => (typeof v === "bigint" ? v.toString() : v))),
  };
  if (Object.keys(got).length < topics.length) return;
  clearTimeout(timer);
  const out = {
    serverInfo,
    channels: channels.map((c) => ({ id: c.id, topic: c.topic, encoding: c.encoding, schemaName: c.schemaName,
                                     schemaEncoding: c.schemaEncoding, schemaLength: c.schema.length })),
    messages: got,
  };
  console.log(JSON.stringify(out));
  client.close();
  process.exit(0);
});
