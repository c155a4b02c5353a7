// The dashboard: REST for status, illuminations, jobs and events; the Foxglove stream for everything per frame.

import { get, post, token } from "./api.js";
import { CameraView } from "./camera_view.js";
import { FieldMap } from "./field_map.js";
import { FoxgloveConnection } from "./foxglove_client.js";
import { JsDistancePlot } from "./js_plot.js";

const $ = (id) => document.getElementById(id);
const camera = new CameraView($("camera"), $("segmentation"));
const fieldMap = new FieldMap($("field"));
const plot = new JsDistancePlot($("js-plot"));
let lastEvent = 0;
let inUseId = null;
let lastLighting = null;  // {lux, cct_k} from the last status, for the lighting presets
let followedJob = null;   // the id of the job whose progress is shown

// What the browser test reads: frames shown, plot points and the planned path so far.
window.autocolor = { camera, plot, fieldMap };

function setConnection(state) {
  const badge = $("connection");
  badge.dataset.state = state;
  badge.textContent = `stream ${state}`;
}

async function refreshStatus() {
  try {
    const status = await get("/status");
    $("source").textContent = `${status.source ?? "?"} source · ${status.state}`;
    $("rate").textContent = status.frame_rate_hz ? `${status.frame_rate_hz.toFixed(1)} frames/s · robot time ${status.robot_time_s.toFixed(1)} s` : "";
    $("map-origin").textContent = status.color_map_origin ?? "";
    const current = status.current_illumination;
    inUseId = current ? current.id : null;
    lastLighting = status.lighting ?? null;
    const light = status.lighting ? ` · light ${status.lighting.lux.toFixed(0)} lux, ${status.lighting.cct_k.toFixed(0)} K` : "";
    $("current-illumination").textContent = (current ? `in use: ${current.name} (id ${current.id})` : "no illumination in use") + light;
    // A learning the daemon started itself (an empty store, a light it does not know) shows like one asked for.
    if (status.job && status.job.id !== followedJob) followJob(status.job);
    const pose = status.pose_estimate;
    const degrees = (radians) => (radians * 180 / Math.PI).toFixed(0);
    $("pose-text").textContent = pose
      ? `estimate x ${pose.x_mm.toFixed(0)} ± ${pose.sd_x_mm.toFixed(0)} mm, y ${pose.y_mm.toFixed(0)} ± ${pose.sd_y_mm.toFixed(0)} mm, ` +
        `θ ${degrees(pose.theta_rad)} ± ${degrees(pose.sd_theta_rad)}° · ${status.detections ?? 0} objects seen`
      : "no pose estimate yet";
    return status;
  } catch (error) {
    $("source").textContent = `daemon unreachable: ${error.message}`;
    return null;
  }
}

async function refreshIlluminations() {
  const { illuminations } = await get("/illuminations");
  const body = $("illuminations").querySelector("tbody");
  body.replaceChildren(...illuminations.map((entry) => {
    const row = document.createElement("tr");
    if (entry.in_use) row.className = "in-use";
    const cell = (text) => { const td = document.createElement("td"); td.textContent = text; return td; };
    const exportCell = document.createElement("td");
    const link = document.createElement("a");
    link.href = `/api/v1/illuminations/${entry.id}/export`;
    link.download = `illumination-${entry.id}.json`;
    link.textContent = "export";
    const use = document.createElement("button");
    use.textContent = "use";
    use.disabled = entry.in_use;
    use.addEventListener("click", async () => {
      try { await post(`/illuminations/${entry.id}/use`, {}); } catch (error) { alert(error.message); }
    });
    exportCell.append(link, " ", use);
    row.append(cell(entry.id), cell(entry.name), cell(entry.learned_how), cell(entry.colors.map((c) => c.label).join(", ")), exportCell);
    return row;
  }));
}

async function refreshEvents() {
  const { events } = await get(`/events?since=${lastEvent}`);
  const list = $("events");
  for (const event of events) {
    const item = document.createElement("li");
    item.className = event.level;
    item.textContent = `[${event.robot_time_s.toFixed(1)} s] ${event.source}: ${event.message}`;
    list.prepend(item);
    lastEvent = event.sequence;
  }
  while (list.children.length > 300) list.lastChild.remove();
}

async function followJob(job) {
  if (followedJob === job.id) return;
  followedJob = job.id;
  $("job").hidden = false;
  $("job").title = job.description;
  $("relearn").disabled = true;
  for (;;) {
    $("job-progress").value = job.progress;
    $("job-text").textContent = `job ${job.id}: ${job.state} — ${job.step} (${Math.round(job.progress * 100)}%)`;
    if (job.state === "succeeded" || job.state === "failed") break;
    await new Promise((resolve) => setTimeout(resolve, 300));
    job = await get(`/jobs/${job.id}`);
  }
  $("job-text").textContent = `job ${job.id} ${job.state}: ${job.result}`;
  $("relearn").disabled = false;
  followedJob = null;
  await refreshIlluminations();
}

$("relearn").addEventListener("click", async () => {
  try {
    const { job } = await post("/learn");
    await followJob(job);
  } catch (error) {
    $("job").hidden = false;
    $("job-text").textContent = error.message;
  }
});

// One-click changes for watching the robot adapt, relative to the light of the moment.
const LIGHTING_PRESETS = {
  dim: (l) => ({ lux: Math.max(10, l.lux / 2), cct: l.cct_k, mode: "step" }),
  brighten: (l) => ({ lux: Math.min(100000, l.lux * 2), cct: l.cct_k, mode: "step" }),
  tungsten: (l) => ({ lux: l.lux, cct: 2800, mode: "step" }),
  daylight: (l) => ({ lux: l.lux, cct: 6500, mode: "step" }),
  "slow-ramp": (l) => ({ lux: Math.max(10, l.lux * 0.6), cct: Math.max(1500, l.cct_k - 600), mode: "ramp", duration_s: 20 }),
};
for (const button of $("lighting-presets").querySelectorAll("button")) {
  button.addEventListener("click", async () => {
    if (!lastLighting) return;
    try { await post("/lighting", LIGHTING_PRESETS[button.dataset.preset](lastLighting)); } catch (error) { alert(error.message); }
  });
}

$("lighting").addEventListener("submit", async (event) => {
  event.preventDefault();
  const form = new FormData(event.target);
  const body = { lux: Number(form.get("lux")), cct: Number(form.get("cct")), mode: form.get("mode") };
  if (body.mode === "ramp") body.duration_s = Number(form.get("duration_s"));
  try { await post("/lighting", body); } catch (error) { alert(error.message); }
});

async function start() {
  const status = await refreshStatus();
  try { fieldMap.setField(await get("/field")); } catch { /* a source without a field: no map */ }
  const host = location.hostname.includes(":") ? `[${location.hostname}]` : location.hostname;
  const url = `ws://${host}:${status?.stream_port ?? 8765}/${token ? `?token=${encodeURIComponent(token)}` : ""}`;
  new FoxgloveConnection(url, {
    topics: ["/camera/image", "/camera/segmentation", "/vision/detections", "/localization/pose", "/localization/particles",
             "/simulation/true_pose", "/planning/path", "/illumination/js_distance"],
    onState: setConnection,
    onMessage: (topic, message) => {
      switch (topic) {
        case "/camera/image": case "/camera/segmentation": camera.showImage(topic, message); break;
        case "/vision/detections": camera.setDetections(message); break;
        case "/localization/pose": fieldMap.setEstimate(message); break;
        case "/localization/particles": fieldMap.setParticles(message); break;
        case "/simulation/true_pose": fieldMap.setTruth(message); break;
        case "/planning/path": fieldMap.setPath(message); break;
        case "/illumination/js_distance": plot.add(message); break;
      }
    },
  });
  await refreshIlluminations();
  setInterval(refreshStatus, 1000);
  setInterval(() => refreshEvents().catch(() => {}), 1000);
  setInterval(() => refreshIlluminations().catch(() => {}), 5000);
  refreshEvents();
  // The newest job: its progress while it runs, else how it ended (e.g. the robot's own first learning).
  const jobs = (await get("/jobs")).jobs;
  if (jobs.length) followJob(jobs[0]);
}

start();
