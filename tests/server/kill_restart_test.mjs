// kill -9 at any moment, then restart: the database passes PRAGMA integrity_check and every illumination
// stored before is there, none half-written. The robot learns its first illumination itself (an empty store),
// then is killed during a second learning session.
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

test("SIGKILL during learning and event writes, then restart", { timeout: 280000 }, async () => {
  const db = path.join(temporaryFolder(), "store.sqlite");
  const args = ["--speed", "20"];
  let daemon = await startDaemon({ db, args });
  const [first] = (await json(await fetch(`${daemon.base}/api/v1/jobs`))).jobs;
  const done = await eventually(async () => {
    const job = await json(await fetch(`${daemon.base}/api/v1/jobs/${first.id}`));
    return job.state === "running" ? null : job;
  }, { timeoutMs: 150000, what: "the first learn job" });
  assert.equal(done.state, "succeeded", done.result);
  const stored = (await illuminations(daemon)).map((i) => i.name).sort();
  assert.ok(stored.length >= 1);

  // Kill while a second job runs and lighting events are being written.
  await learn(daemon, "killed while learning");
  for (let i = 0; i < 5; i++) await fetch(`${daemon.base}/api/v1/lighting`, { method: "POST", body: JSON.stringify({ lux: 900 + i, cct: 3500 }) });
  await sleep(150 + Math.floor(Math.random() * 400));
  const result = await daemon.stop("SIGKILL");
  assert.equal(result.signal, "SIGKILL");

  assert.equal(execFileSync("sqlite3", [db, "PRAGMA integrity_check;"]).toString().trim(), "ok");

  daemon = await startDaemon({ db, args });
  try {
    const after = await illuminations(daemon);
    const names = after.map((i) => i.name);
    for (const name of stored) assert.ok(names.includes(name), `${name} survived`);
    for (const entry of after) {
      assert.ok(entry.histograms >= 3, `${entry.name} has its statistics`);
      assert.ok(entry.colors.length >= 1, `${entry.name} has its color models`);
    }
    const status = await eventually(async () => {
      const s = await json(await fetch(`${daemon.base}/api/v1/status`));
      return s.current_illumination ? s : null;
    }, { what: "a stored illumination in use" });
    assert.match(status.color_map_origin, /(map learned autonomously|map revised after a minor change) \(stored\)/);
  } finally {
    const stop = await daemon.stop("SIGTERM");
    assert.equal(stop.code, 0, "a clean stop on SIGTERM");
  }
  assert.equal(execFileSync("sqlite3", [db, "PRAGMA integrity_check;"]).toString().trim(), "ok");
});
