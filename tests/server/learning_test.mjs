// Autonomous learning in the daemon (Algorithm 2, docs/daemon.md): on an empty store the simulated robot starts
// with no color knowledge and a learn job; the session's plan streams on /planning/path, each step is an event,
// the result is stored as an autonomous illumination and used; POST /api/v1/learn runs another session as a job;
// what was learned is there after a restart, and no new session starts then.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import path from "node:path";
import { test } from "node:test";

import { bin, eventually, json, requireFromWeb, startDaemon, temporaryFolder, webDir } from "./daemon_process.mjs";

const { FoxgloveClient } = requireFromWeb("@foxglove/ws-protocol");
const WebSocket = requireFromWeb("ws");

const SPEED = ["--speed", "20"];
const get = async (daemon, route) => json(await fetch(daemon.base + route));

// Polls a job to its end, checking that its progress never falls; returns the finished job.
async function finished(daemon, id, timeoutMs = 150000) {
  let last = 0;
  return eventually(async () => {
    const job = await get(daemon, `/api/v1/jobs/${id}`);
    assert.ok(job.progress >= last, `progress never falls (${last} → ${job.progress})`);
    last = job.progress;
    return job.state === "succeeded" || job.state === "failed" ? job : null;
  }, { timeoutMs, intervalMs: 50, what: `learn job ${id}` });
}

// The latest message on /planning/path.
async function plannedPath(daemon) {
  const client = new FoxgloveClient({ ws: new WebSocket(`ws://127.0.0.1:${daemon.wsPort}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  const channels = new Map();
  let latest = null;
  client.on("advertise", (list) => list.forEach((c) => channels.set(c.topic, c)));
  client.on("message", ({ data }) => (latest = JSON.parse(new TextDecoder().decode(data))));
  try {
    await eventually(() => channels.has("/planning/path"), { what: "advertise" });
    client.subscribe(channels.get("/planning/path").id);
    return await eventually(() => latest, { what: "a /planning/path message" });
  } finally {
    client.close();
  }
}

test("an empty store: the robot learns its colors by itself, stores them, and keeps them over a restart", { timeout: 280000 }, async () => {
  const db = path.join(temporaryFolder(), "store.sqlite");
  let daemon = await startDaemon({ db, args: SPEED });
  try {
    assert.match(daemon.output(), /learning\s+autonomous/);
    const { jobs } = await get(daemon, "/api/v1/jobs");
    assert.equal(jobs.length, 1, "a learn job from the start");
    assert.equal(jobs[0].kind, "learn");
    assert.match(jobs[0].description, /no color knowledge yet: a learning session \(Algorithm 2\)/);
    const early = await get(daemon, "/api/v1/status");
    assert.ok(early.current_illumination === null, "no illumination in use before learning");

    const job = await finished(daemon, jobs[0].id);
    assert.equal(job.state, "succeeded", job.result);
    assert.equal(job.progress, 1);
    assert.match(job.result, /stored and in use; learned green/);

    const { illuminations } = await get(daemon, "/api/v1/illuminations");
    const learned = illuminations.find((i) => i.learned_how === "autonomous");
    assert.ok(learned, "an autonomous illumination is stored");
    assert.ok(learned.histograms >= 3, "with the session's (r, g) histograms");
    assert.ok(learned.colors.some((c) => c.label === "green"), "green is learned by scanning");
    const status = await eventually(async () => {
      const s = await get(daemon, "/api/v1/status");
      return s.current_illumination?.id === learned.id ? s : null;
    }, { what: "the learned illumination in use" });
    assert.match(status.color_map_origin, /map learned autonomously/);

    // The session's steps and plan are events (and so stored).
    const { events } = await get(daemon, "/api/v1/events?since=0");
    const sources = events.map((e) => e.source);
    assert.ok(sources.includes("learning.plan"), "the plan is an event");
    assert.equal(sources.filter((s) => s === "learning.step").length, 5, "green, white and three planned steps");
    assert.ok(sources.includes("learning.stored"));
    // Before learning, the camera measured its lens's falloff (the simulated ERS-7's green falls to 0.42 at the corners).
    const camera = events.find((e) => e.source === "camera");
    assert.ok(camera, "the camera calibration is an event");
    assert.match(camera.message, /vignetting calibrated at the start pose: corner gain r [0-9.]+, g 0\.4[0-4]\d, b 0\.7\d/);
    const plan = events.find((e) => e.source === "learning.plan");
    assert.match(plan.message, /structure-derived plan \(no trained planner models/);

    // The planned path: the start pose and the three targets, in metres.
    const path = await plannedPath(daemon);
    assert.equal(path.poses.length, 4);
    for (const pose of path.poses) assert.ok(Math.abs(pose.position.x) < 3.5 && Math.abs(pose.position.y) < 2.5, "on the field");

    // A second session over REST, named.
    const response = await fetch(daemon.base + "/api/v1/learn", { method: "POST", body: JSON.stringify({ name: "asked for" }) });
    assert.equal(response.status, 202);
    const second = (await json(response)).job;
    assert.equal((await fetch(daemon.base + "/api/v1/learn", { method: "POST" })).status, 409, "one job at a time");
    const done = await finished(daemon, second.id);
    assert.equal(done.state, "succeeded", done.result);
    assert.match(done.result, /'asked for' \(id \d+\) stored and in use/);
    await eventually(async () => (await get(daemon, "/api/v1/illuminations")).illuminations.find((i) => i.name === "asked for" && i.in_use),
                     { what: "the second learned illumination in use" });
  } finally {
    await daemon.stop();
  }

  daemon = await startDaemon({ db, args: SPEED });
  try {
    const { illuminations } = await get(daemon, "/api/v1/illuminations");
    const names = illuminations.map((i) => i.name);
    assert.ok(names.includes("asked for"), `the learned illuminations survive (${names})`);
    assert.equal(illuminations.filter((i) => i.learned_how === "autonomous").length, 2);
    assert.deepEqual((await get(daemon, "/api/v1/jobs")).jobs, [], "colors known: no learning at the start");
    await eventually(async () => (await get(daemon, "/api/v1/status")).current_illumination !== null, { what: "a stored map in use" });
    // The stored maps were learned through the first start's lens correction: the restart corrects frames with it.
    const { events } = await get(daemon, "/api/v1/events?since=0");
    assert.ok(events.some((e) => e.source === "camera" && /lens correction in use: corner gain r [0-9.]+ \((measured|green's)\), g 0\.4[0-4]\d \(measured\), b [0-9.]+ \((measured|green's)\) \(stored/.test(e.message)),
              "the stored lens calibration is in use after the restart");
  } finally {
    await daemon.stop();
  }
});

test("minor revisions of the map in use are stored, one per illumination, and are there after a restart", { timeout: 280000 }, async () => {
  const db = path.join(temporaryFolder(), "store.sqlite");
  // From the labelled map: the autonomously learned one is refitted on views of its colors from other sides and in
  // shade (the thirteenth session's review), and whether it then needs a minor update at all depends on where the
  // review looked: with 1c83e47's closing-look poses none came in 700 s of robot time after a dimming to 50% or to
  // 30%; with 208eaa6's, one after 18 s at 50%. The labelled map, trained under the start light only, takes one
  // within seconds.
  let daemon = await startDaemon({ db, args: [...SPEED, "--baseline"] });
  let revision;
  try {
    await eventually(async () => (await get(daemon, "/api/v1/status")).current_illumination !== null, { what: "the labelled map in use" });
    // A slow dimming the adapter follows with minor updates (Algorithm 1 lines 5-10).
    const { lighting } = await get(daemon, "/api/v1/status");
    const ramp = await fetch(daemon.base + "/api/v1/lighting", {
      method: "POST", body: JSON.stringify({ lux: lighting.lux * 0.5, cct: lighting.cct_k, mode: "ramp", duration_s: 60 }),
    });
    assert.equal(ramp.status, 202);
    revision = await eventually(async () => (await get(daemon, "/api/v1/illuminations")).illuminations.find((i) => i.learned_how === "minor_revision"),
                                { timeoutMs: 120000, what: "a stored minor revision" });
    const { events } = await get(daemon, "/api/v1/events?since=0");
    assert.ok(events.some((e) => e.source === "illumination.minor_update"), "each minor update is an event");
    const { illuminations } = await get(daemon, "/api/v1/illuminations");
    const roots = illuminations.filter((i) => i.learned_how !== "minor_revision").length;
    assert.ok(illuminations.length - roots <= roots, "at most one stored revision per illumination");
  } finally {
    await daemon.stop();
  }
  daemon = await startDaemon({ db, args: SPEED });
  try {
    const { illuminations } = await get(daemon, "/api/v1/illuminations");
    assert.ok(illuminations.some((i) => i.learned_how === "minor_revision"), "a minor revision survives the restart");
  } finally {
    await daemon.stop();
  }
});

test("on the simulated field without planner models the daemon trains them first, stores them and plans with them",
     { timeout: 280000 }, async () => {
  const db = path.join(temporaryFolder(), "store.sqlite");
  let daemon = await startDaemon({ db, args: [...SPEED, "--train-planner", "40", "--seed", "3"], timeoutMs: 120000 });
  try {
    assert.match(daemon.output(), /no planner models for scenario 'default' in the store: training them on the simulated field first \(40 moves/);
    assert.match(daemon.output(), /planned by the global planner \(models from training on the simulated field \(40 moves, seed 3\), stored\)/);
    const plan = await eventually(async () => (await get(daemon, "/api/v1/events?since=0")).events.find((e) => e.source === "learning.plan"),
                                  { what: "the session's plan" });
    assert.match(plan.message, /global planner/);
  } finally {
    await daemon.stop();
  }
  // Once per store: a restart finds them there and trains nothing.
  daemon = await startDaemon({ db, args: [...SPEED, "--train-planner", "40"] });
  try {
    assert.doesNotMatch(daemon.output(), /training them/);
    assert.match(daemon.output(), /planned by the global planner \(models from store .*scenario 'default'/);
  } finally {
    await daemon.stop();
  }
});

test("planner models put in the store by `plan train --db` plan the daemon's sessions", { timeout: 280000 }, async () => {
  const db = path.join(temporaryFolder(), "store.sqlite");
  const scenario = path.join(webDir, "..", "robot", "scenarios", "default.json");
  const trained = spawnSync(bin, ["plan", "train", "--scenario", scenario, "--moves", "40", "--seed", "3", "--db", db, "--json"],
                            { encoding: "utf8" });
  assert.equal(trained.status, 0, trained.stderr);
  assert.equal(JSON.parse(trained.stdout).store.scenario_key, "default");
  const daemon = await startDaemon({ db, args: SPEED });
  try {
    assert.match(daemon.output(), /planned by the global planner \(models from store .*scenario 'default'/);
    const plan = await eventually(async () => (await get(daemon, "/api/v1/events?since=0")).events.find((e) => e.source === "learning.plan"),
                                  { what: "the session's plan" });
    assert.match(plan.message, /global planner/);
  } finally {
    await daemon.stop();
  }
});
