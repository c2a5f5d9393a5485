// The frames computed so far, kept for the 3D view's slider within a memory budget (oldest
// evicted first), and the topology each frame was drawn with (connectivity and colours arrive
// only when they change, so a frame without them uses the last ones received).

import type { GeometryFrame } from "./geometry_frame";

export interface Topology {
  revision: number;
  /** counts every connectivity or colour change received: a new serial means rebuild */
  serial: number;
  faceOffsets: Uint32Array;
  corners: Uint32Array;
  faceCluster: Uint32Array | null;
  facePiece: Uint32Array | null;
}

export interface StoredFrame {
  frame: number;
  positions: Float32Array;
  vertexCount: number;
  topology: Topology | null;
  points: Float32Array | null;
  highlight: Uint32Array | null;
  bytes: number;
}

const EMPTY = new Uint32Array(0);

export class FrameStore {
  private frames = new Map<number, StoredFrame>();
  private order: number[] = [];
  private bytes = 0;
  private serial = 0;
  topology: Topology | null = null;
  /** the highest frame number evicted since the last clear (-Infinity: none) */
  evicted = new Set<number>();
  lowest = Infinity;
  highest = -Infinity;

  constructor(public budgetBytes = 256 * 1024 * 1024) {}

  clear(): void {
    this.frames.clear();
    this.order = [];
    this.bytes = 0;
    this.evicted.clear();
    this.lowest = Infinity;
    this.highest = -Infinity;
    // the topology stays: the next frame may come without connectivity only if the server
    // believes we have it; it resends after a rerun from frame 0 when it changed
  }

  /** Takes a decoded frame in; returns it as stored (with the topology it uses). */
  add(g: GeometryFrame): StoredFrame {
    if (g.faceOffsets || g.faceCluster) {
      const prev = this.topology;
      this.topology = {
        revision: g.topologyRevision,
        serial: ++this.serial,
        faceOffsets: g.faceOffsets ?? prev?.faceOffsets ?? EMPTY,
        corners: g.corners ?? prev?.corners ?? EMPTY,
        faceCluster: g.faceCluster ?? (g.faceOffsets ? null : prev?.faceCluster ?? null),
        facePiece: g.facePiece ?? (g.faceOffsets ? null : prev?.facePiece ?? null),
      };
    }
    const stored: StoredFrame = {
      frame: g.frame, positions: g.positions, vertexCount: g.vertexCount, topology: this.topology,
      points: g.points, highlight: g.highlight, bytes: g.byteLength,
    };
    const old = this.frames.get(g.frame);
    if (old) {
      this.bytes -= old.bytes;
      this.order = this.order.filter((f) => f !== g.frame);
    }
    this.frames.set(g.frame, stored);
    this.order.push(g.frame);
    this.bytes += stored.bytes;
    this.evicted.delete(g.frame);
    this.lowest = Math.min(this.lowest, g.frame);
    this.highest = Math.max(this.highest, g.frame);
    while (this.bytes > this.budgetBytes && this.order.length > 1) {
      const f = this.order.shift()!;
      const s = this.frames.get(f);
      if (s) this.bytes -= s.bytes;
      this.frames.delete(f);
      this.evicted.add(f);
    }
    return stored;
  }

  get(frame: number): StoredFrame | undefined {
    return this.frames.get(frame);
  }

  get usedBytes(): number {
    return this.bytes;
  }
  get count(): number {
    return this.frames.size;
  }
}
