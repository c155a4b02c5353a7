// REST API of `autocolor serve` on a real loopback port (docs/api.md), started from the labelled baseline
// (`--baseline`) so that colors are known from the first frame; learning_test.mjs covers autonomous learning.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";

import { eventually, json, startDaemon } from "./daemon_process.mjs";

let daemon;
before(async () => { daemon = await startDaemon({ args: ["--baseline"] }); });
after(async () => { await daemon?.stop(); });

const get = (path) => fetch(daemon.base + path);
const post = (path, body) => fetch(daemon.base + path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });

test("status reports the simulated source running at the camera's rate from the baseline map", async () => {
  const status = await eventually(async () => {
    const s = await json(await get("/api/v1/status"));
    return s.frame > 60 && s.frame_rate_hz > 0 ? s : null;
  }, { what: "60 frames" });
  assert.equal(status.source, "simulated");
  assert.equal(status.state, "running");
  // Paced to 30 Hz × speed 1: never faster (a loaded machine may render slower).
  assert.ok(status.frame_rate_hz > 0 && status.frame_rate_hz < 33, `at most 30 Hz × speed 1, got ${status.frame_rate_hz}`);
  assert.match(status.color_map_origin, /baseline map from simulator labels/);
  assert.deepEqual(status.lighting, { lux: 1000, cct_k: 3500 });
  assert.ok(status.current_illumination && status.current_illumination.id >= 1);
  assert.ok(status.true_pose && Number.isFinite(status.true_pose.x_mm));
  assert.equal(status.stream_port, daemon.wsPort);
});

test("status carries the particle filter's estimate with its spread, near the true pose", async () => {
  const status = await eventually(async () => {
    const s = await json(await get("/api/v1/status"));
    return s.frame > 90 && s.pose_estimate ? s : null;
  }, { what: "90 frames with an estimate" });
  const { pose_estimate: estimate, true_pose: truth } = status;
  for (const key of ["sd_x_mm", "sd_y_mm", "sd_theta_rad"]) assert.ok(estimate[key] > 0, `${key} positive`);
  assert.equal(estimate.covariance.length, 3);
  assert.ok(Math.abs(estimate.covariance[0][0] - estimate.sd_x_mm ** 2) < 1e-6 * estimate.covariance[0][0]);
  const error = Math.hypot(estimate.x_mm - truth.x_mm, estimate.y_mm - truth.y_mm);
  assert.ok(error < 500, `estimate within 500 mm of the true pose, off by ${error.toFixed(0)} mm`);
  assert.ok(status.stage_ms.vision_localization > 0, "the localizing step is timed");
});

test("the baseline illumination is listed, in use, with a model for every field color it saw", async () => {
  // Minor revisions of the baseline (learned_how minor_revision) may join it if the adapter revised its map.
  const illuminations = (await json(await get("/api/v1/illuminations"))).illuminations.filter((i) => i.learned_how !== "minor_revision");
  assert.equal(illuminations.length, 1);
  const [baseline] = illuminations;
  assert.equal(baseline.in_use, true);
  assert.equal(baseline.learned_how, "labelled");
  assert.equal(baseline.histograms, 30);
  assert.ok(baseline.upper_bound > baseline.average_distances.mean);
  const labels = baseline.colors.map((c) => c.label);
  for (const color of ["green", "white", "pink", "yellow", "blue"]) assert.ok(labels.includes(color), `${color} in ${labels}`);
  const one = await json(await get(`/api/v1/illuminations/${baseline.id}`));
  assert.equal(one.name, baseline.name);
});

test("unknown ids and routes answer 404 with the error shape", async () => {
  for (const path of ["/api/v1/illuminations/999", "/api/v1/illuminations/abc", "/api/v1/jobs/77", "/api/v1/nothing"]) {
    const response = await get(path);
    assert.equal(response.status, 404, path);
    const body = await json(response);
    assert.equal(typeof body.error.code, "string");
    assert.equal(typeof body.error.message, "string");
  }
});

test("the color map slice is a PNG of 2^bits square; bad axis or index is 400", async () => {
  const response = await get("/api/v1/colormap/slice?axis=y&index=64");
  assert.equal(response.status, 200);
  assert.equal(response.headers.get("content-type"), "image/png");
  const bytes = new Uint8Array(await response.arrayBuffer());
  assert.deepEqual([...bytes.slice(1, 4)], [0x50, 0x4e, 0x47]);
  const width = new DataView(bytes.buffer).getUint32(16), height = new DataView(bytes.buffer).getUint32(20);
  assert.equal(width, 128);
  assert.equal(height, 128);
  assert.equal((await get("/api/v1/colormap/slice?axis=q&index=1")).status, 400);
  assert.equal((await get("/api/v1/colormap/slice?axis=cb&index=128")).status, 400);
  assert.equal((await get("/api/v1/colormap/slice?axis=cr&index=-1")).status, 400);
});

test("events since a sequence return only newer ones", async () => {
  const all = await json(await get("/api/v1/events?since=0"));
  assert.ok(all.events.some((e) => /started with baseline map from simulator labels/.test(e.message)));
  const newer = await json(await get(`/api/v1/events?since=${all.last_sequence}`));
  assert.ok(newer.events.every((e) => e.sequence > all.last_sequence));
  assert.equal((await get("/api/v1/events?since=-3")).status, 400);
});

test("a lighting step reaches the simulator and is logged", async () => {
  // A small step: the light stays within the baseline's range, so the adapter does not set out to learn a new one.
  const response = await post("/api/v1/lighting", { lux: 900, cct: 3450, mode: "step" });
  assert.equal(response.status, 202);
  await eventually(async () => (await json(await get("/api/v1/status"))).lighting.lux === 900, { what: "900 lux" });
  const { events } = await json(await get("/api/v1/events?since=0"));
  assert.ok(events.some((e) => /lighting → 900 lux, 3450 K/.test(e.message)));
});

test("learn refuses bad input before starting a job", async () => {
  const expect = async (response, status, code) => {
    assert.equal(response.status, status);
    assert.equal((await json(response)).error.code, code);
  };
  await expect(await post("/api/v1/learn", { name: "" }), 400, "invalid_request");
  await expect(await post("/api/v1/learn", { name: "x".repeat(201) }), 400, "invalid_request");
  await expect(await post("/api/v1/learn", { name: "ok", speed: 3 }), 400, "invalid_request");
  const { illuminations } = await json(await get("/api/v1/illuminations"));
  await expect(await post("/api/v1/learn", { name: illuminations[0].name }), 409, "duplicate_name");
  assert.deepEqual((await json(await get("/api/v1/jobs"))).jobs, [], "no job was started");
});

test("a stored illumination is put in use by hand; an unknown one is 404", async () => {
  // A second illumination: the baseline exported and imported under another name.
  const baseline = (await json(await get("/api/v1/illuminations"))).illuminations.find((i) => i.learned_how === "labelled");
  const document = JSON.parse(await (await get(`/api/v1/illuminations/${baseline.id}/export`)).text());
  document.illuminations[0].name = "hand copy";
  const imported = await fetch(daemon.base + "/api/v1/illuminations/import", { method: "POST", body: JSON.stringify(document) });
  assert.equal(imported.status, 201);
  const { illuminations } = await json(await get("/api/v1/illuminations"));
  const other = illuminations.find((i) => i.name === "hand copy");
  assert.equal(other.in_use, false);
  const response = await post(`/api/v1/illuminations/${other.id}/use`, {});
  assert.equal(response.status, 202);
  assert.deepEqual((await json(response)).illumination, { id: other.id, name: other.name });
  // The loop applies it before its next frame and says so (its own test may later switch away if the light differs).
  const switched = await eventually(async () => {
    const { events } = await json(await get("/api/v1/events"));
    return events.find((e) => e.message === `using illumination '${other.name}': chosen by hand over REST`);
  }, { what: "the hand switch in the event log" });
  // The event is logged before the frame that shows the switch is published, so until a later frame the status
  // still shows the baseline: waiting for the baseline below would pass at once, and the switch to the copy
  // would show afterwards, until the switch back lands (the next test would then delete a copy it saw in use).
  await eventually(async () => (await json(await get("/api/v1/status"))).robot_time_s > switched.robot_time_s,
                   { what: "a frame after the hand switch" });
  assert.equal((await post("/api/v1/illuminations/999/use", {})).status, 404);
  // Back to the baseline (the copy has the same statistics, so the adapter's test keeps either).
  const original = baseline;
  assert.equal((await post(`/api/v1/illuminations/${original.id}/use`, {})).status, 202);
  await eventually(async () => (await json(await get("/api/v1/status"))).current_illumination?.id === original.id,
                   { what: "the original illumination back in use" });
});

test("export, import under a new name, delete; the one in use cannot be deleted", async () => {
  const { illuminations } = await json(await get("/api/v1/illuminations"));
  const inUse = illuminations.find((i) => i.in_use);
  const other = illuminations.find((i) => i.name === "hand copy");
  const exported = await (await get(`/api/v1/illuminations/${other.id}/export`)).text();
  const document = JSON.parse(exported);
  assert.equal(document.format, "autocolor-illuminations");
  const duplicate = await fetch(daemon.base + "/api/v1/illuminations/import", { method: "POST", body: exported });
  assert.ok(duplicate.status === 400 || duplicate.status === 409, `duplicate name refused, got ${duplicate.status}`);
  document.illuminations[0].name = "imported copy";
  const imported = await fetch(daemon.base + "/api/v1/illuminations/import", { method: "POST", body: JSON.stringify(document) });
  assert.equal(imported.status, 201, await imported.clone().text());
  const [copy] = (await json(imported)).imported;
  assert.equal(copy.name, "imported copy");
  assert.equal(copy.learned_how, "imported");
  assert.equal((await fetch(`${daemon.base}/api/v1/illuminations/${inUse.id}`, { method: "DELETE" })).status, 409);
  assert.equal((await fetch(`${daemon.base}/api/v1/illuminations/${copy.id}`, { method: "DELETE" })).status, 204);
  assert.equal((await get(`/api/v1/illuminations/${copy.id}`)).status, 404);
});

test("metrics are Prometheus text with the loop, stages, decisions and clients", async () => {
  const response = await get("/metrics");
  assert.equal(response.status, 200);
  const text = await response.text();
  for (const name of ["autocolor_loop_frames_total", "autocolor_loop_rate_hz", 'autocolor_stage_seconds_sum{stage="vision_localization"}',
                      'autocolor_illumination_decisions_total{decision="stay"}', "autocolor_stream_clients"]) {
    assert.ok(text.includes(name), name);
  }
  const frames = Number(text.match(/^autocolor_loop_frames_total (\d+)/m)[1]);
  assert.ok(frames > 0);
});

test("the dashboard and uPlot are served", async () => {
  const index = await get("/");
  assert.equal(index.status, 200);
  assert.match(await index.text(), /autocolor/);
  const uplot = await get("/vendor/uplot/uPlot.esm.js");
  assert.equal(uplot.status, 200);
});
