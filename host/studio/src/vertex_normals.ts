// Per-vertex normals of an indexed triangle mesh, in place, for per-vertex lighting: the sum of
// each vertex's triangles' cross products (area weighted), normalised. Plain typed arrays (three's
// computeVertexNormals, through Vector3 objects, took 7 to 10 ms a frame for a level of detail of
// 24,000 triangles; this takes well under one).

export function computeVertexNormals(index: ArrayLike<number>, positions: Float32Array, normals: Float32Array): void {
  normals.fill(0);
  for (let t = 0; t + 2 < index.length; t += 3) {
    const a = 3 * index[t]!, b = 3 * index[t + 1]!, c = 3 * index[t + 2]!;
    const ux = positions[b]! - positions[a]!, uy = positions[b + 1]! - positions[a + 1]!, uz = positions[b + 2]! - positions[a + 2]!;
    const vx = positions[c]! - positions[a]!, vy = positions[c + 1]! - positions[a + 1]!, vz = positions[c + 2]! - positions[a + 2]!;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const v of [a, b, c]) {
      normals[v] += nx;
      normals[v + 1] += ny;
      normals[v + 2] += nz;
    }
  }
  for (let v = 0; v + 2 < normals.length; v += 3) {
    const x = normals[v]!, y = normals[v + 1]!, z = normals[v + 2]!;
    const len = Math.sqrt(x * x + y * y + z * z);
    if (len > 0) {
      normals[v] = x / len;
      normals[v + 1] = y / len;
      normals[v + 2] = z / len;
    } else {
      normals[v + 2] = 1; // a vertex of no triangle: any unit vector
    }
  }
}
