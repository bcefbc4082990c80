// SPDX-License-Identifier: MIT
// How much the Foxglove bridge serves to several viewers at once: N FoxgloveClients (Foxglove's
// own client class over `ws`), each subscribed to every channel, count messages and payload
// bytes for S seconds from their own first message. Prints one JSON line. Messages are counted,
// not decoded (foxglove_check.mjs decodes), so the client side stays cheap next to the server.
//   node bench.mjs --url ws://127.0.0.1:P [--clients N] [--seconds S] [--timeout S] [--connect-timeout S]
import WebSocket from "ws";
// The package is CommonJS without named exports Node can see: take the default.
import wsProtocol from "@foxglove/ws-protocol";
const { FoxgloveClient } = wsProtocol;
import { waitForServer } from "./wait_for_server.mjs";

const opt = { clients: 4, seconds: 10 };
for (let i = 2; i < process.argv.length; ++i) {
  const key = process.argv[i].replace(/^--/, "");
  if (!["url", "clients", "seconds", "timeout", "connect-timeout"].includes(key) || i + 1 >= process.argv.length) {
    console.error(`bench: bad argument '${process.argv[i]}'\nusage: bench.mjs --url ws://127.0.0.1:P [--clients N] [--seconds S] [--timeout S]`);
    process.exit(2);
  }
  opt[key] = key === "url" ? process.argv[++i] : Number(process.argv[++i]);
}
if (opt["connect-timeout"] > 0) await waitForServer(opt.url, opt["connect-timeout"]);
if (!opt.url || !(opt.clients >= 1) || !(opt.seconds > 0)) { console.error("bench: --url, --clients >= 1 and --seconds > 0 are needed"); process.exit(2); }
// No first message this long after the start: give up and report what there is.
const timeoutS = opt.timeout ?? opt.seconds + 30;

function runClient() {
  return new Promise((resolve) => {
    const r = { messages: 0, bytes: 0, first: null, last: null, end: null, error: null, closed_early: false, ended_by_server: false };
    const ws = new WebSocket(opt.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL], { maxPayload: 1 << 30 });
    const client = new FoxgloveClient({ ws });
    let done = false;
    const finish = () => {
      if (done) return;
      done = true;
      clearTimeout(guard);
      if (r.end === null) r.end = performance.now();
      try { ws.terminate(); } catch { /* already closed */ }
      resolve(r);
    };
    const guard = setTimeout(finish, timeoutS * 1000);
    client.on("advertise", (list) => { for (const ch of list) client.subscribe(ch.id); });
    client.on("message", (m) => {
      if (done) return;
      const now = performance.now();
      if (r.first === null) { r.first = now; setTimeout(finish, opt.seconds * 1000); }
      ++r.messages;
      r.bytes += m.data.byteLength;
      r.last = now;
    });
    // A recording served to its end: the span is up to its last message.
    client.on("status", (s) => {
      if (done || !/end of recording/i.test(s.message)) return;
      r.ended_by_server = true;
      r.end = r.last;
      finish();
    });
    client.on("error", (e) => { r.error ??= e?.message ?? String(e); });
    client.on("close", () => { if (!done) { r.closed_early = true; finish(); } });
  });
}

const results = await Promise.all(Array.from({ length: opt.clients }, runClient));
const per_client = results.map((r) => {
  const span = r.first === null ? 0 : (r.end - r.first) / 1000;
  return {
    messages: r.messages, mb: +(r.bytes / 1e6).toFixed(3), seconds: +span.toFixed(3),
    messages_per_s: span > 0 ? +(r.messages / span).toFixed(1) : 0, mb_per_s: span > 0 ? +(r.bytes / 1e6 / span).toFixed(3) : 0,
    ...(r.error ? { error: r.error } : {}), ...(r.closed_early ? { closed_early: true } : {}),
    ...(r.ended_by_server ? { ended_by_server: true } : {}),
  };
});
const sum = (k) => +per_client.reduce((s, c) => s + c[k], 0).toFixed(3);
console.log(JSON.stringify({ clients: opt.clients, seconds: opt.seconds, per_client, total_messages_per_s: sum("messages_per_s"), total_mb_per_s: sum("mb_per_s") }));
process.exit(per_client.every((c) => c.messages > 0) ? 0 : 1);
