// The page's one WebSocket (/ws?token=T): typed JSON messages both ways (protocol.ts), binary
// geometry frames decoded by geometry_frame.ts, reconnect with back-off. The socket itself lives
// in a worker (socket_worker.ts), so that a frame of megabytes is received while the page draws;
// where a worker cannot start, on the page's thread.

import type { ClientMessage, ServerMessage } from "./protocol";
import { decodeGeometryFrame, type GeometryFrame } from "./geometry_frame";
import type { FromSocket, ToSocket } from "./socket_channel";

export type ConnectionStatus = "connecting" | "open" | "closed";

export interface ConnectionEvents {
  message(msg: ServerMessage): void;
  frame(frame: GeometryFrame): void;
  status(status: ConnectionStatus, detail: string): void;
}

export function tokenFromLocation(search: string = location.search): string {
  return new URLSearchParams(search).get("token") ?? "";
}

/** A WebSocket, in the socket worker or (fallback) on this thread, seen as channel messages. */
interface SocketChannel {
  post(m: ToSocket): void;
  onmessage: (m: FromSocket) => void;
}

function workerChannel(): SocketChannel | null {
  try {
    const url = new URL(`socket_worker.js${new URL(import.meta.url).search}`, import.meta.url);
    const worker = new Worker(url, { type: "module", name: "socket" });
    const channel: SocketChannel = { post: (m) => worker.postMessage(m), onmessage: () => {} };
    worker.onmessage = (e: MessageEvent<FromSocket>) => channel.onmessage(e.data);
    return channel;
  } catch (e) {
    console.warn("studio: no socket worker, the socket runs on the page's thread", e);
    return null;
  }
}

function pageChannel(): SocketChannel {
  let ws: WebSocket | null = null;
  const channel: SocketChannel = {
    onmessage: () => {},
    post: (m) => {
      if (m.type === "send") ws?.send(m.text);
      else if (m.type === "close") ws?.close();
      else {
        const socket = new WebSocket(m.url);
        socket.binaryType = "arraybuffer";
        ws = socket;
        socket.onopen = () => channel.onmessage({ type: "open" });
        socket.onmessage = (ev: MessageEvent) =>
          channel.onmessage(typeof ev.data === "string" ? { type: "text", text: ev.data } : { type: "binary", buffer: ev.data as ArrayBuffer });
        socket.onclose = (ev) => channel.onmessage({ type: "close", code: ev.code, reason: ev.reason });
      }
    },
  };
  return channel;
}

export class Connection {
  private readonly channel: SocketChannel;
  private open_ = false;
  private retryMs = 250;
  private nextId = 1;
  private queue: string[] = [];
  private closedByUs = false;

  constructor(private readonly url: string, private readonly events: ConnectionEvents) {
    this.channel = workerChannel() ?? pageChannel();
    this.channel.onmessage = (m) => this.fromSocket(m);
  }

  static forPage(events: ConnectionEvents): Connection {
    const scheme = location.protocol === "https:" ? "wss:" : "ws:";
    const url = `${scheme}//${location.host}/ws?token=${encodeURIComponent(tokenFromLocation())}`;
    return new Connection(url, events);
  }

  open(): void {
    this.closedByUs = false;
    this.events.status("connecting", this.url.replace(/token=[^&]*/, "token=…"));
    this.channel.post({ type: "open", url: this.url });
  }

  close(): void {
    this.closedByUs = true;
    this.channel.post({ type: "close" });
  }

  get isOpen(): boolean {
    return this.open_;
  }

  /** Sends a message (queued while connecting); returns the id it carries. */
  send(msg: ClientMessage): number {
    const id = msg.id ?? this.nextId++;
    const text = JSON.stringify({ ...msg, id });
    if (this.open_) this.channel.post({ type: "send", text });
    else this.queue.push(text);
    return id;
  }

  private fromSocket(m: FromSocket): void {
    switch (m.type) {
      case "open":
        this.open_ = true;
        this.retryMs = 250;
        this.events.status("open", "");
        for (const text of this.queue.splice(0)) this.channel.post({ type: "send", text });
        return;
      case "close": {
        this.open_ = false;
        this.events.status("closed", `closed (${m.code}${m.reason ? `: ${m.reason}` : ""})`);
        if (this.closedByUs) return;
        const delay = this.retryMs;
        this.retryMs = Math.min(this.retryMs * 2, 8000);
        window.setTimeout(() => this.open(), delay);
        return;
      }
      case "text":
        return this.receive(m.text);
      case "binary":
        return this.receive(m.buffer);
    }
  }

  private receive(data: unknown): void {
    if (typeof data === "string") {
      let msg: ServerMessage;
      try {
        msg = JSON.parse(data) as ServerMessage;
      } catch (e) {
        console.error("studio: a message that is not JSON", e);
        return;
      }
      this.events.message(msg);
    } else if (data instanceof ArrayBuffer) {
      try {
        this.events.frame(decodeGeometryFrame(data));
      } catch (e) {
        console.error("studio: a geometry frame that does not decode", e);
      }
    }
  }
}
