// What streaming costs: the daemon's CPU time (from /proc/PID/stat) over a window with no stream clients,
// then over the same window with N clients subscribed to every channel; prints both as a share of one core.
//   node tests/server/perf/stream_cost.mjs [--clients 4] [--seconds 20]
import { readFileSync } from "node:fs";
import { parseArgs } from "node:util";

import { requireFromWeb, sleep, startDaemon } from "../daemon_process.mjs";

const WebSocket = requireFromWeb("ws");
const { values } = parseArgs({ options: { clients: { type: "string", default: "4" }, seconds: { type: "string", default: "20" } } });
const clients = Number(values.clients), seconds = Number(values.seconds);
const ticksPerSecond = 100;  // USER_HZ on Linux

const daemon = await startDaemon();
const pid = daemon.child.pid;
const cpuSeconds = () => {
  const fields = readFileSync(`/proc/${pid}/stat`, "utf8").split(") ")[1].split(" ");
  return (Number(fields[11]) + Number(fields[12])) / ticksPerSecond;  // utime + stime
};
async function measure() {
  const cpu0 = cpuSeconds(), t0 = performance.now();
  await sleep(seconds * 1000);
  return (cpuSeconds() - cpu0) / ((performance.now() - t0) / 1000);
}

await sleep(3000);
const idle = await measure();
let received = 0, bytes = 0;
const sockets = await Promise.all(Array.from({ length: clients }, () => new Promise((resolve) => {
  const ws = new WebSocket(`ws://127.0.0.1:${daemon.wsPort}/`, ["foxglove.websocket.v1"]);
  ws.on("message", (data, binary) => {
    if (binary) { received += 1; bytes += data.length; return; }
    const message = JSON.parse(data.toString());
    if (message.op === "advertise") {
      ws.send(JSON.stringify({ op: "subscribe", subscriptions: message.channels.map((c, i) => ({ id: i, channelId: c.id })) }));
      resolve(ws);
    }
  });
})));
await sleep(1000);
received = 0; bytes = 0;
const streaming = await measure();
const metrics = await (await fetch(`${daemon.base}/metrics`)).text();
const rate = Number(metrics.match(/^autocolor_loop_rate_hz (\S+)/m)[1]);
sockets.forEach((ws) => ws.close());
await daemon.stop();
console.log(JSON.stringify({
  clients, seconds, loop_rate_hz: rate,
  cpu_cores_without_clients: +idle.toFixed(3), cpu_cores_with_clients: +streaming.toFixed(3),
  streaming_cost_cores: +(streaming - idle).toFixed(3),
  messages_per_s: +(received / seconds).toFixed(0), megabytes_per_s: +(bytes / seconds / 1e6).toFixed(2),
}));
