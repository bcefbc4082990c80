// SPDX-License-Identifier: MIT
// Waits until something listens at a ws:// URL's host and port (a bridge that starts with
// its run), for at most `seconds`; returns whether it does.
import { connect } from "node:net";

export async function waitForServer(url, seconds) {
  const { hostname, port } = new URL(url);
  const deadline = performance.now() + seconds * 1000;
  for (;;) {
    const up = await new Promise((resolve) => {
      const socket = connect({ host: hostname, port: Number(port) }, () => { socket.destroy(); resolve(true); });
      socket.on("error", () => resolve(false));
    });
    if (up || performance.now() > deadline) return up;
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}
