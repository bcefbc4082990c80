// SPDX-License-Identifier: MIT
// A stand-in for the C++ Foxglove bridge, written with Foxglove's own server class, so that
// foxglove_check.mjs can be proven against a server the project did not write, and so that
// a test can feed it faults on purpose (a missing step, a client that stops reading).
//   node fixture_server.mjs [--port 8765] [--steps 500] [--rate 50] [--dt 0.02]
//     [--skip-step K] [--bad-step K] [--recording] [--scene-every M] [--scene-triangles T]
//     [--queue-limit BYTES] [--ignore-params] [--idl-dir DIR]
// It publishes rt/flightsim/state as CDR (Foxglove's MessageWriter, from the project's IDL),
// a Time message after each state, and the flightsim/scene + flightsim/tf JSON channels.
// A live run closes every client after the last step; --recording keeps them open, serves
// playback.paused / playback.speed / playback.seek_s and says "end of recording".
import { readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { WebSocketServer } from "ws";
// The package is CommonJS without named exports Node can see: take the default.
import wsProtocol from "@foxglove/ws-protocol";
const { FoxgloveServer } = wsProtocol;
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageWriter } from "@foxglove/omgidl-serialization";

const args = { port: 8765, steps: 500, rate: 50, dt: 0.02, "skip-step": -1, "bad-step": -1, "scene-every": 5, "scene-triangles": 12, "queue-limit": 0 };
const flags = new Set();
for (let i = 2; i < process.argv.length; ++i) {
  const a = process.argv[i];
  if (!a.startsWith("--")) { console.error(`fixture_server: unexpected argument ${a}`); process.exit(2); }
  const key = a.slice(2);
  if (key === "recording" || key === "ignore-params") { flags.add(key); continue; }
  if (i + 1 >= process.argv.length) { console.error(`fixture_server: ${a} needs a value`); process.exit(2); }
  args[key] = key === "idl-dir" ? process.argv[++i] : Number(process.argv[++i]);
}
const recording = flags.has("recording");
const here = dirname(fileURLToPath(import.meta.url));
// Installed copies live in a cache folder without the IDL next to them: the wrapper passes --idl-dir.
const idlDir = args["idl-dir"] ?? resolve(here, "../../../idl");

// The same stitching as recorder/node/project_schemas.cpp: included files first, once each.
function selfContainedIdl(file, done = new Set()) {
  if (done.has(file)) return "";
  done.add(file);
  let out = "";
  let body = "";
  for (const line of readFileSync(join(idlDir, file), "utf8").split("\n")) {
    const m = line.match(/^\s*#include\s+"([^"]+)"/);
    if (m) out += selfContainedIdl(m[1], done);
    else body += line + "\n";
  }
  return out + body;
}
const stateIdl = selfContainedIdl("State.idl");
const stateWriter = new MessageWriter("flightsim::msg::State", parseIDL(stateIdl));

const server = new FoxgloveServer({
  name: `flightsim fixture-${recording ? "recording" : "live"}`,
  capabilities: recording ? ["time", "parameters", "parametersSubscribe"] : ["time"],
  metadata: { source: recording ? "recording" : "live", run_id: "fixture", dt_s: String(args.dt), steps: String(args.steps) },
});
const channels = {};
channels.state = server.addChannel({
  topic: "rt/flightsim/state", encoding: "cdr", schemaName: "flightsim::msg::State", schema: stateIdl, schemaEncoding: "omgidl",
});
channels.scene = server.addChannel({
  topic: "flightsim/scene", encoding: "json", schemaName: "foxglove.SceneUpdate", schema: JSON.stringify({ type: "object" }), schemaEncoding: "jsonschema",
});
// tf is advertised late (at step 5) so the client's handling of later advertisements is exercised.

const nsOf = (s) => BigInt(Math.round(s * 1e9));
const stamp = (s) => ({ sec: Math.floor(s), nsec: Math.round((s - Math.floor(s)) * 1e9) });

function stateAt(step) {
  const t = step * args.dt;
  const pitch = 0.1 * Math.sin(t);  // about body z (DESIGN §4: z to starboard)
  return {
    step: BigInt(step), time_s: t,
    position_m: { x: 10 * t, y: 50 + Math.sin(t), z: 0 },
    velocity_m_s: { x: 10, y: Math.cos(t), z: 0 },
    attitude: { w: Math.cos(pitch / 2), x: 0, y: 0, z: Math.sin(pitch / 2) },
    body_rates_rad_s: { x: 0, y: 0, z: 0.1 * Math.cos(t) },
    acceleration_m_s2: { x: 0, y: -Math.sin(t), z: 0 },
    angular_acceleration_rad_s2: { x: 0, y: 0, z: -0.1 * Math.sin(t) },
  };
}

// A fan of T triangles round the body x axis, each vertex its own colour, plus a rotor disc line loop.
function sceneAt(step) {
  const t = step * args.dt, n = Math.max(1, args["scene-triangles"]);
  const points = [], colors = [], indices = [];
  points.push({ x: 2, y: 0, z: 0 });
  colors.push({ r: 1, g: 1, b: 1, a: 1 });
  for (let k = 0; k <= n; ++k) {
    const a = (2 * Math.PI * k) / n;
    points.push({ x: -2, y: Math.cos(a), z: Math.sin(a) });
    colors.push({ r: k / n, g: 0.4, b: 1 - k / n, a: 1 });
  }
  for (let k = 0; k < n; ++k) indices.push(0, k + 1, k + 2);
  const disc = [];
  for (let k = 0; k <= 32; ++k) disc.push({ x: 3 * Math.cos((2 * Math.PI * k) / 32), y: 1, z: 3 * Math.sin((2 * Math.PI * k) / 32) });
  const pose = { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } };
  return {
    deletions: [],
    entities: [{
      timestamp: stamp(t), frame_id: "body", id: "airframe", lifetime: { sec: 0, nsec: 0 }, frame_locked: true, metadata: [],
      arrows: [], cubes: [], spheres: [], cylinders: [], texts: [], models: [],
      triangles: [{ pose, points, color: { r: 0.5, g: 0.5, b: 0.5, a: 1 }, colors, indices }],
      lines: [{ type: 0, pose, thickness: 0.05, scale_invariant: false, points: disc, color: { r: 0, g: 0, b: 0, a: 1 }, colors: [], indices: [] }],
    }],
  };
}

function tfAt(s) {
  return { transforms: [{
    timestamp: stamp(s.time_s), parent_frame_id: "world", child_frame_id: "body",
    translation: s.position_m, rotation: { x: s.attitude.x, y: s.attitude.y, z: s.attitude.z, w: s.attitude.w },
  }] };
}

const params = { "playback.paused": false, "playback.speed": 1.0, "playback.seek_s": 0.0 };
const paramList = (names) => (names?.length ? names : Object.keys(params)).filter((n) => n in params).map((name) => (
  { name, value: params[name], ...(typeof params[name] === "number" ? { type: "float64" } : {}) }));

let step = 0, timer = null, ended = false;
const encoder = new TextEncoder();
function tick() {
  if (params["playback.paused"] || ended) return;
  if (step >= args.steps) {
    ended = true;
    if (recording) server.sendStatus({ level: 0, message: "end of recording" });
    else setTimeout(() => { for (const c of wss.clients) c.close(1000, "run ended"); setTimeout(() => process.exit(0), 200); }, 200);
    return;
  }
  if (step >= 5 && channels.tf === undefined) channels.tf = server.addChannel({
    topic: "flightsim/tf", encoding: "json", schemaName: "foxglove.FrameTransforms", schema: JSON.stringify({ type: "object" }), schemaEncoding: "jsonschema",
  });
  const s = stateAt(step);
  const ts = nsOf(s.time_s);
  if (step !== args["skip-step"]) {
    const cdr = stateWriter.writeMessage(s);
    // --bad-step K: state K cut short, which no CDR reader can decode.
    server.sendMessage(channels.state, ts, step === args["bad-step"] ? cdr.subarray(0, 20) : cdr);
    server.broadcastTime(ts);
    if (channels.tf !== undefined) server.sendMessage(channels.tf, ts, encoder.encode(JSON.stringify(tfAt(s))));
    if (step % args["scene-every"] === 0) server.sendMessage(channels.scene, ts, encoder.encode(JSON.stringify(sceneAt(step))));
  }
  ++step;
  // A stand-in for the bridge's per-client queue limit: drop whoever has this much unsent.
  if (args["queue-limit"] > 0) {
    for (const c of wss.clients) if (c.bufferedAmount > args["queue-limit"]) { console.error(`fixture_server: dropping a client with ${c.bufferedAmount} bytes queued`); c.terminate(); }
  }
}
function restartTimer() {
  clearInterval(timer);
  timer = setInterval(tick, 1000 / (args.rate * Math.max(1e-3, params["playback.speed"])));
}

server.on("subscribe", (chanId) => { if (chanId === channels.state && timer === null) restartTimer(); });
server.on("getParameters", ({ parameterNames, id }, conn) => server.publishParameterValues(paramList(parameterNames), id, conn));
server.on("setParameters", ({ parameters, id }, conn) => {
  const changed = [];
  // --ignore-params: answer but change nothing, to prove the client notices.
  for (const p of flags.has("ignore-params") ? [] : parameters) {
    if (!(p.name in params) || typeof p.value !== typeof params[p.name]) continue;
    params[p.name] = p.value;
    changed.push(p.name);
    if (p.name === "playback.seek_s") { step = Math.max(0, Math.ceil(p.value / args.dt - 1e-9)); ended = false; }
    if (p.name === "playback.speed") restartTimer();
  }
  if (id !== undefined) server.publishParameterValues(paramList(parameters.map((p) => p.name)), id, conn);
  if (changed.length) server.updateParameterValues(paramList(changed));
});
server.on("error", (e) => console.error(`fixture_server: ${e.message}`));

const wss = new WebSocketServer({ host: "127.0.0.1", port: args.port, handleProtocols: (protocols) => server.handleProtocols(protocols) });
wss.on("listening", () => console.log(`fixture_server: listening on ws://127.0.0.1:${wss.address().port}`));
wss.on("connection", (conn, req) => server.handleConnection(conn, `${req.socket.remoteAddress}:${req.socket.remotePort}`));
