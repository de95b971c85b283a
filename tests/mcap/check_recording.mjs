// Reads a tava MCAP recording with the MCAP project's own TypeScript reader (@mcap/core, with
// @mcap/support's zstd), as Foxglove and Lichtblick do, and checks it:
//   - the file streams record by record with every CRC checked, and the log times in it never
//     go back;
//   - the indexed reader opens it from its summary; the statistics' counts (in all and per
//     channel) match the messages read; the chunk indexes seek: reading from any time gives
//     exactly the messages at or after it;
//   - every message is JSON, and every message on a Foxglove schema has each field that the
//     schema requires;
//   - each Foxglove schema in the file is Foxglove's own (npm @foxglove/schemas), field for
//     field, with the same types and required fields;
//   - the scenario is attached.
// Usage: node check_recording.mjs FILE.mcap [--expect-topic TOPIC]...
// Prints a JSON summary; exits 1 with the first problem found.
import { readFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import foxglove from "@foxglove/schemas/jsonschema.js";

function fail(message) {
  console.error(`check_recording: ${message}`);
  process.exit(1);
}

// A readable over bytes in memory, as @mcap/core's indexed reader asks for.
function readableOf(bytes) {
  return {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
}

// A schema without its prose, with required lists in a fixed order, for comparison.
function shapeOf(schema) {
  if (Array.isArray(schema)) return schema.map(shapeOf);
  if (schema === null || typeof schema !== "object") return schema;
  const out = {};
  for (const key of Object.keys(schema).sort()) {
    if (key === "description" || key === "$comment") continue;
    out[key] = key === "required" ? [...schema[key]].sort() : shapeOf(schema[key]);
  }
  return out;
}

// The first required field `message` lacks, by path; null when none.
function missingField(schema, message, path) {
  if (schema.type !== "object" || !schema.properties) return null;
  if (message === null || typeof message !== "object") return path;
  for (const name of schema.required ?? []) {
    if (!(name in message)) return `${path}.${name}`;
  }
  for (const [name, field] of Object.entries(schema.properties)) {
    if (name in message) {
      const missing = missingField(field, message[name], `${path}.${name}`);
      if (missing) return missing;
    }
  }
  return null;
}

const args = process.argv.slice(2);
const file = args[0];
if (!file) fail("usage: check_recording.mjs FILE.mcap [--expect-topic TOPIC]...");
const expectedTopics = [];
for (let i = 1; i < args.length; i += 2) {
  if (args[i] !== "--expect-topic" || i + 1 >= args.length) fail(`bad argument ${args[i]}`);
  expectedTopics.push(args[i + 1]);
}

const bytes = new Uint8Array(await readFile(file));
const decompressHandlers = await loadDecompressHandlers();

// 1. Streamed in file order, every CRC checked.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
let streamed = 0;
let lastTime = -1n;
const schemas = new Map();
const channels = new Map();
for (let record; (record = stream.nextRecord()); ) {
  if (record.type === "Schema") schemas.set(record.id, record);
  if (record.type === "Channel") channels.set(record.id, record);
  if (record.type === "Message") {
    if (record.logTime < lastTime) fail(`log time goes back at message ${streamed}`);
    lastTime = record.logTime;
    ++streamed;
  }
}
if (!stream.done()) fail("the stream did not reach the footer");

// 2. Indexed: the summary, its statistics, and seeking.
const reader = await McapIndexedReader.Initialize({ readable: readableOf(bytes), decompressHandlers });
const statistics = reader.statistics;
if (!statistics) fail("no statistics in the summary");
const messages = [];
for await (const message of reader.readMessages({ validateCrcs: true })) messages.push(message);
if (BigInt(messages.length) !== statistics.messageCount) {
  fail(`read ${messages.length} messages, the statistics say ${statistics.messageCount}`);
}
if (messages.length !== streamed) fail(`indexed ${messages.length} messages, streamed ${streamed}`);
const perChannel = new Map();
for (const message of messages) {
  perChannel.set(message.channelId, (perChannel.get(message.channelId) ?? 0n) + 1n);
}
for (const [channel, count] of statistics.channelMessageCounts) {
  if ((perChannel.get(channel) ?? 0n) !== count) {
    fail(`channel ${channel}: read ${perChannel.get(channel) ?? 0n}, the statistics say ${count}`);
  }
}
if (reader.chunkIndexes.length === 0 && messages.length > 0) fail("messages but no chunk index");
for (const fraction of [0.1, 0.5, 0.9]) {
  if (messages.length === 0) break;
  const at = messages[Math.floor(fraction * (messages.length - 1))].logTime;
  let seeked = 0;
  for await (const _ of reader.readMessages({ startTime: at })) ++seeked;
  const expected = messages.filter((m) => m.logTime >= at).length;
  if (seeked !== expected) fail(`from ${at} ns: seeked ${seeked} messages, expected ${expected}`);
}

// 3. Each message against its channel's schema.
const textDecoder = new TextDecoder();
for (const message of messages) {
  const channel = reader.channelsById.get(message.channelId);
  if (channel.messageEncoding !== "json") fail(`${channel.topic}: encoding ${channel.messageEncoding}`);
  let decoded;
  try {
    decoded = JSON.parse(textDecoder.decode(message.data));
  } catch (error) {
    fail(`${channel.topic}: a message is not JSON (${error.message})`);
  }
  const schema = JSON.parse(textDecoder.decode(reader.schemasById.get(channel.schemaId).data));
  const missing = missingField(schema, decoded, channel.topic);
  if (missing) fail(`${channel.topic}: a message lacks ${missing}`);
}

// 4. Foxglove's schemas, field for field.
const compared = [];
for (const schema of reader.schemasById.values()) {
  if (!schema.name.startsWith("foxglove.")) continue;
  const theirs = foxglove[schema.name.slice("foxglove.".length)];
  if (!theirs) fail(`${schema.name}: not a Foxglove schema`);
  const ours = JSON.parse(textDecoder.decode(schema.data));
  if (JSON.stringify(shapeOf(ours)) !== JSON.stringify(shapeOf(theirs))) {
    fail(`${schema.name} differs from @foxglove/schemas:\n ours   ${JSON.stringify(shapeOf(ours))}\n theirs ${JSON.stringify(shapeOf(theirs))}`);
  }
  compared.push(schema.name);
}

// 5. The topics asked for, and the attachment.
const topics = [...reader.channelsById.values()].map((c) => c.topic);
const counts = {};
for (const [channel, count] of perChannel) counts[reader.channelsById.get(channel).topic] = Number(count);
for (const topic of expectedTopics) {
  if (!counts[topic]) fail(`no messages on ${topic}`);
}
const attachments = [];
for await (const attachment of reader.readAttachments({ validateCrcs: true })) {
  attachments.push(attachment.name);
}
if (!attachments.some((name) => name.endsWith(".yaml"))) fail("no scenario attached");

console.log(JSON.stringify({
  messages: messages.length,
  chunks: reader.chunkIndexes.length,
  topics,
  per_topic: counts,
  foxglove_schemas_checked: compared,
  attachments,
}));
