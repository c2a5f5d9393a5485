// The messages between the page (connection.ts) and its socket worker (socket_worker.ts).

export type ToSocket = { type: "open"; url: string } | { type: "send"; text: string } | { type: "close" };

export type FromSocket =
  | { type: "open" }
  | { type: "text"; text: string }
  | { type: "binary"; buffer: ArrayBuffer }
  | { type: "close"; code: number; reason: string };
