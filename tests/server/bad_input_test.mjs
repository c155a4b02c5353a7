// Bad input to the daemon: a clear 4xx or start-up error, nothing stored, the daemon keeps running.
import assert from "node:assert/strict";
import { writeFileSync } from "node:fs";
import net from "node:net";
import path from "node:path";
import { after, before, test } from "node:test";

import { json, runToFailure, startDaemon, temporaryFolder } from "./daemon_process.mjs";

let daemon;
before(async () => { daemon = await startDaemon({ args: ["--baseline"] }); });
after(async () => { await daemon?.stop(); });

const send = (method, path, body, headers = {}) => fetch(daemon.base + path, { method, headers, body });
// Minor revisions the adapter may store meanwhile are not what these tests are about.
const illuminationCount = async () =>
  (await json(await send("GET", "/api/v1/illuminations"))).illuminations.filter((i) => i.learned_how !== "minor_revision").length;

async function expectError(response, status, code) {
  assert.equal(response.status, status);
  const body = await json(response);
  if (code) assert.equal(body.error.code, code);
  assert.ok(body.error.message.length > 0);
}

test("invalid JSON, non-objects and wrong types are 400 naming the problem", async () => {
  await expectError(await send("POST", "/api/v1/lighting", "{lux: 5"), 400, "invalid_json");
  await expectError(await send("POST", "/api/v1/lighting", "[1, 2]"), 400, "invalid_request");
  const wrongType = await send("POST", "/api/v1/lighting", JSON.stringify({ lux: "bright", cct: 3000 }));
  assert.equal(wrongType.status, 400);
  assert.match((await json(wrongType)).error.message, /'lux' must be a number/);
  await expectError(await send("POST", "/api/v1/lighting", JSON.stringify({ lux: 1000 })), 400);
  await expectError(await send("POST", "/api/v1/lighting", JSON.stringify({ lux: -5, cct: 3000 })), 400);
  await expectError(await send("POST", "/api/v1/lighting", JSON.stringify({ lux: 900, cct: 3000, mode: "fade" })), 400);
  await expectError(await send("POST", "/api/v1/lighting", JSON.stringify({ lux: 900, cct: 3000, mode: "ramp" })), 400);
  await expectError(await send("POST", "/api/v1/learn", JSON.stringify({ name: 42 })), 400);
  await expectError(await send("POST", "/api/v1/learn", "nope"), 400, "invalid_json");
});

test("corrupt and hostile import documents are refused and store nothing", async () => {
  const before = await illuminationCount();
  const documents = [
    "not json at all",
    "{}",
    JSON.stringify({ format: "autocolor-illuminations", version: 99, illuminations: [] }),
    JSON.stringify({ format: "something-else", version: 1, illuminations: [] }),
    JSON.stringify({ format: "autocolor-illuminations", version: 1, illuminations: [{ name: "x" }] }),
    JSON.stringify({ format: "autocolor-illuminations", version: 1, illuminations: [{ name: "../../etc/passwd", statistics: { histograms: "AAAA" } }] }),
  ];
  for (const document of documents) {
    const response = await send("POST", "/api/v1/illuminations/import", document);
    assert.equal(response.status, 400, document.slice(0, 80));
    assert.equal((await json(response)).error.code, "invalid_document");
  }
  // A valid export with one illumination damaged halfway: nothing of it is stored.
  const exported = JSON.parse(await (await send("GET", "/api/v1/illuminations/export")).text());
  exported.illuminations = [structuredClone(exported.illuminations[0]), structuredClone(exported.illuminations[0])];
  exported.illuminations[0].name = "first of two";
  exported.illuminations[1].name = "second of two";
  exported.illuminations[1].color_map = { bits_per_channel: 7 };
  assert.equal((await send("POST", "/api/v1/illuminations/import", JSON.stringify(exported))).status, 400);
  assert.equal(await illuminationCount(), before);
});

test("an oversized body is 413 and the daemon keeps serving", async () => {
  const huge = "x".repeat(9 * 1024 * 1024);
  const response = await send("POST", "/api/v1/illuminations/import", huge);
  assert.equal(response.status, 413);
  assert.equal((await send("GET", "/api/v1/status")).status, 200);
});

// Raw request lines, so that no client library normalises the ".." away.
function rawGet(port, target) {
  return new Promise((resolve, reject) => {
    const socket = net.connect(port, "127.0.0.1", () => socket.write(`GET ${target} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n`));
    let data = "";
    socket.on("data", (chunk) => (data += chunk));
    socket.on("end", () => resolve(data));
    socket.on("error", reject);
  });
}

test("path traversal out of the dashboard's folder is refused", async () => {
  for (const target of ["/../package.json", "/%2e%2e/package.json", "/vendor/uplot/../../../package.json",
                        "/..%2f..%2fpackage.json", "/js/../../package.json"]) {
    const response = await rawGet(daemon.httpPort, target);
    const status = Number(response.split(" ")[1]);
    assert.ok(status === 404 || status === 400, `${target} → ${status}`);
    assert.ok(!response.includes("autocolor-dashboard"), `${target} leaked package.json`);
  }
});

test("unknown ids are 404 and wrong methods do not change anything", async () => {
  await expectError(await send("DELETE", "/api/v1/illuminations/424242"), 404, "not_found");
  await expectError(await send("DELETE", "/api/v1/illuminations/1%20OR%201=1"), 404, "not_found");
  assert.equal(await illuminationCount(), 1);
});

test("a database file that is not ours, or corrupt, is a clear start-up error", async () => {
  const folder = temporaryFolder();
  const notOurs = path.join(folder, "notes.sqlite");
  writeFileSync(notOurs, "these are my shopping notes, not a database\n".repeat(200));
  const result = await runToFailure(["--db", notOurs, "--http-port", "0", "--ws-port", "0"]);
  assert.notEqual(result.code, 0);
  assert.match(result.output, /error: .*notes\.sqlite/);
  assert.doesNotMatch(result.output, /terminate called|Aborted|core dumped/);
});

test("bad learning and adaptation options are clear start-up errors", async () => {
  const db = () => path.join(temporaryFolder(), "s.sqlite");
  const common = ["--http-port", "0", "--ws-port", "0"];
  const missing = await runToFailure([...common, "--db", db(), "--planner-models", "/nonexistent/models"]);
  assert.equal(missing.code, 2);
  assert.match(missing.output, /--planner-models: .*cannot read \/nonexistent\/models\.mem\.yml/);
  const folder = temporaryFolder();
  writeFileSync(path.join(folder, "m.mem.yml"), "not a model\n");
  writeFileSync(path.join(folder, "m.fm.yml"), "not counts either\n");
  const garbled = await runToFailure([...common, "--db", db(), "--planner-models", path.join(folder, "m")]);
  assert.equal(garbled.code, 2);
  assert.match(garbled.output, /--planner-models: planner models .*m\.\{mem,fm\}\.yml/);
  assert.doesNotMatch(garbled.output, /terminate called|Aborted|core dumped/);
  const mode = await runToFailure([...common, "--db", db(), "--adapt", "sideways"]);
  assert.notEqual(mode.code, 0);
  assert.match(mode.output, /--adapt/);
  const baseline = await runToFailure([...common, "--db", db(), "--baseline", "--source", "folder", "--folder", folder]);
  assert.equal(baseline.code, 2);
  assert.match(baseline.output, /--baseline needs --source sim/);
});

test("a non-loopback address without a token refuses to start", async () => {
  const result = await runToFailure(["--listen", "0.0.0.0", "--http-port", "0", "--ws-port", "0", "--db", path.join(temporaryFolder(), "s.sqlite")]);
  assert.equal(result.code, 2);
  assert.match(result.output, /--token/);
});

test("with a token, mutating calls and the stream need it", async () => {
  const secured = await startDaemon({ args: ["--token", "s3cret"] });
  try {
    const url = `${secured.base}/api/v1/lighting`;
    const body = JSON.stringify({ lux: 800, cct: 3500 });
    assert.equal((await fetch(url, { method: "POST", body })).status, 401);
    assert.equal((await fetch(url, { method: "POST", body, headers: { Authorization: "Bearer wrong!" } })).status, 401);
    assert.equal((await fetch(url, { method: "POST", body, headers: { Authorization: "Bearer s3cret" } })).status, 202);
    assert.equal((await fetch(`${secured.base}/api/v1/status`)).status, 200, "reading needs no token");
    const handshake = (target) => new Promise((resolve, reject) => {
      const socket = net.connect(secured.wsPort, "127.0.0.1", () => socket.write(
        `GET ${target} HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n` +
        `Sec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n`));
      socket.once("data", (chunk) => { resolve(chunk.toString()); socket.destroy(); });
      socket.on("error", reject);
    });
    assert.match(await handshake("/"), /^HTTP\/1\.1 401/);
    assert.match(await handshake("/?token=s3cret"), /^HTTP\/1\.1 101/);
  } finally {
    await secured.stop();
  }
});
