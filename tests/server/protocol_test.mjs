// The live stream speaks the Foxglove WebSocket protocol: @foxglove/ws-protocol's reference client
// connects, reads serverInfo and advertise, subscribes, decodes our messages and unsubscribes.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";

import { eventually, json, requireFromWeb, sleep, startDaemon } from "./daemon_process.mjs";

const { FoxgloveClient } = requireFromWeb("@foxglove/ws-protocol");
const WebSocket = requireFromWeb("ws");

let daemon;
before(async () => { daemon = await startDaemon({ args: ["--baseline"] }); });
after(async () => { await daemon?.stop(); });

function connect() {
  const client = new FoxgloveClient({ ws: new WebSocket(`ws://127.0.0.1:${daemon.wsPort}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  const state = { serverInfo: null, channels: new Map(), messages: new Map(), statuses: [] };
  client.on("serverInfo", (info) => (state.serverInfo = info));
  client.on("advertise", (channels) => channels.forEach((c) => state.channels.set(c.topic, c)));
  client.on("status", (status) => state.statuses.push(status));
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const list = state.messages.get(subscriptionId) ?? [];
    list.push({ timestamp, payload: JSON.parse(new TextDecoder().decode(data)) });
    state.messages.set(subscriptionId, list);
  });
  return { client, state };
}

const TOPICS = {
  "/camera/image": "foxglove.CompressedImage",
  "/camera/segmentation": "foxglove.CompressedImage",
  "/vision/detections": "foxglove.ImageAnnotations",
  "/localization/pose": "foxglove.PoseInFrame",
  "/localization/particles": "foxglove.PosesInFrame",
  "/planning/path": "foxglove.PosesInFrame",
  "/illumination/js_distance": "autocolor.IlluminationTest",
  "/events": "foxglove.Log",
};

test("serverInfo and advertise describe every channel with a JSON schema", async () => {
  const { client, state } = connect();
  try {
    await eventually(() => state.serverInfo && state.channels.size > 0, { what: "serverInfo and advertise" });
    assert.equal(state.serverInfo.name, "autocolor");
    for (const [topic, schemaName] of Object.entries(TOPICS)) {
      const channel = state.channels.get(topic);
      assert.ok(channel, `${topic} advertised`);
      assert.equal(channel.encoding, "json");
      assert.equal(channel.schemaName, schemaName);
      assert.equal(channel.schemaEncoding, "jsonschema");
      assert.equal(JSON.parse(channel.schema).type, "object");
    }
  } finally {
    client.close();
  }
});

test("subscribed channels deliver decodable messages with nanosecond timestamps; unsubscribe stops them", async () => {
  const { client, state } = connect();
  try {
    await eventually(() => state.channels.size > 0, { what: "advertise" });
    const image = client.subscribe(state.channels.get("/camera/image").id);
    const segmentation = client.subscribe(state.channels.get("/camera/segmentation").id);
    const distances = client.subscribe(state.channels.get("/illumination/js_distance").id);
    const events = client.subscribe(state.channels.get("/events").id);
    const truth = client.subscribe(state.channels.get("/simulation/true_pose").id);
    await eventually(() => (state.messages.get(image)?.length ?? 0) >= 10 && (state.messages.get(distances)?.length ?? 0) >= 2,
                     { what: "10 images and 2 illumination tests" });

    const frame = state.messages.get(image).at(-1);
    assert.equal(frame.payload.format, "jpeg");
    const jpeg = Buffer.from(frame.payload.data, "base64");
    assert.deepEqual([...jpeg.subarray(0, 2)], [0xff, 0xd8]);
    const nowNs = BigInt(Date.now()) * 1000000n;
    assert.ok(frame.timestamp > nowNs - 10n * 1000000000n && frame.timestamp <= nowNs + 1000000000n, "timestamps are wall-clock ns");
    assert.equal(BigInt(frame.payload.timestamp.sec) * 1000000000n + BigInt(frame.payload.timestamp.nsec), frame.timestamp);
    const images = state.messages.get(image).map((m) => m.payload.data);
    assert.ok(new Set(images).size > 1, "the image changes");

    const png = Buffer.from(state.messages.get(segmentation).at(-1).payload.data, "base64");
    assert.equal(png.subarray(1, 4).toString(), "PNG");

    const test0 = state.messages.get(distances).at(-1).payload;
    assert.ok(test0.distances.length >= 1);
    const current = test0.distances.find((d) => d.illumination_id === test0.current);
    assert.ok(current.within_range, "under the baseline's own light the frame is within its 95% range");
    assert.ok(current.average_distance > 0 && current.average_distance < current.upper_bound);
    const times = state.messages.get(distances).map((m) => m.payload.robot_time_s);
    assert.ok(times.every((t, i) => i === 0 || t - times[i - 1] >= 0.49), "tested every 0.5 s of robot time");

    const pose = state.messages.get(truth).at(-1).payload.pose;
    assert.ok(Math.abs(pose.orientation.z ** 2 + pose.orientation.w ** 2 - 1) < 1e-9);

    await fetch(`${daemon.base}/api/v1/lighting`, { method: "POST", body: JSON.stringify({ lux: 700, cct: 3200 }) });
    const log = await eventually(() => state.messages.get(events)?.find((m) => /lighting → 700 lux/.test(m.payload.message)),
                                 { what: "the lighting event on /events" });
    assert.equal(log.payload.level, 2);
    assert.equal(log.payload.name, "loop");

    client.unsubscribe(image);
    await sleep(300);
    const count = state.messages.get(image).length;
    await sleep(700);
    assert.equal(state.messages.get(image).length, count, "no messages after unsubscribe");
  } finally {
    client.close();
  }
});

test("detections, the pose estimate with its covariance and the particles come from the localizing loop", async () => {
  const { client, state } = connect();
  try {
    await eventually(() => state.channels.size > 0, { what: "advertise" });
    const detections = client.subscribe(state.channels.get("/vision/detections").id);
    const estimate = client.subscribe(state.channels.get("/localization/pose").id);
    const particles = client.subscribe(state.channels.get("/localization/particles").id);
    const truth = client.subscribe(state.channels.get("/simulation/true_pose").id);
    // The head sweeps over the field: within a few seconds some frame sees a beacon or a goal.
    const seen = await eventually(() => state.messages.get(detections)?.find((m) => m.payload.points.length > 0),
                                  { what: "a frame with a detection box", timeoutMs: 30000 });
    const box = seen.payload.points[0];
    assert.equal(box.type, 2, "a LINE_LOOP");
    assert.equal(box.points.length, 4);
    assert.ok(box.points.every((p) => p.x >= 0 && p.x <= 208 && p.y >= 0 && p.y <= 160), "inside the 208 × 160 frame");
    assert.equal(seen.payload.texts.length, seen.payload.points.length);
    assert.match(seen.payload.texts[0].text, /^(beacon|goal|ball)/);

    await eventually(() => (state.messages.get(particles)?.length ?? 0) > 0 && (state.messages.get(truth)?.length ?? 0) > 0,
                     { what: "particles and the true pose" });
    const cloud = state.messages.get(particles).at(-1).payload.poses;
    assert.ok(cloud.length > 10 && cloud.length <= 200, `a subsample of at most 200 particles, got ${cloud.length}`);
    const last = state.messages.get(estimate).at(-1).payload;
    assert.equal(last.covariance.length, 9);
    assert.ok(last.covariance[0] > 0 && last.covariance[4] > 0 && last.covariance[8] > 0, "positive variances");
    assert.ok(Math.abs(last.covariance[1] - last.covariance[3]) < 1e-12, "symmetric");
    // The filter started at the scenario's start pose and keeps the robot within half a metre (metres here).
    const t = state.messages.get(truth).at(-1).payload.pose.position;
    const error = Math.hypot(last.pose.position.x - t.x, last.pose.position.y - t.y);
    assert.ok(error < 0.5, `estimate within 0.5 m of the true pose, off by ${error.toFixed(3)} m`);
  } finally {
    client.close();
  }
});

test("bad client messages get a status, not a disconnect", async () => {
  {
    const raw = new WebSocket(`ws://127.0.0.1:${daemon.wsPort}/`, ["foxglove.websocket.v1"]);
    const statuses = [];
    raw.on("message", (data, binary) => { if (!binary) { const m = JSON.parse(data.toString()); if (m.op === "status") statuses.push(m); } });
    await new Promise((resolve) => raw.once("open", resolve));
    raw.send("this is not json");
    raw.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 999 }] }));
    raw.send(JSON.stringify({ op: "fly" }));
    await eventually(() => statuses.length >= 3, { what: "three status messages" });
    assert.equal(statuses[0].level, 2);
    assert.equal(raw.readyState, WebSocket.OPEN);
    raw.close();
  }
});

test("a client that stops reading is dropped frames, and the loop keeps its rate", async () => {
  const rateBefore = (await json(await fetch(`${daemon.base}/api/v1/status`))).frame_rate_hz;
  const raw = new WebSocket(`ws://127.0.0.1:${daemon.wsPort}/`, ["foxglove.websocket.v1"]);
  const channels = await new Promise((resolve) => raw.on("message", (data, binary) => {
    if (binary) return;
    const m = JSON.parse(data.toString());
    if (m.op === "advertise") resolve(m.channels);
  }));
  raw.send(JSON.stringify({ op: "subscribe", subscriptions: channels.map((c, i) => ({ id: i, channelId: c.id })) }));
  await sleep(200);
  raw._socket.pause();  // stop reading: the server's send buffer for this client fills up
  const dropped = await eventually(async () => {
    const text = await (await fetch(`${daemon.base}/metrics`)).text();
    const n = Number(text.match(/^autocolor_stream_messages_dropped_total (\d+)/m)[1]);
    return n > 0 ? n : null;
  }, { timeoutMs: 30000, what: "dropped messages" });
  assert.ok(dropped > 0);
  const status = await json(await fetch(`${daemon.base}/api/v1/status`));
  assert.ok(status.frame_rate_hz > 0.6 * rateBefore, `loop rate ${status.frame_rate_hz} with a stalled client, ${rateBefore} before`);
  raw.terminate();
});
