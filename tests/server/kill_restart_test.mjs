// kill -9 at any moment, then restart: the database passes PRAGMA integrity_check and every illumination
// stored before is there, none half-written.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import path from "node:path";
import { test } from "node:test";

import { eventually, json, sleep, startDaemon, temporaryFolder } from "./daemon_process.mjs";

const illuminations = async (daemon) => (await json(await fetch(`${daemon.base}/api/v1/illuminations`))).illuminations;

async function learn(daemon, name) {
  const response = await fetch(`${daemon.base}/api/v1/learn`, { method: "POST", body: JSON.stringify({ name }) });
  assert.equal(response.status, 202);
  return (await json(response)).job;
}

test("SIGKILL during learning and event writes, then restart", { timeout: 240000 }, async () => {
  const db = path.join(temporaryFolder(), "store.sqlite");
  let daemon = await startDaemon({ db });
  const job = await learn(daemon, "before the kill");
  await eventually(async () => (await json(await fetch(`${daemon.base}/api/v1/jobs/${job.id}`))).state === "succeeded",
                   { timeoutMs: 90000, what: "the first learn job" });
  const stored = (await illuminations(daemon)).map((i) => i.name).sort();
  assert.equal(stored.length, 2);

  // Kill while a second job runs and lighting events are being written.
  await learn(daemon, "killed while learning");
  for (let i = 0; i < 5; i++) await fetch(`${daemon.base}/api/v1/lighting`, { method: "POST", body: JSON.stringify({ lux: 900 + i, cct: 3500 }) });
  await sleep(150 + Math.floor(Math.random() * 400));
  const result = await daemon.stop("SIGKILL");
  assert.equal(result.signal, "SIGKILL");

  assert.equal(execFileSync("sqlite3", [db, "PRAGMA integrity_check;"]).toString().trim(), "ok");

  daemon = await startDaemon({ db });
  try {
    const after = await illuminations(daemon);
    const names = after.map((i) => i.name);
    for (const name of stored) assert.ok(names.includes(name), `${name} survived`);
    for (const entry of after) assert.equal(entry.histograms, 30, `${entry.name} is whole`);
    const status = await json(await fetch(`${daemon.base}/api/v1/status`));
    assert.match(status.color_map_origin, /baseline map from simulator labels \(stored/);
  } finally {
    const stop = await daemon.stop("SIGTERM");
    assert.equal(stop.code, 0, "a clean stop on SIGTERM");
  }
  assert.equal(execFileSync("sqlite3", [db, "PRAGMA integrity_check;"]).toString().trim(), "ok");
});
