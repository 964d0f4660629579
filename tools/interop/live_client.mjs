// Clients of the robot's live server, for the Java tests in modules/live (FoxgloveClientInteropTest):
// the official Foxglove WebSocket client (@foxglove/ws-protocol's FoxgloveClient, over the `ws`
// package), JSON messages validated against the official @foxglove/schemas JSON Schemas with ajv.
// Usage: node live_client.mjs SCENARIO URL [ARGS...]; prints one JSON report on stdout.
//   session URL TOKEN        subscribe to everything, validate, call services, set parameters
//   fanout URL N             N-1 reading clients and one that never reads; waits for "DONE T" on stdin
//   badinput URL MAXBYTES    garbage and abuse on one connection, then checks it still answers
import wsProtocol from "@foxglove/ws-protocol";
import * as schemas from "@foxglove/schemas/jsonschema.js";
import AjvModule from "ajv";
import WebSocket from "ws";
import net from "node:net";
import readline from "node:readline";

const { FoxgloveClient } = wsProtocol;
const Ajv = AjvModule.default ?? AjvModule;
const [scenario, url, ...args] = process.argv.slice(2);
const decoder = new TextDecoder();
const deadline = (ms, what) =>
  new Promise((_, reject) => setTimeout(() => reject(new Error(`timed out after ${ms} ms: ${what}`)), ms).unref());
const until = (pred, ms, what) =>
  Promise.race([
    new Promise((resolve) => {
      const tick = () => (pred() ? resolve() : setTimeout(tick, 5));
      tick();
    }),
    deadline(ms, what),
  ]);

function connect() {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const state = { ws, client, serverInfo: null, channels: new Map(), services: [], statuses: [], params: [],
    responses: [], failures: [], messages: [], closed: null };
  client.on("serverInfo", (i) => (state.serverInfo = i));
  client.on("advertise", (cs) => cs.forEach((c) => state.channels.set(c.id, c)));
  client.on("advertiseServices", (ss) => state.services.push(...ss));
  client.on("status", (s) => state.statuses.push(s));
  client.on("parameterValues", (p) => state.params.push(p));
  client.on("serviceCallResponse", (r) => state.responses.push(r));
  client.on("serviceCallFailure", (f) => state.failures.push(f));
  client.on("message", (m) => state.messages.push(m));
  client.on("close", (e) => (state.closed = { code: e.code, reason: String(e.reason ?? "") }));
  client.on("error", () => {});
  return state;
}

const topicOf = (s, channelId) => s.channels.get(channelId)?.topic;

async function callService(s, name, request) {
  const service = s.services.find((x) => x.name === name);
  const callId = Math.floor(Math.random() * 1e9);
  const before = s.responses.length + s.failures.length;
  s.client.sendServiceCallRequest({ serviceId: service.id, callId, encoding: "json",
    data: new TextEncoder().encode(JSON.stringify(request)) });
  await until(() => s.responses.some((r) => r.callId === callId) || s.failures.some((f) => f.callId === callId),
    10000, `service ${name}`);
  const r = s.responses.find((x) => x.callId === callId);
  return r ? { ok: true, body: JSON.parse(decoder.decode(r.data)) }
    : { ok: false, message: s.failures.find((f) => f.callId === callId).message };
}

async function session() {
  const token = args[0];
  const s = connect();
  await until(() => s.serverInfo && s.services.length > 0 && [...s.channels.values()].some((c) => c.topic === "laser/scan"),
    15000, "serverInfo, services and the laser/scan channel");
  const subs = new Map();
  for (const c of s.channels.values()) subs.set(s.client.subscribe(c.id), c);
  const scans = () => s.messages.filter((m) => subs.get(m.subscriptionId)?.topic === "laser/scan");
  await until(() => scans().length >= 15 && s.channels.size >= 5, 20000, "15 scans");

  // every JSON message of a Foxglove schema, validated against the official JSON Schema
  const ajv = new Ajv({ strict: false, allErrors: true });
  const validated = {};
  const schemaErrors = [];
  for (const m of s.messages) {
    const c = subs.get(m.subscriptionId);
    if (!c || c.encoding !== "json" || !c.schemaName.startsWith("foxglove.")) continue;
    const schema = schemas[c.schemaName.slice("foxglove.".length)];
    if (!schema) { schemaErrors.push(`no official schema for ${c.schemaName}`); continue; }
    const validate = ajv.getSchema(c.schemaName) ?? (ajv.addSchema(schema, c.schemaName), ajv.getSchema(c.schemaName));
    const value = JSON.parse(decoder.decode(m.data));
    if (validate(value)) validated[c.schemaName] = (validated[c.schemaName] ?? 0) + 1;
    else schemaErrors.push(`${c.topic} ${c.schemaName}: ${ajv.errorsText(validate.errors)}`);
  }
  const scanTimes = scans().map((m) => m.timestamp.toString());
  const scanChannel = [...s.channels.values()].find((c) => c.topic === "laser/scan");

  const modules = await callService(s, "modules", {});
  const disableWithoutToken = await callService(s, "set_adviser_enabled", { adviser: "BusyAdviser", enabled: false });
  const wrongToken = await callService(s, "set_adviser_enabled", { adviser: "BusyAdviser", enabled: false, token: "nope" });
  const disabled = await callService(s, "set_adviser_enabled", { adviser: "BusyAdviser", enabled: false, token });
  const modulesAfter = await callService(s, "modules", {});
  const enabled = await callService(s, "set_adviser_enabled", { adviser: "BusyAdviser", enabled: true, token });

  // parameters: read all; setting before authenticating is refused; then set and see the effect
  s.client.getParameters([], "all");
  await until(() => s.params.some((p) => p.id === "all"), 10000, "getParameters");
  const all = s.params.find((p) => p.id === "all").parameters;
  s.client.subscribeParameterUpdates(["SyntheticLaser.range_m"]);
  s.client.setParameters([{ name: "SyntheticLaser.range_m", value: 2.5 }], "unauthenticated");
  await until(() => s.params.some((p) => p.id === "unauthenticated"), 10000, "setParameters reply");
  const refusedUnauthenticated = s.statuses.map((x) => x.message).filter((m) => m.includes("needs the injection token"));
  const auth = await callService(s, "authenticate", { token });
  const updatesBefore = s.params.filter((p) => p.id === undefined).length;
  s.client.setParameters([{ name: "SyntheticLaser.range_m", value: 2.5, type: "float64" }], "set");
  await until(() => s.params.some((p) => p.id === "set"), 10000, "setParameters reply");
  const setReply = s.params.find((p) => p.id === "set").parameters;
  const sub = [...subs.entries()].find(([, c]) => c.topic === "laser/scan")[0];
  const seenBefore = s.messages.length;
  const isProtobuf = scanChannel.encoding === "protobuf";
  await until(() => s.messages.slice(seenBefore).some((m) => m.subscriptionId === sub && (isProtobuf
    || JSON.parse(decoder.decode(m.data)).ranges.every((r) => Math.abs(r - 2.5) < 1e-9))), 10000, "a scan at 2.5 m");
  await until(() => s.params.filter((p) => p.id === undefined).length > updatesBefore, 10000, "parameter update");
  s.client.setParameters([{ name: "SyntheticLaser.range_m", value: 1000 }], "invalid");
  await until(() => s.params.some((p) => p.id === "invalid"), 10000, "setParameters reply");
  const invalidReply = s.params.find((p) => p.id === "invalid").parameters;
  const refusedInvalid = s.statuses.map((x) => x.message).filter((m) => m.includes("out of range"));
  s.client.close();
  return {
    serverInfo: s.serverInfo, topics: [...s.channels.values()].map((c) => ({ topic: c.topic, encoding: c.encoding,
      schemaName: c.schemaName, schemaEncoding: c.schemaEncoding, schemaLength: c.schema.length })),
    services: s.services.map((x) => x.name), scanTimes, validated, schemaErrors, modules, disableWithoutToken,
    wrongToken, disabled, modulesAfter, enabled, parameterCount: all.length,
    rangeParameter: all.find((p) => p.name === "SyntheticLaser.range_m"), refusedUnauthenticated, auth, setReply,
    invalidReply, refusedInvalid, updates: s.params.filter((p) => p.id === undefined).map((p) => p.parameters),
  };
}

async function fanout() {
  const n = Number(args[0]);
  const readers = [];
  for (let i = 0; i < n - 1; i++) readers.push(connect());
  await until(() => readers.every((r) => r.serverInfo && [...r.channels.values()].some((c) => c.topic === "laser/scan")),
    20000, "every reader connected");
  const scanSub = readers.map((r) => r.client.subscribe([...r.channels.values()].find((c) => c.topic === "laser/scan").id));
  // the stalled viewer: a plain WebSocket that subscribes to everything and then never reads again
  const stalled = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const stalledChannels = [];
  stalled.on("message", (data, isBinary) => {
    if (isBinary) return;
    const m = JSON.parse(data.toString());
    if (m.op === "advertise") stalledChannels.push(...m.channels);
  });
  await until(() => stalledChannels.some((c) => c.topic === "bulk/raw"), 20000, "bulk/raw advertised to the stalled viewer");
  stalled.send(JSON.stringify({ op: "subscribe", subscriptions: stalledChannels.map((c, i) => ({ id: i, channelId: c.id })) }));
  await new Promise((r) => setTimeout(r, 50));
  stalled._socket.pause();
  for (const r of readers) r.messages.length = 0;
  console.error("fanout: ready");
  process.stdout.write("READY\n");
  const rl = readline.createInterface({ input: process.stdin });
  const line = await new Promise((resolve) => rl.once("line", resolve));
  const t = BigInt(line.split(" ")[1]);
  const latest = (r, i) => r.messages.filter((m) => m.subscriptionId === scanSub[i]).reduce((a, m) => (m.timestamp > a ? m.timestamp : a), 0n);
  await until(() => readers.every((r, i) => latest(r, i) >= t), 30000, "every reader got the scan of time T");
  const report = { readers: readers.map((r, i) => ({ scans: r.messages.filter((m) => m.subscriptionId === scanSub[i]).length,
    latest: latest(r, i).toString(), closed: r.closed })), stalledOpen: stalled.readyState === WebSocket.OPEN };
  for (const r of readers) r.client.close();
  stalled.terminate();
  rl.close();
  return report;
}

function raw() {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const st = { ws, texts: [], closed: null, opened: false };
  ws.on("open", () => (st.opened = true));
  ws.on("message", (data, isBinary) => { if (!isBinary) st.texts.push(JSON.parse(data.toString())); });
  ws.on("close", (code, reason) => (st.closed = { code, reason: reason.toString() }));
  ws.on("error", () => {});
  return st;
}

async function badinput() {
  const max = Number(args[0]);
  const st = raw();
  await until(() => st.texts.some((m) => m.op === "advertise") && st.texts.some((m) => m.op === "advertiseServices"),
    15000, "advertisements");
  const channel = st.texts.filter((m) => m.op === "advertise").flatMap((m) => m.channels)[0];
  const sent = [];
  const send = (what, data, expect) => { sent.push({ what, expect }); st.ws.send(data); };
  send("garbage text", "}{ not json", "not a JSON message");
  send("a JSON array", "[1, 2]", "must be an object");
  send("op not a string", JSON.stringify({ op: 5 }), "must be an object");
  send("unknown op", JSON.stringify({ op: "selfDestruct" }), "unknown op 'selfDestruct'");
  send("unknown channel", JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 99999 }] }), "there is no channel 99999");
  send("negative id", JSON.stringify({ op: "subscribe", subscriptions: [{ id: -1, channelId: channel.id }] }), "integers in [0, 4294967295]");
  send("subscriptions not a list", JSON.stringify({ op: "subscribe", subscriptions: "all" }), "expected \"subscriptions\"");
  send("client publish", JSON.stringify({ op: "advertise", channels: [] }), "does not take data from clients");
  send("unknown binary op", Buffer.from([0x7f, 1, 2, 3]), "unknown binary op 0x7f");
  send("short service call", Buffer.from([0x02, 1, 0]), "needs service id, call id and encoding length");
  send("oversized", "x".repeat(max + 1), `exceeds this server's limit of ${max} bytes`);
  send("bad setParameters", JSON.stringify({ op: "setParameters", parameters: 3 }), "expected \"parameters\"");
  send("unsubscribe unknown", JSON.stringify({ op: "unsubscribe", subscriptionIds: [424242] }), "no subscription 424242");
  for (let i = 0; i < 2000; i++) {
    st.ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 7, channelId: channel.id }] }));
    st.ws.send(JSON.stringify({ op: "unsubscribe", subscriptionIds: [7] }));
  }
  send("duplicate subscription", JSON.stringify({ op: "subscribe", subscriptions: [{ id: 8, channelId: channel.id }, { id: 8, channelId: channel.id }] }), "subscription id 8 is in use");
  st.ws.send(JSON.stringify({ op: "getParameters", parameterNames: ["control.rate_hz"], id: "still-there" }));
  await until(() => st.texts.some((m) => m.op === "parameterValues" && m.id === "still-there"), 20000, "an answer after the abuse");
  const statuses = st.texts.filter((m) => m.op === "status").map((m) => ({ level: m.level, message: m.message }));
  const answered = sent.map((x) => ({ ...x, status: statuses.find((s) => s.message.includes(x.expect)) ?? null }));
  const stillOpen = st.closed === null;
  st.ws.close();

  // a frame far over the limit closes that connection (WebSocket 1009), and only that one
  const big = raw();
  await until(() => big.opened, 10000, "second connection");
  big.ws.send("y".repeat(max * 16 + 1));
  await until(() => big.closed, 10000, "close after a huge frame");
  // no foxglove subprotocol: closed with 1002
  const plain = new WebSocket(url);
  const plainClosed = await new Promise((resolve) => {
    plain.on("close", (code) => resolve(code));
    plain.on("error", () => {});
  });
  // not WebSocket at all
  const tcp = await new Promise((resolve) => {
    const u = new URL(url);
    const sock = net.connect(Number(u.port), u.hostname, () => sock.write("\x00\x01garbage\r\n\r\n"));
    let reply = "";
    sock.on("data", (d) => (reply += d.toString("latin1")));
    sock.on("close", () => resolve(reply.split("\r\n")[0]));
    sock.on("error", () => resolve("error"));
    sock.setTimeout(10000, () => { sock.destroy(); resolve("timeout"); });
  });
  // and a well-behaved client is served as before
  const after = connect();
  await until(() => after.serverInfo, 10000, "serverInfo after the abuse");
  after.client.close();
  return { answered, statusCount: statuses.length, stillOpen, bigClose: big.closed, plainClosed, tcp,
    servedAfter: after.serverInfo.name };
}

const scenarios = { session, fanout, badinput };
scenarios[scenario]()
  .then((report) => {
    process.stdout.write(JSON.stringify(report) + "\n");
    process.exit(0);
  })
  .catch((e) => {
    console.error(e.stack ?? String(e));
    process.exit(1);
  });
