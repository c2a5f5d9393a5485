// Well-separated colours for clusters and pieces (golden-angle hues, alternating lightness).

const cache = new Map<number, [number, number, number]>();

function hslToRgb(h: number, s: number, l: number): [number, number, number] {
  const k = (n: number) => (n + h * 12) % 12;
  const a = s * Math.min(l, 1 - l);
  const f = (n: number) => l - a * Math.max(-1, Math.min(k(n) - 3, Math.min(9 - k(n), 1)));
  return [f(0), f(8), f(4)];
}

/** An RGB colour (0..1) for an id; 0xFFFFFFFF (no cluster) is grey. */
export function paletteColour(id: number): [number, number, number] {
  if (id === 0xffffffff) return [0.55, 0.55, 0.55];
  let c = cache.get(id);
  if (!c) {
    const hue = (0.08 + id * 0.618033988749895) % 1;
    const light = [0.55, 0.42, 0.66][id % 3]!;
    c = hslToRgb(hue, 0.72, light);
    cache.set(id, c);
  }
  return c;
}
