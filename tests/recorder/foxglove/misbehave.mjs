// SPDX-License-Identifier: MIT
// Clients that break the Foxglove WebSocket protocol, one connection each: text that is not
// JSON, a request with a field of the wrong kind, a message over the server's size limit, a
// binary message the server offers nothing for. Each must be closed by the server while the
// others (and every well-behaved client) go on. Prints one JSON line; exit 0 when every one
// was closed within --timeout seconds.
//   node misbehave.mjs --url ws://127.0.0.1:P [--oversize-mb 2] [--timeout 10]
import WebSocket from "ws";

const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
};
const url = arg("--url");
if (!url) {
  console.error("usage: misbehave.mjs --url ws://127.0.0.1:P [--oversize-mb 2] [--timeout 10]");
  process.exit(2);
}
const oversizeBytes = Math.round(Number(arg("--oversize-mb", "2")) * 1e6);
const timeoutS = Number(arg("--timeout", "10"));

const cases = {
  not_json: (ws) => ws.send("this is not JSON"),
  wrong_field: (ws) => ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: "one", channelId: 1 }] })),
  oversized: (ws) => ws.send(JSON.stringify({ op: "getParameters", parameterNames: ["x".repeat(oversizeBytes)] })),
  binary: (ws) => ws.send(new Uint8Array([1, 0, 0, 0, 0, 9, 9])),
};

const results = await Promise.all(Object.entries(cases).map(([name, misbehave]) => new Promise((resolve) => {
  const started = performance.now();
  const ws = new WebSocket(url, ["foxglove.websocket.v1"], { maxPayload: 1 << 30 });
  const timer = setTimeout(() => { ws.terminate(); resolve({ name, closed_by_server: false }); }, timeoutS * 1000);
  ws.on("open", () => misbehave(ws));
  ws.on("error", () => {});  // an abrupt close shows as an error too; the close event says it
  ws.on("close", (code) => {
    clearTimeout(timer);
    resolve({ name, closed_by_server: true, code, after_s: +((performance.now() - started) / 1000).toFixed(3) });
  });
})));
const ok = results.every((r) => r.closed_by_server);
console.log(JSON.stringify({ ok, results }));
process.exit(ok ? 0 : 1);
