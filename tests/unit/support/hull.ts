// The area of the convex hull of points in a plane (Andrew's monotone chain),
// for footprint checks in the unit and end-to-end tests alike.

export function convexHullArea(points: readonly (readonly [number, number])[]): number {
  // On a 1e-9 grid first: rounding noise (−1e-16 for 0) must not reorder the points along a side.
  const grid = (x: number) => Math.round(x * 1e9) / 1e9;
  const sorted = points.map(([x, y]) => [grid(x), grid(y)] as const).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const turn = (o: readonly number[], a: readonly number[], b: readonly number[]) =>
    (a[0]! - o[0]!) * (b[1]! - o[1]!) - (a[1]! - o[1]!) * (b[0]! - o[0]!);
  const half = (list: readonly (readonly [number, number])[]) => {
    const h: (readonly [number, number])[] = [];
    for (const p of list) {
      while (h.length >= 2 && turn(h[h.length - 2]!, h[h.length - 1]!, p) <= 1e-12) h.pop();
      h.push(p);
    }
    return h.slice(0, -1);
  };
  const hull = [...half(sorted), ...half([...sorted].reverse())];
  let twice = 0;
  for (let k = 0; k < hull.length; k++) {
    const [p, q] = [hull[k]!, hull[(k + 1) % hull.length]!];
    twice += p[0] * q[1] - p[1] * q[0];
  }
  return Math.abs(twice) / 2;
}
