// Reading a folded paper's geometry from the real solver's buffers: faces
// as world polygons, the faces over a point, footprints, crease kinds at a
// vertex. For tests that check what a model looks like, not just its hash.

import { convexHullArea } from './hull';
import { faceLoops } from '../../../web/solver/model-buffers';
import { solverLimits, type Paper } from '../../../web/solver/paper';

export interface FaceGeometry {
  face: number;
  vertices: number[];
  world: [number, number, number][];
  /** Unit front normal (Newell). */
  normal: [number, number, number];
}

export function faceGeometry(paper: Paper): FaceGeometry[] {
  const pos = paper.positionsF64();
  const out: FaceGeometry[] = [];
  for (const [face, loop] of faceLoops(paper.faceVertices()).entries()) {
    const vertices = Array.from(loop);
    const n = vertices.length;
    const world = vertices.map((v) => [pos[3 * v]!, pos[3 * v + 1]!, pos[3 * v + 2]!] as [number, number, number]);
    const normal: [number, number, number] = [0, 0, 0];
    for (let k = 0; k < n; k++) {
      const [p, q] = [world[k]!, world[(k + 1) % n]!];
      normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
      normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
      normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    const length = Math.hypot(...normal);
    out.push({ face, vertices, world, normal: normal.map((x) => x / length) as [number, number, number] });
  }
  return out;
}

const dot = (a: readonly number[], b: readonly number[]) => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
const sub = (a: readonly number[], b: readonly number[]) => [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!];
const cross = (a: readonly number[], b: readonly number[]) => [
  a[1]! * b[2]! - a[2]! * b[1]!,
  a[2]! * b[0]! - a[0]! * b[2]!,
  a[0]! * b[1]! - a[1]! * b[0]!,
];

/**
 * The largest way any face fails to be a flat convex polygon turning
 * counter-clockwise about its own front normal: the distance of a vertex
 * from the face's plane, or how far a corner turns the wrong way.
 */
export function worstFaceDefect(paper: Paper): number {
  let worst = 0;
  for (const f of faceGeometry(paper)) {
    const n = f.world.length;
    for (const p of f.world) worst = Math.max(worst, Math.abs(dot(sub(p, f.world[0]!), f.normal)));
    for (let k = 0; k < n; k++) {
      const [a, b, c] = [f.world[k]!, f.world[(k + 1) % n]!, f.world[(k + 2) % n]!];
      const turn = dot(cross(sub(b, a), sub(c, b)), f.normal);
      worst = Math.max(worst, -turn);
    }
  }
  return worst;
}

function insideXY(world: readonly (readonly number[])[], x: number, y: number): boolean {
  let sign = 0;
  for (let k = 0; k < world.length; k++) {
    const [p, q] = [world[k]!, world[(k + 1) % world.length]!];
    const c = (q[0]! - p[0]!) * (y - p[1]!) - (q[1]! - p[1]!) * (x - p[0]!);
    if (Math.abs(c) < 1e-12) return false;
    if (sign === 0) sign = Math.sign(c);
    else if (Math.sign(c) !== sign) return false;
  }
  return true;
}

/** How many faces lie over the point (x, y) seen along z (its number of layers). */
export function layersAt(paper: Paper, x: number, y: number): number {
  return faceGeometry(paper).filter((f) => insideXY(f.world, x, y)).length;
}

/** Area of the convex hull of every vertex, seen along z. */
export function hullAreaXY(paper: Paper): number {
  const pos = paper.positionsF64();
  // On a 1e-9 grid, once each: spring noise must not order nearly equal points.
  const keys = new Set<string>();
  const points: [number, number][] = [];
  for (let v = 0; v < pos.length / 3; v++) {
    const p: [number, number] = [Math.round(pos[3 * v]! * 1e9) / 1e9 + 0, Math.round(pos[3 * v + 1]! * 1e9) / 1e9 + 0];
    if (!keys.has(`${p}`)) points.push(p);
    keys.add(`${p}`);
  }
  return convexHullArea(points);
}

/** [mountains, valleys] among the creases meeting at the vertex at crease-pattern point (u, v). */
export function creaseKindsAt(paper: Paper, u: number, v: number): [number, number] {
  const cp = paper.creasePatternPositionsF64();
  let vertex = -1;
  for (let k = 0; k < cp.length / 2; k++) if (Math.hypot(cp[2 * k]! - u, cp[2 * k + 1]! - v) < 1e-6) vertex = k;
  if (vertex < 0) throw new Error(`no vertex at (${u}, ${v})`);
  const edges = paper.edges();
  let [mountains, valleys] = [0, 0];
  for (let e = 0; e < edges.length / 3; e++) {
    if (edges[3 * e] !== vertex && edges[3 * e + 1] !== vertex) continue;
    if (edges[3 * e + 2] === 2) mountains++;
    if (edges[3 * e + 2] === 3) valleys++;
  }
  return [mountains, valleys];
}

/**
 * The interior vertices (as crease-pattern points) where Maekawa's theorem
 * fails — |mountains − valleys| ≠ 2 among the folded creases meeting there.
 * Every vertex of a flat fold with a folded crease must pass.
 */
export function maekawaFailures(paper: Paper): [number, number][] {
  const edges = paper.edges();
  const faces = paper.edgeFaces();
  const cp = paper.creasePatternPositionsF64();
  const counts = new Map<number, [number, number]>();
  const border = new Set<number>();
  for (let e = 0; e < edges.length / 3; e++) {
    for (const v of [edges[3 * e]!, edges[3 * e + 1]!]) {
      const c = counts.get(v) ?? [0, 0];
      if (edges[3 * e + 2] === 2) c[0]++;
      if (edges[3 * e + 2] === 3) c[1]++;
      counts.set(v, c);
      if (faces[2 * e + 1] === solverLimits().NO_FACE) border.add(v);
    }
  }
  return [...counts]
    .filter(([v, [m, vv]]) => !border.has(v) && m + vv > 0 && Math.abs(m - vv) !== 2)
    .map(([v]) => [cp[2 * v]!, cp[2 * v + 1]!]);
}
