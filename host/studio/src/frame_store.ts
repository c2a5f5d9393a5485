// The frames computed so far, kept for the 3D view's slider within a memory budget (oldest
// evicted first), and the topology each frame was drawn with (connectivity and colours arrive
// only when they change, so a frame without them uses the last ones received). A corner patch
// makes a new topology from a copy of the current corners: a stored frame's arrays are never
// written after it took them.

import type { GeometryFrame } from "./geometry_frame";

export interface Topology {
  revision: number;
  /** counts every connectivity or colour change received: a new serial means redraw */
  serial: number;
  /** shared by the topologies a patch or a colour change made from this one: same faces */
  faceOffsets: Uint32Array;
  /** a new array exactly when the connectivity changed (a colour change keeps it) */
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
    let ownedBytes = 0; // arrays the store made for this frame, beyond the message's
    if (g.patchPairs) {
      const patched = this.patched(g);
      if (patched) {
        this.topology = patched;
        ownedBytes = patched.corners.byteLength;
      }
    } else if (g.faceOffsets && g.corners) {
      const prev = this.topology;
      // the server sends colours when they changed: without them, the page's still hold when
      // they are as many as the faces
      const keepColours = !g.faceCluster && prev?.faceCluster?.length === g.faceOffsets.length - 1;
      this.topology = {
        revision: g.topologyRevision, serial: ++this.serial, faceOffsets: g.faceOffsets, corners: g.corners,
        faceCluster: g.faceCluster ?? (keepColours ? prev!.faceCluster : null),
        facePiece: g.facePiece ?? (keepColours ? prev!.facePiece : null),
      };
    } else if (g.faceCluster) {
      const prev = this.topology;
      const faces = prev ? prev.faceOffsets.length - 1 : 0;
      if (prev && g.faceCluster.length !== faces) {
        console.error(`studio: frame ${g.frame} has colours for ${g.faceCluster.length} faces, the page's connectivity ${faces}: colours ignored`);
      } else {
        this.topology = {
          revision: g.topologyRevision, serial: ++this.serial, faceOffsets: prev?.faceOffsets ?? EMPTY, corners: prev?.corners ?? EMPTY,
          faceCluster: g.faceCluster, facePiece: g.facePiece,
        };
      }
    }
    const stored: StoredFrame = {
      frame: g.frame, positions: g.positions, vertexCount: g.vertexCount, topology: this.topology,
      points: g.points, highlight: g.highlight, bytes: g.byteLength + ownedBytes,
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

  /**
   * The current topology with a frame's corner patch applied, on a copy of its corners; null (a
   * protocol error, said on the console) when the patch does not fit what the page has.
   */
  private patched(g: GeometryFrame): Topology | null {
    const prev = this.topology;
    const pairs = g.patchPairs!;
    const base = g.patchBase ?? 0;
    const refuse = (why: string): null => {
      console.error(`studio: frame ${g.frame}: corner patch from revision ${base} not applied (${why}); keeping the page's connectivity`);
      return null;
    };
    if (!prev) return refuse("the page has no connectivity");
    if (prev.revision < base) return refuse(`the page's connectivity is of revision ${prev.revision}, older than the patch's base`);
    const faces = prev.faceOffsets.length - 1;
    if (g.faceCount !== faces) return refuse(`the patch is for ${g.faceCount} faces, the page has ${faces}`);
    const corners = prev.corners.slice();
    for (let k = 0; k + 1 < pairs.length; k += 2) {
      const corner = pairs[k]!, vertex = pairs[k + 1]!;
      if (corner >= corners.length || vertex >= g.vertexCount) return refuse(`pair ${k / 2} sets corner ${corner} of ${corners.length} to vertex ${vertex} of ${g.vertexCount}`);
      corners[corner] = vertex;
    }
    if (g.faceCluster && g.faceCluster.length !== faces) return refuse(`its colours are for ${g.faceCluster.length} faces`);
    return {
      revision: g.topologyRevision, serial: ++this.serial, faceOffsets: prev.faceOffsets, corners,
      faceCluster: g.faceCluster ?? prev.faceCluster, facePiece: g.facePiece ?? prev.facePiece,
    };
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
