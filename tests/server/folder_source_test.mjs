// `autocolor serve --source folder`: a folder of PNG frames this test writes, replayed end to end through the
// loop (frames counted, the particle filter held at the fixed camera's pose, the end of the recording reported),
// and the clear refusals of a bad folder or pose.
import assert from "node:assert/strict";
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { test } from "node:test";
import { crc32, deflateSync } from "node:zlib";

import { eventually, json, runToFailure, startDaemon, temporaryFolder } from "./daemon_process.mjs";

const WIDTH = 208, HEIGHT = 160, FRAMES = 24, FPS = 10;

// An 8-bit RGB PNG: one IDAT of unfiltered rows.
function png(width, height, pixel) {
  const chunk = (type, data) => {
    const length = Buffer.alloc(4);
    length.writeUInt32BE(data.length);
    const body = Buffer.concat([Buffer.from(type, "ascii"), data]);
    const crc = Buffer.alloc(4);
    crc.writeUInt32BE(crc32(body));
    return Buffer.concat([length, body, crc]);
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 2, 0, 0, 0], 8);  // bit depth 8, color type RGB
  const rows = Buffer.alloc(height * (1 + 3 * width));
  for (let y = 0; y < height; ++y) {
    for (let x = 0; x < width; ++x) rows.set(pixel(x, y), y * (1 + 3 * width) + 1 + 3 * x);
  }
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk("IHDR", header),
                        chunk("IDAT", deflateSync(rows)), chunk("IEND", Buffer.alloc(0))]);
}

// Green carpet below a band of wall whose brightness changes from frame to frame.
function writeRecording() {
  const folder = temporaryFolder();
  const images = path.join(folder, "recording");
  mkdirSync(images);
  for (let i = 0; i < FRAMES; ++i) {
    const wall = 120 + 5 * i;
    const frame = png(WIDTH, HEIGHT, (x, y) => (y < 60 ? [wall, wall, wall] : [30, 140 + (x % 20), 40]));
    writeFileSync(path.join(images, `frame_${String(i).padStart(3, "0")}.png`), frame);
  }
  writeFileSync(path.join(images, "meta.json"), JSON.stringify({ colorspace: "RGB", fps: FPS }));
  return images;
}

test("a recorded folder plays once through the loop at its frame rate, then the source reports its end", async () => {
  const folder = writeRecording();
  const daemon = await startDaemon({ args: ["--source", "folder", "--folder", folder, "--pose", "1000,-500,90"] });
  try {
    const started = Date.now();
    const status = await eventually(async () => {
      const s = await json(await fetch(`${daemon.base}/api/v1/status`));
      return s.state === "ended" ? s : null;
    }, { what: "the end of the recording", timeoutMs: 60000 });
    // 24 frames at 10 fps are 2.4 s of robot time, paced at speed 1 (a loaded machine may take longer).
    assert.ok(Date.now() - started >= 2000, `paced to the recording's rate, ended after ${Date.now() - started} ms`);
    assert.equal(status.source, "recorded");
    assert.equal(status.frame, FRAMES, "every frame was processed once");
    assert.equal(status.simulated, false);
    assert.equal(status.true_pose ?? null, null);
    assert.match(status.color_map_origin ?? "", /no color map yet/);
    // No colors known: the filter runs on (zero) odometry alone and stays at the fixed pose it was given.
    const estimate = status.pose_estimate;
    assert.ok(Math.hypot(estimate.x_mm - 1000, estimate.y_mm + 500) < 50, `near (1000, -500): ${JSON.stringify(estimate)}`);
    assert.ok(Math.abs(estimate.theta_rad - Math.PI / 2) < 0.1, `θ near 90°: ${estimate.theta_rad}`);
    const { events } = await json(await fetch(`${daemon.base}/api/v1/events`));
    assert.ok(events.some((e) => /loop started on the recorded source/.test(e.message)));
    assert.ok(events.some((e) => /no more frames/.test(e.message)));
    assert.match(daemon.output(), /recorded folder .* \(fixed pose 1000,-500,90\)/);
  } finally {
    await daemon.stop();
  }
});

test("a folder without frames, a missing --folder and a malformed --pose are clear start-up errors", async () => {
  const empty = temporaryFolder();
  const cases = [
    [["--source", "folder", "--folder", empty], new RegExp(`--folder: .*${empty.replace(/[.*+?^${}()|[\]\\]/g, "\\$&")}`)],
    [["--source", "folder"], /--source folder needs --folder DIR/],
    [["--source", "folder", "--folder", writeRecording(), "--pose", "1,2"], /--pose: expected X,Y,THETA/],
    [["--pose", "1,2,3"], /--pose is for a fixed camera/],
    [["--source", "camera"], /--source camera needs --camera/],
  ];
  for (const [args, message] of cases) {
    const result = await runToFailure(["--db", path.join(temporaryFolder(), "s.sqlite"), ...args]);
    assert.equal(result.code, 2, `${args.join(" ")}: exit code 2\n${result.output}`);
    assert.match(result.output, message);
    assert.doesNotMatch(result.output, /terminate called|Aborted/);
  }
});
