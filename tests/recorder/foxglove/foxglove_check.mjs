// SPDX-License-Identifier: MIT
// Watches the flightsim Foxglove bridge with a client the project did not write: Foxglove's
// own FoxgloveClient (@foxglove/ws-protocol) over the `ws` package, decoding every message
// with Foxglove's OMG IDL deserializer (cdr) or JSON.parse (json), so what passes here is
// what the Foxglove app will read. Checks the state steps arrive in order with none missing,
// message timestamps are simulated time, Time messages never go backwards, and the 3-D scene
// and transforms arrive; optionally stalls to prove the server drops a client that stops
// reading, seeks and pauses a recording, and draws the last scene as SVG. Exits 1 on any
// failure, naming it. Run by scripts/foxglove_client.sh, which installs the packages.
//   node foxglove_check.mjs --url ws://127.0.0.1:P [--expect-steps N] [--timeout S]
//     [--out summary.json] [--svg scene.svg] [--view xz|xy|yz] [--stall-after K] [--seek S]
//     [--pause-test] [--require-topics a,b,c] [--no-scene] [--connect-timeout S]
import { writeFileSync } from "node:fs";
import { readFile } from "node:fs/promises";
import WebSocket from "ws";
// The package is CommonJS without named exports Node can see: take the default.
import wsProtocol from "@foxglove/ws-protocol";
const { FoxgloveClient } = wsProtocol;
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { waitForServer } from "./wait_for_server.mjs";

// ---- command line (no argument-parsing package: one fewer thing to pin) ----
const valued = { "--url": "url", "--expect-steps": "expectSteps", "--timeout": "timeout", "--out": "out", "--svg": "svg",
  "--view": "view", "--stall-after": "stallAfter", "--seek": "seek", "--require-topics": "requireTopics",
  "--connect-timeout": "connectTimeout" };
const booleans = { "--pause-test": "pauseTest", "--no-scene": "noScene" };
const opt = { timeout: "120", view: "xz" };
for (let i = 2; i < process.argv.length; ++i) {
  const a = process.argv[i];
  if (a in booleans) opt[booleans[a]] = true;
  else if (a in valued && i + 1 < process.argv.length) opt[valued[a]] = process.argv[++i];
  else {
    console.error(`foxglove_check: bad argument '${a}'\nusage: foxglove_check.mjs --url ws://127.0.0.1:P [--expect-steps N] [--timeout S] ` +
      "[--out summary.json] [--svg scene.svg] [--view xz|xy|yz] [--stall-after K] [--seek S] [--pause-test] [--require-topics a,b] [--no-scene]");
    process.exit(2);
  }
}
const num = (name, v) => {
  if (v === undefined) return undefined;
  const x = Number(v);
  if (!Number.isFinite(x)) { console.error(`foxglove_check: ${name} needs a number, got '${v}'`); process.exit(2); }
  return x;
};
if (!opt.url) { console.error("foxglove_check: --url ws://HOST:PORT is required"); process.exit(2); }
const expectSteps = num("--expect-steps", opt.expectSteps);
const timeoutS = num("--timeout", opt.timeout);
const stallAfter = num("--stall-after", opt.stallAfter);
const seekS = num("--seek", opt.seek);
const requireTopics = opt.requireTopics ? opt.requireTopics.split(",").map((s) => s.trim()).filter(Boolean) : [];
if (!["xz", "xy", "yz"].includes(opt.view)) { console.error("foxglove_check: --view is xz, xy or yz"); process.exit(2); }

// ---- what is watched ----
const t0 = performance.now();
const nowS = () => (performance.now() - t0) / 1000;
const failures = [];
const fail = (text) => failures.push(text);
const textDecoder = new TextDecoder();
let serverInfo = null, subprotocol = null, protocolErrors = 0, closeInfo = null;
const channels = new Map();     // channel id -> { channel, reader, subscriptionId, messages, bytes, decode_failures, timestamp_mismatches }
const bySubscription = new Map();
const statuses = [], parameterResponses = [], parameterUpdates = [];
let totalMessages = 0, totalBytes = 0, decodeFailures = 0, firstMessageAt = null;
const states = { count: 0, first_step: null, last_step: null, gaps: [], time_mismatches: 0, first_time_s: null, last_time_s: null };
let prevStep = null, lastStateTs = null;
const times = { count: 0, backwards: 0, backwards_after_seek: 0, equal_to_last_state: 0, last: null };
let lastScene = null, lastSceneTs = null, lastTf = null, sceneMessages = 0, tfMessages = 0;
const lastScenes = new Map();  // topic -> the last SceneUpdate on it (the bridge sends the aircraft on a channel of its own)
let dtS = null;
let finished = false, stalled = null;

const seek = seekS === undefined ? null : { requested_s: seekS, sent_at_s: null, ack: null, landed: false, landing_step: null,
  landing_time_s: null, landing_ok: null, states_before_target: 0, states_after: 0 };
const pause = opt.pauseTest ? { started: false, paused_at_s: null, resumed_at_s: null, states_while_paused: 0, in_flight: 0,
  first_state_after_resume_s: null, done: false, acks: {} } : null;

// --connect-timeout: the server may not listen yet (a bridge starting with its run): wait for it.
const connectTimeoutS = num("--connect-timeout", opt.connectTimeout) ?? 0;
if (connectTimeoutS > 0) await waitForServer(opt.url, connectTimeoutS);
const ws = new WebSocket(opt.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL], { maxPayload: 1 << 30 });
const client = new FoxgloveClient({ ws });

const ms = (s) => Math.round(s * 1000);
const bigintSafe = (k, v) => (typeof v === "bigint" ? Number(v) : ArrayBuffer.isView(v) ? `[${v.length} values]` : v);

client.on("open", () => {
  opened = true;
  subprotocol = ws.protocol;
  if (subprotocol !== FoxgloveClient.SUPPORTED_SUBPROTOCOL) fail(`the server chose subprotocol '${subprotocol}', not ${FoxgloveClient.SUPPORTED_SUBPROTOCOL}`);
});
let opened = false, connectError = null;
client.on("error", (e) => {
  if (!opened) { connectError = e?.message ?? String(e); return; }
  ++protocolErrors;
  if (protocolErrors <= 5) console.error(`foxglove_check: client error: ${e?.message ?? e}`);
});
client.on("serverInfo", (info) => {
  serverInfo = { name: info.name, capabilities: info.capabilities, supportedEncodings: info.supportedEncodings, metadata: info.metadata, sessionId: info.sessionId };
  const dt = Number(info.metadata?.dt_s);
  if (Number.isFinite(dt) && dt > 0) dtS = dt;
  // Read the playback parameters up front: the summary shows them, and a recording must have them.
  if (info.capabilities?.includes("parameters")) client.getParameters(["playback.paused", "playback.speed", "playback.seek_s"], "initial");
  if (info.capabilities?.includes("parametersSubscribe")) client.subscribeParameterUpdates(["playback.paused", "playback.speed", "playback.seek_s"]);
  // A recording that has already played out sends no state to seek from: seek anyway after 2 s.
  if (seek && info.capabilities?.includes("parameters")) setTimeout(() => { if (seek.sent_at_s === null) { seek.sent_without_state = true; sendSeek(); } }, 2000);
  if ((seek || pause) && !info.capabilities?.includes("parameters")) fail("--seek / --pause-test need a server with the 'parameters' capability (a recording)");
});
client.on("advertise", (list) => {
  for (const ch of list) {
    if (channels.has(ch.id)) { fail(`channel id ${ch.id} advertised twice (${ch.topic})`); continue; }
    const entry = { channel: ch, reader: null, subscriptionId: null, advertised_at_s: nowS(), messages: 0, bytes: 0, decode_failures: 0, timestamp_mismatches: 0 };
    if (ch.encoding === "cdr") {
      try {
        if (ch.schemaEncoding !== "omgidl") throw new Error(`schemaEncoding '${ch.schemaEncoding}', expected omgidl`);
        entry.reader = new MessageReader(ch.schemaName, parseIDL(ch.schema));
      } catch (e) {
        fail(`${ch.topic}: Foxglove's IDL reader rejects schema ${ch.schemaName}: ${e.message}`);
      }
    } else if (ch.encoding !== "json") {
      fail(`${ch.topic}: message encoding '${ch.encoding}' is neither cdr nor json`);
    }
    channels.set(ch.id, entry);
    // Subscribe at once: a channel advertised mid-run must be read from its first message.
    entry.subscriptionId = client.subscribe(ch.id);
    bySubscription.set(entry.subscriptionId, entry);
  }
});
client.on("unadvertise", (ids) => {
  for (const id of ids) { const e = channels.get(id); if (e) e.unadvertised_at_s = nowS(); }
});
client.on("status", (s) => {
  statuses.push({ level: s.level, message: s.message, id: s.id, at_s: +nowS().toFixed(3) });
  if (s.level === 0 && /end of recording/i.test(s.message)) setTimeout(() => finish("end of recording"), 100);
});
client.on("parameterValues", (p) => {
  const entry = { id: p.id, parameters: p.parameters, at_s: +nowS().toFixed(3) };
  if (p.id === undefined) parameterUpdates.push(entry);
  else parameterResponses.push(entry);
  if (seek && p.id === "seek") seek.ack = p.parameters;
  if (pause && (p.id === "pause" || p.id === "resume")) pause.acks[p.id] = p.parameters;
});
client.on("time", (t) => {
  if (stalled) return;
  ++times.count;
  if (lastStateTs !== null && t.timestamp === lastStateTs) ++times.equal_to_last_state;
  if (times.last !== null && t.timestamp < times.last) {
    // One step back is allowed after a seek: the server jumps the clock there.
    if (seek?.sent_at_s !== null && seek?.sent_at_s !== undefined && times.backwards_after_seek === 0) ++times.backwards_after_seek;
    else ++times.backwards;
  }
  times.last = t.timestamp;
});
client.on("message", (m) => {
  if (stalled || finished) return;
  const entry = bySubscription.get(m.subscriptionId);
  if (!entry) { fail(`message for unknown subscription ${m.subscriptionId}`); return; }
  if (firstMessageAt === null) firstMessageAt = nowS();
  const bytes = new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength);
  ++entry.messages; entry.bytes += bytes.byteLength;
  ++totalMessages; totalBytes += bytes.byteLength;
  let value;
  try {
    if (entry.channel.encoding === "json") value = JSON.parse(textDecoder.decode(bytes));
    else if (entry.reader) value = entry.reader.readMessage(bytes);
    else throw new Error("no decoder for this channel");
  } catch (e) {
    ++entry.decode_failures; ++decodeFailures;
    if (decodeFailures <= 5) console.error(`foxglove_check: ${entry.channel.topic}: message at ${m.timestamp} ns does not decode: ${e.message}`);
    value = undefined;
  }
  if (value !== undefined) onDecoded(entry, m.timestamp, value);
  if (stallAfter !== undefined && totalMessages >= stallAfter) startStall();
  else if (expectSteps !== undefined && states.count >= expectSteps && testsDone()) finish(`saw ${states.count} states`);
});
client.on("close", (ev) => {
  closeInfo = { code: ev?.code, reason: ev?.reason?.toString?.() ?? "", at_s: +nowS().toFixed(3) };
  if (stalled) onDropped("close event");
  finish(serverInfo ? "the server closed the connection" : "the connection failed or closed before serverInfo");
});

const isState = (ch) => ch.schemaName === "flightsim::msg::State" || ch.topic.endsWith("/flightsim/state");

function onDecoded(entry, ts, value) {
  const ch = entry.channel;
  if (ch.schemaName === "foxglove.SceneUpdate") {
    lastScenes.set(ch.topic, value);
    if (ch.topic === "flightsim/scene" || lastScene === null) { lastScene = value; lastSceneTs = ts; }
    ++sceneMessages;
    return;
  }
  if (ch.schemaName === "foxglove.FrameTransforms") { lastTf = value; ++tfMessages; return; }
  if (isState(ch)) { onState(entry, ts, value); return; }
  // Other lock-step topics carry simulated time step x dt (the contract); report any that do not.
  if (ch.encoding === "cdr" && value && typeof value.step === "bigint" && dtS !== null) {
    const expected = Number(value.step) * dtS * 1e9;
    if (Math.abs(Number(ts) - expected) > 1000) {
      if (entry.timestamp_mismatches++ === 0) console.error(`foxglove_check: ${ch.topic}: step ${value.step} stamped ${ts} ns, expected step x dt = ${Math.round(expected)} ns`);
    }
  }
}

function onState(entry, ts, s) {
  const step = Number(s.step), timeS = s.time_s, at = nowS();
  ++states.count;
  if (states.first_step === null) { states.first_step = step; states.first_time_s = timeS; }
  if (Math.abs(Number(ts) - timeS * 1e9) > 1000) {
    if (states.time_mismatches++ < 3) console.error(`foxglove_check: state ${step}: message timestamp ${ts} ns, time_s ${timeS}`);
  }
  let jumpIsSeek = false;
  if (seek && seek.sent_at_s !== null && !seek.landed) {
    const dt = dtS ?? 0;
    const inWindow = timeS >= seek.requested_s - dt - 1e-6 && timeS <= seek.requested_s + dt + 1e-6;
    // The landing is the first jump in the steps; or, with no jump, a state at the target
    // soon after asking (a seek just ahead of where playback was) -- not one reached by
    // playing on, which would pass a server that ignores the seek.
    const jumped = prevStep !== null && step !== prevStep + 1;
    if (jumped || (inWindow && (prevStep === null || at - seek.sent_at_s < 0.5))) {
      seek.landed = true; jumpIsSeek = true;
      seek.landing_step = step; seek.landing_time_s = timeS; seek.landed_after_s = +(at - seek.sent_at_s).toFixed(3);
      seek.landing_ok = inWindow;
      if (!inWindow) fail(`after seeking to ${seek.requested_s} s the first new state is at ${timeS} s (step ${step}), not within one dt of it`);
      times.last = null;  // the clock restarts at the landing
      if (pause && !pause.started) setTimeout(startPause, 200);
    }
  } else if (seek?.landed) {
    ++seek.states_after;
    if (timeS < seek.requested_s - (dtS ?? 0) - 1e-6) ++seek.states_before_target;
  }
  if (prevStep !== null && step !== prevStep + 1 && !jumpIsSeek) {
    if (states.gaps.length < 20) states.gaps.push({ after: prevStep, got: step });
    else states.gaps_truncated = true;
    states.gap_count = (states.gap_count ?? 0) + 1;
  }
  prevStep = step; lastStateTs = ts;
  states.last_step = step; states.last_time_s = timeS;

  if (pause?.started && !pause.done) {
    if (pause.resumed_at_s === null) {
      if (at - pause.paused_at_s > 0.2) ++pause.states_while_paused;
      else ++pause.in_flight;
    } else if (pause.first_state_after_resume_s === null) {
      pause.first_state_after_resume_s = +(at - pause.resumed_at_s).toFixed(3);
      pause.resumed_at_step = step;
      pause.done = true;
    }
  }
  if (states.count === 1) {
    if (seek) {
      sendSeek();
    } else if (pause) {
      setTimeout(startPause, 200);
    }
  }
}

function sendSeek() {
  // Never ask a server that did not declare parameters (a live run): that is already a failure.
  if (seek.sent_at_s !== null || finished || !serverInfo?.capabilities?.includes("parameters")) return;
  client.setParameters([{ name: "playback.seek_s", value: seek.requested_s, type: "float64" }], "seek");
  seek.sent_at_s = nowS();
  setTimeout(() => {
    if (seek.landed) return;
    seek.gave_up = true;
    fail(`seek to ${seek.requested_s} s: no state from there within 5 s`);
    maybeFinishOnSteps();
  }, 5000);
}

// Pause for 1 s (states already in flight may arrive in the first 0.2 s), then resume.
function startPause() {
  if (!pause || pause.started || finished || stalled || !serverInfo?.capabilities?.includes("parameters")) return;
  pause.started = true;
  pause.paused_at_s = nowS();
  pause.paused_at_step = prevStep;
  client.setParameters([{ name: "playback.paused", value: true }], "pause");
  setTimeout(() => {
    if (finished) return;
    pause.resumed_at_s = nowS();
    client.setParameters([{ name: "playback.paused", value: false }], "resume");
    setTimeout(() => {
      if (!pause.done) { pause.done = true; fail("after playback.paused = false no state arrived within 3 s"); }
      maybeFinishOnSteps();
    }, 3000);
  }, 1200);
}

const testsDone = () => (!seek || seek.landed || seek.gave_up) && (!pause || pause.done);
function maybeFinishOnSteps() {
  if (expectSteps !== undefined && states.count >= expectSteps && testsDone()) finish(`saw ${states.count} states`);
}

// ---- stalling: stop reading and wait for the server to give up on us ----
function startStall() {
  if (stalled) return;
  stalled = { after_messages: totalMessages, at_s: nowS(), dropped_by_server: false, stall_to_close_s: null, detected_by: null };
  const sock = ws._socket;
  sock.pause();
  const local = sock.localPort, remote = sock.remotePort;
  // A paused socket never reads the server's FIN, so watch it another way: the kernel's view of
  // the connection (CLOSE_WAIT, or gone after a reset) and small pings whose write fails once
  // the server has closed. ws may resume the socket itself when its parser drains: pause again.
  stalled.timer = setInterval(async () => {
    if (!sock.isPaused()) sock.pause();
    if (sock.destroyed) return onDropped("socket destroyed");
    const st = await tcpState(local, remote);
    if (st === "CLOSE_WAIT" || st === "gone") return onDropped(`kernel: ${st}`);
    try { ws.ping(); } catch { onDropped("ping failed"); }
  }, 100);
  sock.on("error", () => onDropped("socket error"));
  sock.on("close", () => onDropped("socket closed"));
}
function onDropped(how) {
  if (!stalled || stalled.dropped_by_server) return;
  stalled.dropped_by_server = true;
  stalled.detected_by = how;
  stalled.stall_to_close_s = +(nowS() - stalled.at_s).toFixed(3);
  clearInterval(stalled.timer);
  finish("the server dropped the stalled client");
}
async function tcpState(localPort, remotePort) {
  const names = { "01": "ESTABLISHED", "04": "FIN_WAIT1", "05": "FIN_WAIT2", "06": "TIME_WAIT", "07": "CLOSE", "08": "CLOSE_WAIT", "0A": "LISTEN", "0B": "CLOSING", "09": "LAST_ACK" };
  let seenTable = false;
  for (const f of ["/proc/net/tcp", "/proc/net/tcp6"]) {
    let text;
    try { text = await readFile(f, "utf8"); } catch { continue; }
    seenTable = true;
    for (const line of text.split("\n").slice(1)) {
      const cols = line.trim().split(/\s+/);
      if (cols.length < 4) continue;
      const lp = parseInt(cols[1].split(":").pop(), 16), rp = parseInt(cols[2].split(":").pop(), 16);
      if (lp === localPort && rp === remotePort) return names[cols[3]] ?? cols[3];
    }
  }
  return seenTable ? "gone" : "unknown";
}

// ---- the end: judge, summarise, draw ----
const timeoutTimer = setTimeout(() => finish("timeout"), timeoutS * 1000);

function finish(reason) {
  if (finished) return;
  finished = true;
  clearTimeout(timeoutTimer);
  if (stalled?.timer) clearInterval(stalled.timer);
  const wall = nowS();
  const topicSeen = (t) => [...channels.values()].some((e) => e.channel.topic === t && e.messages > 0);
  const scene = sceneSummary();

  if (connectError) fail(`cannot connect to ${opt.url}: ${connectError}`);
  if (!serverInfo) fail("no serverInfo from the server");
  if (protocolErrors > 0) fail(`${protocolErrors} messages FoxgloveClient could not parse`);
  if (decodeFailures > 0) fail(`${decodeFailures} messages did not decode`);
  const missing = [];
  if (stalled) {
    if (!stalled.dropped_by_server) fail(`stalled after ${stalled.after_messages} messages; the server did not drop the connection within ${(wall - stalled.at_s).toFixed(1)} s`);
  } else {
    if (states.count === 0) { fail("no state messages"); missing.push("state messages"); }
    if (states.gap_count) fail(`${states.gap_count} breaks in the state steps (first: after ${states.gaps[0].after} came ${states.gaps[0].got})`);
    if (states.time_mismatches) fail(`${states.time_mismatches} state messages stamped other than their time_s`);
    for (const e of channels.values()) if (e.timestamp_mismatches) fail(`${e.channel.topic}: ${e.timestamp_mismatches} messages stamped other than step x dt`);
    if (times.backwards) fail(`${times.backwards} Time messages went backwards`);
    if (times.count === 0 && states.count > 0) fail("no Time messages");
    if (expectSteps !== undefined && states.count < expectSteps) { fail(`saw ${states.count} of ${expectSteps} states`); missing.push(`${expectSteps - states.count} of ${expectSteps} states`); }
    const absent = requireTopics.filter((t) => !topicSeen(t));
    if (absent.length) { fail(`no messages on required topics: ${absent.join(", ")}`); missing.push(`topics ${absent.join(", ")}`); }
    if (!opt.noScene) {
      if (scene.triangle_entities === 0) { fail("no SceneUpdate entity with triangles"); missing.push("a scene entity with triangles"); }
      if (!lastTf?.transforms?.length) { fail("no FrameTransforms with a transform"); missing.push("a frame transform"); }
    }
    if (seek) {
      if (seek.sent_at_s === null && serverInfo?.capabilities?.includes("parameters")) { fail("--seek: no state arrived to seek from"); missing.push("the seek"); }
      else if (!seek.landed) missing.push("the seek's landing");
      if (seek.states_before_target) fail(`${seek.states_before_target} states after the seek lie before ${seek.requested_s} s - dt`);
    }
    if (pause) {
      if (!pause.started && serverInfo?.capabilities?.includes("parameters")) { fail("--pause-test: never paused"); missing.push("the pause test"); }
      else if (!pause.done) missing.push("states after resuming");
      if (pause.states_while_paused) fail(`${pause.states_while_paused} states arrived while paused (after the first 0.2 s)`);
    }
  }
  if (reason === "timeout") fail(`timeout after ${timeoutS} s` + (missing.length ? `; missing: ${missing.join("; ")}` : ""));
  const svgPath = opt.svg ? writeSvg(opt.svg) : undefined;

  const topics = {};
  for (const e of [...channels.values()].sort((a, b) => a.channel.topic.localeCompare(b.channel.topic))) {
    topics[e.channel.topic] = { messages: e.messages, bytes: e.bytes, decode_failures: e.decode_failures, ...(e.timestamp_mismatches ? { timestamp_mismatches: e.timestamp_mismatches } : {}) };
  }
  const span = firstMessageAt === null ? 0 : wall - firstMessageAt;
  const summary = {
    url: opt.url, ended_by: reason, subprotocol, serverInfo,
    channels: [...channels.values()].map((e) => ({ id: e.channel.id, topic: e.channel.topic, schemaName: e.channel.schemaName, encoding: e.channel.encoding,
      schemaEncoding: e.channel.schemaEncoding, advertised_at_s: +e.advertised_at_s.toFixed(3) })),
    topics,
    states: { count: states.count, first_step: states.first_step, last_step: states.last_step, first_time_s: states.first_time_s, last_time_s: states.last_time_s,
      steps_in_order: states.count > 0 && !states.gap_count, gaps: states.gaps, timestamp_mismatches: states.time_mismatches },
    first_step: states.first_step, last_step: states.last_step, steps_in_order: states.count > 0 && !states.gap_count,
    decode_failures: decodeFailures, protocol_errors: protocolErrors,
    time_messages: times.count, time: { backwards: times.backwards, backwards_after_seek: times.backwards_after_seek, equal_to_last_state: times.equal_to_last_state },
    scene: { ...scene, scene_messages: sceneMessages, tf_messages: tfMessages, svg: svgPath },
    statuses, parameters: { responses: parameterResponses, updates: parameterUpdates },
    ...(seek ? { seek: { ...seek, ack: seek.ack } } : {}),
    ...(pause ? { pause } : {}),
    ...(stalled ? { stall: { after_messages: stalled.after_messages, dropped_by_server: stalled.dropped_by_server, stall_to_close_s: stalled.stall_to_close_s, detected_by: stalled.detected_by } } : {}),
    dropped_by_server: stalled ? stalled.dropped_by_server : undefined,
    close: closeInfo,
    messages: totalMessages, bytes: totalBytes, wall_s: +wall.toFixed(3), receive_span_s: +span.toFixed(3),
    messages_per_s: span > 0 ? +(totalMessages / span).toFixed(1) : 0, mb_per_s: span > 0 ? +(totalBytes / 1e6 / span).toFixed(3) : 0,
    failures, ok: failures.length === 0,
  };
  const text = JSON.stringify(summary, bigintSafe, 2);
  if (opt.out) writeFileSync(opt.out, text + "\n");
  console.log(text);
  for (const f of failures) console.error(`FAIL: ${f}`);
  console.log(failures.length === 0 ? `OK: ${totalMessages} messages decoded by Foxglove's client and deserializer (${reason})` : `${failures.length} failures`);
  try { ws.terminate(); } catch { /* already gone */ }
  process.exit(failures.length === 0 ? 0 : 1);
}

function sceneSummary() {
  const ents = lastScene?.entities ?? [];
  let triangles = 0, lines = 0, triangleEntities = 0;
  for (const e of ents) {
    let t = 0;
    for (const p of e.triangles ?? []) t += Math.floor((p.indices?.length ? p.indices.length : p.points?.length ?? 0) / 3);
    for (const l of e.lines ?? []) lines += lineSegments(l).length;
    triangles += t;
    if (t > 0) ++triangleEntities;
  }
  return {
    entities: ents.length, triangle_entities: triangleEntities, triangles, lines,
    frame_ids: [...new Set(ents.map((e) => e.frame_id))], entity_ids: ents.slice(0, 20).map((e) => e.id),
    timestamp_ns: lastSceneTs, transforms: lastTf?.transforms?.length ?? 0,
  };
}

// ---- SVG: orthographic, painter-sorted (far triangles first) ----
const rot = (q, v) => {  // rotate v by unit quaternion q {x,y,z,w}
  const { x: qx = 0, y: qy = 0, z: qz = 0, w: qw = 1 } = q ?? {};
  const tx = 2 * (qy * v.z - qz * v.y), ty = 2 * (qz * v.x - qx * v.z), tz = 2 * (qx * v.y - qy * v.x);
  return { x: v.x + qw * tx + (qy * tz - qz * ty), y: v.y + qw * ty + (qz * tx - qx * tz), z: v.z + qw * tz + (qx * ty - qy * tx) };
};
const add = (a, b) => ({ x: (a.x ?? 0) + (b?.x ?? 0), y: (a.y ?? 0) + (b?.y ?? 0), z: (a.z ?? 0) + (b?.z ?? 0) });
const applyPose = (pose, p) => add(rot(pose?.orientation, { x: p.x ?? 0, y: p.y ?? 0, z: p.z ?? 0 }), pose?.position);
// The pose of frame `id` in the root frame (the bridge's z-up "map"), from the last
// FrameTransforms (chains of parents followed).
function frameToWorld(id, p, depth = 0) {
  if (!id || depth > 16) return p;
  const tr = lastTf?.transforms?.find((t) => t.child_frame_id === id);
  if (!tr) return p;
  return frameToWorld(tr.parent_frame_id, add(rot(tr.rotation, p), tr.translation), depth + 1);
}
function lineSegments(l) {
  const idx = l.indices?.length ? l.indices : (l.points ?? []).map((_, i) => i);
  const segs = [];
  if (l.type === 2) for (let i = 0; i + 1 < idx.length; i += 2) segs.push([idx[i], idx[i + 1]]);
  else {
    for (let i = 0; i + 1 < idx.length; ++i) segs.push([idx[i], idx[i + 1]]);
    if (l.type === 1 && idx.length > 2) segs.push([idx[idx.length - 1], idx[0]]);
  }
  return segs;
}
function writeSvg(path) {
  const [h, v] = opt.view.split("");
  // Depth toward the viewer is right x up (a right-handed view): far ones are drawn first.
  const cross = { xz: ["y", -1], xy: ["z", 1], yz: ["x", 1] }[opt.view];
  const depthOf = (p) => cross[1] * p[cross[0]];
  const tris = [], segs = [];
  for (const e of [...lastScenes.values()].flatMap((s) => s?.entities ?? [])) {
    const toWorld = (prim, p) => frameToWorld(e.frame_id, applyPose(prim.pose, p));
    for (const prim of e.triangles ?? []) {
      const pts = (prim.points ?? []).map((p) => toWorld(prim, p));
      const idx = prim.indices?.length ? prim.indices : pts.map((_, i) => i);
      const perVertex = prim.colors?.length === pts.length;
      for (let i = 0; i + 2 < idx.length; i += 3) {
        const k = [idx[i], idx[i + 1], idx[i + 2]];
        if (k.some((j) => pts[j] === undefined)) continue;
        const cs = k.map((j) => (perVertex ? prim.colors[j] : prim.color) ?? { r: 0.6, g: 0.6, b: 0.6, a: 1 });
        const mean = (c) => cs.reduce((s, x) => s + (x[c] ?? (c === "a" ? 1 : 0)), 0) / 3;
        tris.push({ p: k.map((j) => pts[j]), depth: k.reduce((s, j) => s + depthOf(pts[j]), 0) / 3, color: { r: mean("r"), g: mean("g"), b: mean("b"), a: mean("a") } });
      }
    }
    for (const l of e.lines ?? []) {
      const pts = (l.points ?? []).map((p) => toWorld(l, p));
      const perVertex = l.colors?.length === pts.length;
      for (const [a, b] of lineSegments(l)) {
        if (!pts[a] || !pts[b]) continue;
        segs.push({ a: pts[a], b: pts[b], color: (perVertex ? l.colors[a] : l.color) ?? { r: 0, g: 0, b: 0, a: 1 } });
      }
    }
  }
  tris.sort((a, b) => a.depth - b.depth);
  // Framed on the triangles (the aircraft, the flow) when there are any: the ground grid's
  // lines reach far beyond them and are cut at the picture's edge.
  const all = tris.length > 0 ? tris.flatMap((t) => t.p) : segs.flatMap((s) => [s.a, s.b]);
  const W = 900, H = 640, M = 40, TOP = 50;
  // A loop, not Math.min(...all): a big mesh would overflow the argument list.
  let minH = Infinity, maxH = -Infinity, minV = Infinity, maxV = -Infinity;
  for (const p of all) {
    if (!(Number.isFinite(p[h]) && Number.isFinite(p[v]))) continue;
    minH = Math.min(minH, p[h]); maxH = Math.max(maxH, p[h]); minV = Math.min(minV, p[v]); maxV = Math.max(maxV, p[v]);
  }
  if (!(minH <= maxH)) { minH = minV = -1; maxH = maxV = 1; }
  const scale = Math.min((W - 2 * M) / Math.max(maxH - minH, 1e-9), (H - TOP - M) / Math.max(maxV - minV, 1e-9));
  const X = (p) => (M + (p[h] - minH) * scale).toFixed(2), Y = (p) => (H - M - (p[v] - minV) * scale).toFixed(2);
  const rgb = (c) => `rgb(${[c.r, c.g, c.b].map((x) => Math.round(255 * Math.min(1, Math.max(0, x ?? 0)))).join(",")})`;
  const alpha = (c) => (Math.min(1, Math.max(0, c.a ?? 1))).toFixed(3);
  const esc = (s) => String(s).replace(/[<>&"]/g, (c) => ({ "<": "&lt;", ">": "&gt;", "&": "&amp;", '"': "&quot;" })[c]);
  const scene = sceneSummary();
  const tsText = lastSceneTs === null ? "no scene" : `t = ${(Number(lastSceneTs) / 1e9).toFixed(3)} s (${lastSceneTs} ns)`;
  const out = [
    `<?xml version="1.0" encoding="UTF-8"?>`,
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}">`,
    `<rect width="${W}" height="${H}" fill="white"/>`,
    `<text x="${M}" y="24" font-family="sans-serif" font-size="15">${esc(`${serverInfo?.name ?? "flightsim"}: last SceneUpdate, ${tsText}`)}</text>`,
    `<text x="${M}" y="42" font-family="sans-serif" font-size="12" fill="#555">${esc(`${scene.entities} entities, ${scene.triangles} triangles, ${scene.lines} line segments; view ${h} right, ${v} up (orthographic)`)}</text>`,
    `<g stroke-linejoin="round">`,
  ];
  for (const t of tris) {
    out.push(`<polygon points="${t.p.map((p) => `${X(p)},${Y(p)}`).join(" ")}" fill="${rgb(t.color)}" fill-opacity="${alpha(t.color)}" stroke="${rgb(t.color)}" stroke-opacity="${alpha(t.color)}" stroke-width="0.3"/>`);
  }
  for (const s of segs) {
    out.push(`<line x1="${X(s.a)}" y1="${Y(s.a)}" x2="${X(s.b)}" y2="${Y(s.b)}" stroke="${rgb(s.color)}" stroke-opacity="${alpha(s.color)}" stroke-width="1"/>`);
  }
  out.push("</g>", "</svg>");
  writeFileSync(path, out.join("\n") + "\n");
  return path;
}
