// Starts `autocolor serve` on free loopback ports with a fresh database, for the daemon's node tests.
// AUTOCOLOR_BIN names the executable, AUTOCOLOR_WEB the web/ folder whose node_modules hold the npm packages.

import { spawn } from "node:child_process";
import { mkdtempSync, rmSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import path from "node:path";

export const bin = process.env.AUTOCOLOR_BIN;
export const webDir = process.env.AUTOCOLOR_WEB;
if (!bin || !webDir) throw new Error("set AUTOCOLOR_BIN (the autocolor executable) and AUTOCOLOR_WEB (the web/ folder)");

// npm packages installed in web/ by scripts/install-deps.sh.
export const requireFromWeb = createRequire(path.join(webDir, "package.json"));

// Every folder handed out is removed when the test file's process exits (stores, exports, browser profiles).
const temporaryFolders = [];
process.once("exit", () => {
  for (const folder of temporaryFolders) rmSync(folder, { recursive: true, force: true });
});

export function temporaryFolder() {
  const folder = mkdtempSync(path.join(tmpdir(), "autocolor-test-"));
  temporaryFolders.push(folder);
  return folder;
}

// The tests' daemons plan from the structure unless a test asks for the planner's training phase (a minute).
function untrainedUnlessAsked(args) {
  return args.includes("--train-planner") ? args : ["--train-planner", "0", ...args];
}

// Resolves once the daemon prints its ports; rejects with its output if it exits first or takes too long.
export function startDaemon({ db = path.join(temporaryFolder(), "store.sqlite"), args = [], timeoutMs = 60000 } = {}) {
  const child = spawn(bin, ["serve", "--http-port", "0", "--ws-port", "0", "--db", db, "--web-root", webDir,
                            ...untrainedUnlessAsked(args)], {
    stdio: ["ignore", "pipe", "pipe"],
  });
  let output = "";
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      child.kill("SIGKILL");
      reject(new Error(`daemon did not start within ${timeoutMs} ms:\n${output}`));
    }, timeoutMs);
    const onData = (chunk) => {
      output += chunk;
      const http = output.match(/dashboard\s+http:\/\/[^:]+:(\d+)\//);
      const ws = output.match(/stream\s+ws:\/\/[^:]+:(\d+)/);
      if (http && ws) {
        clearTimeout(timer);
        const daemon = {
          child, db,
          httpPort: Number(http[1]),
          wsPort: Number(ws[1]),
          base: `http://127.0.0.1:${http[1]}`,
          output: () => output,
          stop: (signal = "SIGTERM") => new Promise((done) => {
            if (child.exitCode !== null || child.signalCode !== null) return done({ code: child.exitCode, signal: child.signalCode });
            child.once("exit", (code, sig) => done({ code, signal: sig }));
            child.kill(signal);
          }),
        };
        resolve(daemon);
      }
    };
    child.stdout.on("data", onData);
    child.stderr.on("data", onData);
    child.once("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`daemon exited with ${code} before it was ready:\n${output}`));
    });
  });
}

// Runs `autocolor serve` expecting it to refuse to start; resolves with its exit code and output.
export function runToFailure(args, timeoutMs = 30000) {
  const child = spawn(bin, ["serve", "--web-root", webDir, ...untrainedUnlessAsked(args)], { stdio: ["ignore", "pipe", "pipe"] });
  let output = "";
  child.stdout.on("data", (c) => (output += c));
  child.stderr.on("data", (c) => (output += c));
  return new Promise((resolve) => {
    const timer = setTimeout(() => child.kill("SIGKILL"), timeoutMs);
    child.once("exit", (code, signal) => {
      clearTimeout(timer);
      resolve({ code, signal, output });
    });
  });
}

export async function json(response) {
  const text = await response.text();
  try {
    return JSON.parse(text);
  } catch {
    throw new Error(`not JSON (HTTP ${response.status}): ${text.slice(0, 200)}`);
  }
}

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Polls `probe` until it returns a truthy value or the time is up.
export async function eventually(probe, { timeoutMs = 20000, intervalMs = 100, what = "condition" } = {}) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const value = await probe();
    if (value) return value;
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what}`);
    await sleep(intervalMs);
  }
}
