// The field from above: lines and objects from /api/v1/field, the particles, the pose estimate, the true
// pose (simulation) and the planned path from the live stream. Field frame: mm, x to the right, y up.

const LABEL_CSS = { green: "#28a03c", white: "#f5f5f5", orange: "#ff8c00", pink: "#ff69b4", yellow: "#fadc1e", blue: "#1e5ae6", red: "#d21e1e", darkblue: "#14146e" };

const yawOf = (q) => 2 * Math.atan2(q.z, q.w);
const poseOf = (p) => ({ x: p.position.x * 1000, y: p.position.y * 1000, theta: yawOf(p.orientation) });

export class FieldMap {
  constructor(canvas) {
    this.canvas = canvas;
    this.field = null;
    this.particles = [];
    this.estimate = null;
    this.truth = null;
    this.path = [];
    this.dirty = true;
    const frame = () => {
      if (this.dirty && this.field) this.draw();
      this.dirty = false;
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  setField(field) { this.field = field; this.dirty = true; }
  setParticles(message) { this.particles = message.poses.map(poseOf); this.dirty = true; }
  setEstimate(message) { this.estimate = poseOf(message.pose); this.dirty = true; }
  setTruth(message) { this.truth = poseOf(message.pose); this.dirty = true; }
  setPath(message) { this.path = message.poses.map(poseOf); this.dirty = true; }

  draw() {
    const { canvas, field } = this;
    const context = canvas.getContext("2d");
    const scale = Math.min(canvas.width / field.carpet_length_mm, canvas.height / field.carpet_width_mm) * 0.92;
    const toPixel = (x, y) => [canvas.width / 2 + x * scale, canvas.height / 2 - y * scale];
    context.fillStyle = "#2f7d3a";
    context.fillRect(0, 0, canvas.width, canvas.height);
    context.strokeStyle = "#f5f5f5";
    context.lineWidth = Math.max(1, field.line_width_mm * scale);
    for (const [x1, y1, x2, y2] of field.line_segments) {
      context.beginPath();
      context.moveTo(...toPixel(x1, y1));
      context.lineTo(...toPixel(x2, y2));
      context.stroke();
    }
    for (const [x, y, r] of field.line_circles) {
      context.beginPath();
      context.arc(...toPixel(x, y), r * scale, 0, 2 * Math.PI);
      context.stroke();
    }
    for (const object of field.objects) {
      const [px, py] = toPixel(object.x_mm, object.y_mm);
      const colors = object.colors.length ? object.colors : ["white"];
      const size = Math.max(6, 2 * (object.radius_mm || Math.max(object.width_mm, object.depth_mm) / 2) * scale);
      colors.forEach((name, i) => {
        context.fillStyle = LABEL_CSS[name] ?? "#999";
        context.fillRect(px - size / 2, py - size / 2 + (i * size) / colors.length, size, size / colors.length);
      });
    }
    const arrow = (pose, color, length) => {
      const [px, py] = toPixel(pose.x, pose.y);
      context.fillStyle = context.strokeStyle = color;
      context.beginPath();
      context.arc(px, py, 3, 0, 2 * Math.PI);
      context.fill();
      context.beginPath();
      context.moveTo(px, py);
      context.lineTo(px + Math.cos(pose.theta) * length, py - Math.sin(pose.theta) * length);
      context.stroke();
    };
    context.lineWidth = 1;
    for (const particle of this.particles) {
      const [px, py] = toPixel(particle.x, particle.y);
      context.fillStyle = "#f59e0b";
      context.fillRect(px - 1, py - 1, 2, 2);
    }
    if (this.path.length) {
      context.strokeStyle = "#a855f7";
      context.lineWidth = 2;
      context.beginPath();
      this.path.forEach((p, i) => (i ? context.lineTo(...toPixel(p.x, p.y)) : context.moveTo(...toPixel(p.x, p.y))));
      context.stroke();
    }
    context.lineWidth = 2;
    if (this.truth) arrow(this.truth, "#f8fafc", 14);
    if (this.estimate) arrow(this.estimate, "#2563eb", 14);
  }
}
