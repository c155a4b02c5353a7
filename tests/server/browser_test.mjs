// The dashboard in Debian's chromium (playwright-core): the page loads, the camera image changes, the
// JS-distance plot gets points, and the relearn button starts a job whose progress shows.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";

import { requireFromWeb, startDaemon, temporaryFolder } from "./daemon_process.mjs";

const { chromium } = requireFromWeb("playwright-core");

let daemon, browser;
before(async () => {
  daemon = await startDaemon();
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

test("the dashboard shows live images, plot points, the estimate, a lighting preset and a relearn job's progress", { timeout: 120000 }, async () => {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (error) => errors.push(error.message));
  await page.goto(daemon.base + "/", { waitUntil: "load" });
  await page.waitForSelector('#connection[data-state="connected"]', { timeout: 20000 });
  await page.waitForFunction(() => document.getElementById("map-origin").textContent.includes("baseline map from simulator labels"),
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
  await page.click('#lighting-presets button[data-preset="dim"]');
  await page.waitForFunction(() => /light 500 lux, 3500 K/.test(document.getElementById("current-illumination").textContent), null, { timeout: 20000 });

  await page.waitForFunction(() => document.querySelectorAll("#illuminations tbody tr").length === 1, null, { timeout: 10000 });
  await page.click("#relearn");
  await page.waitForSelector("#job:not([hidden])", { timeout: 5000 });
  // On an idle machine the job can finish between two of the page's 300 ms polls, so the running state
  // is seen with the progress the job had when it was accepted, then the finished job at 100%.
  await page.waitForFunction(() => {
    const value = Number(document.getElementById("job-progress").value);
    return value < 1 && /running/.test(document.getElementById("job-text").textContent);
  }, null, { timeout: 30000, polling: 10 });
  await page.waitForFunction(() => /succeeded/.test(document.getElementById("job-text").textContent), null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => Number(document.getElementById("job-progress").value)), 1);
  await page.waitForFunction(() => document.querySelectorAll("#illuminations tbody tr").length === 2, null, { timeout: 10000 });
  assert.deepEqual(errors, []);
});
