// The dashboard in Debian's chromium (playwright-core): on an empty store the page shows the robot's own learn
// job with its progress and the planned path on the field map; then the camera image changes, the JS-distance
// plot gets points, a lighting preset reaches the simulator, and the learn button starts a job whose progress shows.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";

import { requireFromWeb, startDaemon, temporaryFolder } from "./daemon_process.mjs";

const { chromium } = requireFromWeb("playwright-core");

let daemon, browser;
before(async () => {
  daemon = await startDaemon({ args: ["--speed", "20"] });
  browser = await chromium.launchPersistentContext(temporaryFolder(), {
    executablePath: process.env.AUTOCOLOR_CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync"],
    timeout: 60000,
  });
});
after(async () => {
  await browser?.close();
  await daemon?.stop();
});

test("the dashboard shows learning, live images, plot points, the estimate, a lighting preset and a learn job's progress", { timeout: 280000 }, async () => {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (error) => errors.push(error.message));
  await page.goto(daemon.base + "/", { waitUntil: "load" });
  await page.waitForSelector('#connection[data-state="connected"]', { timeout: 20000 });

  // The learn job the daemon started on the empty store (running, or already done when the page loads), its
  // planned path drawn, then its colors in use.
  await page.waitForSelector("#job:not([hidden])", { timeout: 20000 });
  await page.waitForFunction(() => window.autocolor.fieldMap.path.length === 4, null, { timeout: 60000 });
  await page.waitForFunction(() => /succeeded/.test(document.getElementById("job-text").textContent), null, { timeout: 150000 });
  await page.waitForFunction(() => document.getElementById("map-origin").textContent.includes("map learned autonomously"),
                             null, { timeout: 20000 });

  await page.waitForFunction(() => window.autocolor.camera.imagesShown >= 2, null, { timeout: 20000 });
  const pixels = () => page.evaluate(() => document.getElementById("camera").toDataURL());
  const first = await pixels();
  await page.waitForFunction((n) => window.autocolor.camera.imagesShown > n + 15, await page.evaluate(() => window.autocolor.camera.imagesShown),
                             { timeout: 20000 });
  assert.notEqual(await pixels(), first, "the camera image changes");

  await page.waitForFunction(() => window.autocolor.plot.points >= 3 && document.querySelector("#js-plot .u-over"), null, { timeout: 20000 });

  // The particle filter's estimate with its spread, and a lighting preset that halves the light.
  await page.waitForFunction(() => /estimate x -?\d+ ± \d+ mm/.test(document.getElementById("pose-text").textContent), null, { timeout: 20000 });
  // Counted before the light changes: the adapter's own session for the dimmed light, if it runs before the
  // button is pressed, adds its row before the count below could see it.
  const rows = await page.evaluate(() => document.querySelectorAll("#illuminations tbody tr").length);
  await page.click('#lighting-presets button[data-preset="dim"]');
  await page.waitForFunction(() => /light 500 lux, 3500 K/.test(document.getElementById("current-illumination").textContent), null, { timeout: 20000 });

  // A learn job asked for by hand (the dimmed light may already have started one of the adapter's own: then
  // the button's request is refused and that job is followed instead).
  await page.waitForFunction(() => !document.getElementById("relearn").disabled, null, { timeout: 150000 });
  await page.click("#relearn");
  await page.waitForFunction(() => /job \d+: running/.test(document.getElementById("job-text").textContent), null,
                             { timeout: 30000, polling: 10 });
  await page.waitForFunction(() => /succeeded/.test(document.getElementById("job-text").textContent), null, { timeout: 150000 });
  assert.equal(await page.evaluate(() => Number(document.getElementById("job-progress").value)), 1);
  await page.waitForFunction((n) => document.querySelectorAll("#illuminations tbody tr").length > n, rows, { timeout: 30000 });
  assert.deepEqual(errors, []);
});
