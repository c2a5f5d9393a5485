// Decoder of the binary geometry frame (docs/design/0016-studio.md, "Geometry is binary"):
// little-endian, 4-byte aligned; every array is a zero-copy view into the message's buffer.

export const FRAME_MAGIC = 0x314d4d46; // "FMM1" read as bytes F M M 1
export const FLAG_CONNECTIVITY = 1;
export const FLAG_COLOURS = 2;
export const FLAG_POINTS = 4;
export const FLAG_HIGHLIGHT = 8;
export const FLAG_CORNER_PATCH = 16;
const HEADER_BYTES = 40;
export const NO_CLUSTER = 0xffffffff;

export interface GeometryFrame {
  frame: number;
  flags: number;
  topologyRevision: number;
  vertexCount: number;
  /** F: the faces of the connectivity, the colours or the patch (0 without any) */
  faceCount: number;
  positions: Float32Array; // 3V
  faceOffsets: Uint32Array | null; // F+1
  corners: Uint32Array | null; // C vertex indices
  /** with a corner patch: the revision from which on the patch applies */
  patchBase: number | null;
  /** with a corner patch: K pairs (corner index, vertex index), set corner to vertex */
  patchPairs: Uint32Array | null; // 2K
  faceCluster: Uint32Array | null; // F
  facePiece: Uint32Array | null; // F
  points: Float32Array | null; // 3P
  highlight: Uint32Array | null; // H vertex indices
  byteLength: number;
}

export class FrameDecodeError extends Error {}

/** Decodes one binary message; throws FrameDecodeError when it does not fit the layout. */
export function decodeGeometryFrame(buffer: ArrayBuffer): GeometryFrame {
  if (buffer.byteLength < HEADER_BYTES) throw new FrameDecodeError(`frame of ${buffer.byteLength} bytes: shorter than its header`);
  const head = new DataView(buffer, 0, HEADER_BYTES);
  const magic = head.getUint32(0, true);
  if (magic !== FRAME_MAGIC) throw new FrameDecodeError(`bad magic 0x${magic.toString(16)}`);
  const flags = head.getUint32(4, true);
  const frame = Number(head.getBigInt64(8, true));
  const V = head.getUint32(16, true);
  const F = head.getUint32(20, true);
  const C = head.getUint32(24, true);
  const P = head.getUint32(28, true);
  const H = head.getUint32(32, true);
  const topologyRevision = head.getUint32(36, true);

  const hasConnectivity = (flags & FLAG_CONNECTIVITY) !== 0;
  const hasPatch = (flags & FLAG_CORNER_PATCH) !== 0;
  const hasColours = (flags & FLAG_COLOURS) !== 0;
  if (hasConnectivity && hasPatch) throw new FrameDecodeError(`frame ${frame}: flags ${flags} carry both full connectivity and a corner patch`);
  if (!hasConnectivity && !hasPatch && !hasColours && F !== 0) throw new FrameDecodeError(`frame ${frame}: ${F} faces but neither connectivity, a patch nor colours`);
  if (!hasConnectivity && !hasPatch && C !== 0) throw new FrameDecodeError(`frame ${frame}: ${C} corners but neither connectivity nor a patch`);

  let offset = HEADER_BYTES;
  const layoutBytes = HEADER_BYTES + 4 * (3 * V + (hasConnectivity ? F + 1 + C : 0) + (hasPatch ? 1 + 2 * C : 0) + (hasColours ? 2 * F : 0) +
    ((flags & FLAG_POINTS) !== 0 ? 3 * P : 0) + ((flags & FLAG_HIGHLIGHT) !== 0 ? H : 0));
  if (layoutBytes > buffer.byteLength) throw new FrameDecodeError(`frame ${frame}: ${buffer.byteLength} bytes, layout needs at least ${layoutBytes}`);
  if (layoutBytes < buffer.byteLength) throw new FrameDecodeError(`frame ${frame}: ${buffer.byteLength} bytes, its header says ${layoutBytes}`);
  const take = <T extends Float32Array | Uint32Array>(make: (b: ArrayBuffer, o: number, n: number) => T, n: number): T => {
    const view = make(buffer, offset, n);
    offset += n * 4;
    return view;
  };
  const f32 = (b: ArrayBuffer, o: number, n: number) => new Float32Array(b, o, n);
  const u32 = (b: ArrayBuffer, o: number, n: number) => new Uint32Array(b, o, n);

  const positions = take(f32, 3 * V);
  const faceOffsets = hasConnectivity ? take(u32, F + 1) : null;
  const corners = hasConnectivity ? take(u32, C) : null;
  // the two ends are enough to catch a header and arrays that disagree; the rest is the server's
  if (faceOffsets && (faceOffsets[0] !== 0 || faceOffsets[F] !== C)) throw new FrameDecodeError(`frame ${frame}: face offsets run from ${faceOffsets[0]} to ${faceOffsets[F]}, not 0 to ${C} corners`);
  const patchBase = hasPatch ? take(u32, 1)[0]! : null;
  const patchPairs = hasPatch ? take(u32, 2 * C) : null;
  const faceCluster = hasColours ? take(u32, F) : null;
  const facePiece = hasColours ? take(u32, F) : null;
  const points = (flags & FLAG_POINTS) !== 0 ? take(f32, 3 * P) : null;
  const highlight = (flags & FLAG_HIGHLIGHT) !== 0 ? take(u32, H) : null;
  return {
    frame, flags, topologyRevision, vertexCount: V, faceCount: F, positions, faceOffsets, corners, patchBase, patchPairs,
    faceCluster, facePiece, points, highlight, byteLength: buffer.byteLength,
  };
}

/** The face each triangle of triangulateFans comes from. */
export function triangleFaces(faceOffsets: Uint32Array, triangleCount: number): Uint32Array {
  const out = new Uint32Array(triangleCount);
  let k = 0;
  for (let f = 0; f + 1 < faceOffsets.length; ++f) {
    for (let n = faceOffsets[f + 1]! - faceOffsets[f]! - 2; n > 0; --n) out[k++] = f;
  }
  return out;
}

/** How many triangles triangulateFans makes of these faces (without making them). */
export function fanTriangleCount(faceOffsets: Uint32Array): number {
  let triangles = 0;
  for (let f = 0; f + 1 < faceOffsets.length; ++f) triangles += Math.max(0, faceOffsets[f + 1]! - faceOffsets[f]! - 2);
  return triangles;
}

/** Polygons (face offsets + corners) triangulated as fans: three vertex indices per triangle. */
export function triangulateFans(faceOffsets: Uint32Array, corners: Uint32Array): Uint32Array {
  const faces = faceOffsets.length - 1;
  const out = new Uint32Array(fanTriangleCount(faceOffsets) * 3);
  let k = 0;
  for (let f = 0; f < faces; ++f) {
    const a = faceOffsets[f]!;
    const b = faceOffsets[f + 1]!;
    const first = corners[a]!;
    for (let i = a + 1; i + 1 < b; ++i) {
      out[k++] = first;
      out[k++] = corners[i]!;
      out[k++] = corners[i + 1]!;
    }
  }
  return out;
}

export const NO_FACE = 0xffffffff;

/** For each vertex, the last face with a corner at it (NO_FACE: none): the face whose colour it takes when vertices are shared. */
export function vertexFaces(vertexCount: number, faceOffsets: Uint32Array, corners: Uint32Array): Uint32Array {
  const out = new Uint32Array(vertexCount).fill(NO_FACE);
  for (let f = 0; f + 1 < faceOffsets.length; ++f) {
    for (let i = faceOffsets[f]!, e = faceOffsets[f + 1]!; i < e; ++i) {
      const v = corners[i]!;
      if (v < vertexCount) out[v] = f;
    }
  }
  return out;
}

/** The same faces: one array (a patch or a colour change keeps it), or equal offsets (the server resent them whole). */
export function sameFaceOffsets(a: Uint32Array, b: Uint32Array): boolean {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) return false;
  return true;
}

/** The corners `to` holds that `from` does not, as pairs (corner, vertex); null past `most` of them or for arrays of different lengths. */
export function cornerChanges(from: Uint32Array, to: Uint32Array, most: number): Uint32Array | null {
  if (from.length !== to.length) return null;
  if (from === to) return new Uint32Array(0);
  const pairs: number[] = [];
  for (let i = 0; i < to.length; ++i) {
    if (from[i] === to[i]) continue;
    if (pairs.length >= 2 * most) return null;
    pairs.push(i, to[i]!);
  }
  return Uint32Array.from(pairs);
}
