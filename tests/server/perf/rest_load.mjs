// Load generator: GET /api/v1/status at a fixed rate (default 200/s) for a bounded time over loopback, then
// prints latency percentiles as JSON. Requests are started on schedule (open loop), so a slow server shows
// up as latency rather than as a lower rate.
//   node tests/server/perf/rest_load.mjs [--rate 200] [--seconds 15] [--port PORT]   (no --port: starts a daemon)
import http from "node:http";
import { parseArgs } from "node:util";

import { startDaemon } from "../daemon_process.mjs";

const { values } = parseArgs({ options: { rate: { type: "string", default: "200" }, seconds: { type: "string", default: "15" }, port: { type: "string" } } });
const rate = Number(values.rate), seconds = Number(values.seconds);
const daemon = values.port ? null : await startDaemon();
const port = values.port ? Number(values.port) : daemon.httpPort;
const agent = new http.Agent({ keepAlive: true, maxSockets: 64 });

function request() {
  return new Promise((resolve) => {
    const start = process.hrtime.bigint();
    http.get({ host: "127.0.0.1", port, path: "/api/v1/status", agent }, (response) => {
      response.resume();
      response.on("end", () => resolve({ ok: response.statusCode === 200, ms: Number(process.hrtime.bigint() - start) / 1e6 }));
    }).on("error", () => resolve({ ok: false, ms: Number(process.hrtime.bigint() - start) / 1e6 }));
  });
}

await new Promise((r) => setTimeout(r, 2000));  // let the loop settle
const pending = [];
const total = Math.round(rate * seconds);
const begin = performance.now();
for (let i = 0; i < total; i++) {
  const due = begin + (i * 1000) / rate;
  const wait = due - performance.now();
  if (wait > 0) await new Promise((r) => setTimeout(r, wait));
  pending.push(request());
}
const results = await Promise.all(pending);
const elapsed = (performance.now() - begin) / 1000;
const latencies = results.map((r) => r.ms).sort((a, b) => a - b);
const pick = (q) => latencies[Math.min(latencies.length - 1, Math.floor(q * latencies.length))];
console.log(JSON.stringify({
  requests: total, failed: results.filter((r) => !r.ok).length, achieved_rate: +(total / elapsed).toFixed(1),
  p50_ms: +pick(0.5).toFixed(2), p90_ms: +pick(0.9).toFixed(2), p99_ms: +pick(0.99).toFixed(2), max_ms: +latencies.at(-1).toFixed(2),
}));
agent.destroy();
await daemon?.stop();
