// The every-0.5 s illumination test over time (uPlot): the average JS distance of the frame to each known
// illumination, with that illumination's 95% band (from the mean of its own distances to the upper bound).

import uPlot from "/vendor/uplot/uPlot.esm.js";

const PALETTE = ["#2563eb", "#dc2626", "#16a34a", "#9333ea", "#ea580c", "#0891b2"];
const WINDOW_S = 120;

export class JsDistancePlot {
  constructor(container) {
    this.container = container;
    this.ids = [];
    this.times = [];
    this.columns = new Map();  // id -> {distance: [], mean: [], bound: []}
    this.points = 0;
    this.plot = null;
  }

  add(message) {
    const ids = message.distances.map((d) => d.illumination_id);
    if (ids.some((id) => !this.columns.has(id))) {
      for (const id of ids) {
        if (!this.columns.has(id)) this.columns.set(id, { distance: this.times.map(() => null), mean: this.times.map(() => null), bound: this.times.map(() => null) });
      }
      this.rebuild();
    }
    this.times.push(message.robot_time_s);
    const byId = new Map(message.distances.map((d) => [d.illumination_id, d]));
    for (const [id, column] of this.columns) {
      const d = byId.get(id);
      column.distance.push(d ? d.average_distance : null);
      column.mean.push(d ? d.mean : null);
      column.bound.push(d ? d.upper_bound : null);
    }
    while (this.times.length && this.times[0] < message.robot_time_s - WINDOW_S) {
      this.times.shift();
      for (const column of this.columns.values()) { column.distance.shift(); column.mean.shift(); column.bound.shift(); }
    }
    this.points += 1;
    this.current = message.current;
    this.plot?.setData(this.data());
  }

  data() {
    const data = [this.times];
    for (const column of this.columns.values()) data.push(column.bound, column.mean, column.distance);
    return data;
  }

  rebuild() {
    this.plot?.destroy();
    const series = [{ label: "robot time (s)" }];
    const bands = [];
    [...this.columns.keys()].forEach((id, i) => {
      const color = PALETTE[i % PALETTE.length];
      const first = series.length;
      series.push({ label: `bound ${id}`, stroke: color, dash: [4, 4], width: 1 });
      series.push({ label: `mean ${id}`, stroke: color + "55", width: 1 });
      series.push({ label: `dAvg to ${id}`, stroke: color, width: 2 });
      bands.push({ series: [first, first + 1], fill: color + "22" });
    });
    const width = Math.max(400, this.container.clientWidth - 20);
    this.plot = new uPlot({ width, height: 240, series, bands, scales: { x: { time: false } }, axes: [{}, { label: "JS distance" }] },
      this.data(), this.container);
  }
}
