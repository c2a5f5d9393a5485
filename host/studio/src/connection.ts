// The page's one WebSocket (/ws?token=T): typed JSON messages both ways (protocol.ts), binary
// geometry frames decoded by geometry_frame.ts, reconnect with back-off.

import type { ClientMessage, ServerMessage } from "./protocol";
import { decodeGeometryFrame, type GeometryFrame } from "./geometry_frame";

export type ConnectionStatus = "connecting" | "open" | "closed";

export interface ConnectionEvents {
  message(msg: ServerMessage): void;
  frame(frame: GeometryFrame): void;
  status(status: ConnectionStatus, detail: string): void;
}

export function tokenFromLocation(search: string = location.search): string {
  return new URLSearchParams(search).get("token") ?? "";
}

export class Connection {
  private ws: WebSocket | null = null;
  private retryMs = 250;
  private nextId = 1;
  private queue: string[] = [];
  private closedByUs = false;

  constructor(private readonly url: string, private readonly events: ConnectionEvents) {}

  static forPage(events: ConnectionEvents): Connection {
    const scheme = location.protocol === "https:" ? "wss:" : "ws:";
    const url = `${scheme}//${location.host}/ws?token=${encodeURIComponent(tokenFromLocation())}`;
    return new Connection(url, events);
  }

  open(): void {
    this.closedByUs = false;
    this.events.status("connecting", this.url.replace(/token=[^&]*/, "token=…"));
    const ws = new WebSocket(this.url);
    ws.binaryType = "arraybuffer";
    this.ws = ws;
    ws.onopen = () => {
      this.retryMs = 250;
      this.events.status("open", "");
      for (const text of this.queue.splice(0)) ws.send(text);
    };
    ws.onmessage = (ev: MessageEvent) => this.receive(ev.data);
    ws.onclose = (ev: CloseEvent) => {
      if (this.ws !== ws) return;
      this.ws = null;
      this.events.status("closed", `closed (${ev.code}${ev.reason ? `: ${ev.reason}` : ""})`);
      if (this.closedByUs) return;
      const delay = this.retryMs;
      this.retryMs = Math.min(this.retryMs * 2, 8000);
      window.setTimeout(() => this.open(), delay);
    };
  }

  close(): void {
    this.closedByUs = true;
    this.ws?.close();
  }

  get isOpen(): boolean {
    return this.ws !== null && this.ws.readyState === WebSocket.OPEN;
  }

  /** Sends a message (queued while connecting); returns the id it carries. */
  send(msg: ClientMessage): number {
    const id = msg.id ?? this.nextId++;
    const text = JSON.stringify({ ...msg, id });
    if (this.isOpen) this.ws!.send(text);
    else this.queue.push(text);
    return id;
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
