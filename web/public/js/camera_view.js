// The camera frame and its segmentation, drawn into canvases with the latest detection boxes on top.

export class CameraView {
  constructor(cameraCanvas, segmentationCanvas) {
    this.canvases = { "/camera/image": cameraCanvas, "/camera/segmentation": segmentationCanvas };
    this.detections = { points: [], texts: [] };
    this.imagesShown = 0;
  }

  showImage(topic, message) {
    const canvas = this.canvases[topic];
    const image = new Image();
    image.onload = () => {
      if (canvas.width !== image.width || canvas.height !== image.height) {
        canvas.width = image.width;
        canvas.height = image.height;
      }
      const context = canvas.getContext("2d");
      context.drawImage(image, 0, 0);
      this.drawDetections(context);
      this.imagesShown += 1;
    };
    image.src = `data:image/${message.format};base64,${message.data}`;
  }

  setDetections(message) {
    this.detections = message;
  }

  drawDetections(context) {
    const css = (c) => `rgba(${c.r * 255}, ${c.g * 255}, ${c.b * 255}, ${c.a})`;
    context.lineWidth = 1;
    for (const box of this.detections.points ?? []) {
      context.strokeStyle = css(box.outline_color);
      context.beginPath();
      box.points.forEach((p, i) => (i ? context.lineTo(p.x, p.y) : context.moveTo(p.x, p.y)));
      context.closePath();
      context.stroke();
    }
    context.font = "9px sans-serif";
    for (const text of this.detections.texts ?? []) {
      context.fillStyle = css(text.text_color);
      context.fillText(text.text, text.position.x, text.position.y);
    }
  }
}
