// The page's WebSocket, held in a worker: a geometry frame (12 MB for a 1000 x 1000 cloth) is
// assembled off the page's thread, which meanwhile draws, and handed over without a copy
// (transferred). Text messages pass through as they are. connection.ts drives it (socket_channel.ts
// is the message shape both sides use).

import type { ToSocket, FromSocket } from "./socket_channel";

let ws: WebSocket | null = null;
const post = (m: FromSocket, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

self.onmessage = (e: MessageEvent<ToSocket>) => {
  const m = e.data;
  if (m.type === "open") {
    const socket = new WebSocket(m.url);
    socket.binaryType = "arraybuffer";
    ws = socket;
    socket.onopen = () => post({ type: "open" });
    socket.onmessage = (ev: MessageEvent) => {
      if (typeof ev.data === "string") post({ type: "text", text: ev.data });
      else if (ev.data instanceof ArrayBuffer) post({ type: "binary", buffer: ev.data }, [ev.data]);
    };
    socket.onclose = (ev: CloseEvent) => {
      if (ws === socket) ws = null;
      post({ type: "close", code: ev.code, reason: ev.reason });
    };
  } else if (m.type === "send") {
    ws?.send(m.text);
  } else if (m.type === "close") {
    ws?.close();
  }
};
