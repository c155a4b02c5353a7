// A small browser client of the Foxglove WebSocket protocol (foxglove.websocket.v1): subscribes to every
// advertised channel it is asked for and hands each decoded JSON message to a callback. Reconnects.

const SUBPROTOCOL = "foxglove.websocket.v1";
const MESSAGE_DATA = 0x01;

export class FoxgloveConnection {
  constructor(url, { topics, onMessage, onState }) {
    this.url = url;
    this.topics = new Set(topics);
    this.onMessage = onMessage;
    this.onState = onState;
    this.decoder = new TextDecoder();
    this.closed = false;
    this.connect();
  }

  connect() {
    this.topicOfSubscription = new Map();
    this.onState("connecting");
    const ws = new WebSocket(this.url, [SUBPROTOCOL]);
    ws.binaryType = "arraybuffer";
    ws.onopen = () => this.onState("connected");
    ws.onclose = () => {
      this.onState("disconnected");
      if (!this.closed) setTimeout(() => this.connect(), 1000);
    };
    ws.onmessage = (event) => (typeof event.data === "string" ? this.onText(ws, event.data) : this.onBinary(event.data));
    this.ws = ws;
  }

  onText(ws, text) {
    const message = JSON.parse(text);
    if (message.op !== "advertise") return;
    const subscriptions = [];
    for (const channel of message.channels) {
      if (!this.topics.has(channel.topic)) continue;
      const id = this.topicOfSubscription.size + 1;
      this.topicOfSubscription.set(id, channel.topic);
      subscriptions.push({ id, channelId: channel.id });
    }
    if (subscriptions.length) ws.send(JSON.stringify({ op: "subscribe", subscriptions }));
  }

  onBinary(buffer) {
    const view = new DataView(buffer);
    if (view.getUint8(0) !== MESSAGE_DATA) return;
    const topic = this.topicOfSubscription.get(view.getUint32(1, true));
    if (!topic) return;
    const timestampNs = view.getBigUint64(5, true);
    const payload = JSON.parse(this.decoder.decode(new Uint8Array(buffer, 13)));
    this.onMessage(topic, payload, timestampNs);
  }

  close() {
    this.closed = true;
    this.ws?.close();
  }
}
