// Snapping for the ends of a fold line (paper §3.3), as a pure function:
// screen-space geometry in, the snapped point and guide data out. A renderer
// draws the guide; nothing here knows the DOM or the camera.
//
// Order of preference, each tried only when the ones before found nothing
// within the threshold (CSS pixels, so constant at any zoom):
//   1. a vertex;
//   2. a point dividing an edge into n equal parts, n = 2, then 4, then 3
//      (unless an angle ray of 3. crosses an edge nearer the cursor);
//   3. when the line starts at a vertex: a direction dividing the angle
//      between consecutive edges there (the sector the cursor is in) into n
//      equal parts, n = 2, 4, 3 — the cursor is projected onto that ray, and
//      lands on an edge where the ray crosses one close by;
//   4. the nearest point of an edge, so that a line end can land on it;
//   5. nothing: the cursor itself ("free").
//
// Edge fractions are fractions of the paper's length, not of the edge's length
// on screen: under perspective the two differ, and the crease must go through
// the true midpoint. Each edge end may carry its clip-space w (the depth along
// the view axis; 1 under an orthographic camera), and screen points are
// interpolated perspective-correctly with it.

export interface ScreenPoint {
  readonly x: number;
  readonly y: number;
}

/** A point on the unfolded sheet (crease-pattern coordinates). */
export type Vec2 = readonly [number, number];

export interface SnapVertex {
  id: number;
  /** Where the vertex is on screen, CSS pixels. */
  screen: ScreenPoint;
  creasePattern: Vec2;
}

export interface SnapEdgeEnd {
  vertex: number;
  screen: ScreenPoint;
  creasePattern: Vec2;
  /** Clip-space w of this end (perspective depth); omit or 1 for an orthographic camera. */
  w?: number;
}

export interface SnapEdge {
  id: number;
  a: SnapEdgeEnd;
  b: SnapEdgeEnd;
}

/** The visible (topmost) vertices and edges, projected to the screen. */
export interface ScreenGeometry {
  vertices: readonly SnapVertex[];
  edges: readonly SnapEdge[];
}

/** The start of the line when it snapped to a vertex: the directions of the edges there, on screen. */
export interface SnapStart {
  vertex: number;
  point: ScreenPoint;
  /** Screen directions (any length) of the visible edges incident to the vertex, pointing away from it. */
  directions: readonly ScreenPoint[];
}

export type Division = 2 | 4 | 3;

/** Divisions in order of priority (paper §3.3). */
export const divisionPriority: readonly Division[] = [2, 4, 3];

export const defaultSnapThresholdPx = 10;

export interface Segment {
  from: ScreenPoint;
  to: ScreenPoint;
}

export type SnapGuide =
  | { kind: 'vertex'; vertex: number; at: ScreenPoint }
  | {
      kind: 'division';
      edge: number;
      n: Division;
      k: number;
      /** "1/2", "1/4", "3/4", "1/3", "2/3": k/n from the edge's end a. */
      label: string;
      /** k / n: the fraction of the paper's edge length from end a. */
      t: number;
      at: ScreenPoint;
      /** The whole edge on screen, for drawing the guide along it. */
      segment: Segment;
    }
  | {
      kind: 'angle';
      vertex: number;
      n: Division;
      k: number;
      /** "1/2", "1/4", …: the share of the sector's angle from its first edge. */
      label: string;
      /** The guide ray from the start vertex through the snapped point. */
      ray: Segment;
      at: ScreenPoint;
      /** Set when the snapped point is where the ray crosses an edge. */
      onEdge: { edge: number; t: number } | null;
    }
  | { kind: 'edge'; edge: number; t: number; at: ScreenPoint; segment: Segment }
  | { kind: 'free'; at: ScreenPoint };

export interface SnapResult {
  /** The point to use, CSS pixels. */
  point: ScreenPoint;
  /** The crease-pattern point, when the snap knows it (vertex, division, edge, angle ∩ edge). */
  creasePattern: Vec2 | null;
  guide: SnapGuide;
}

export interface SnapInput {
  cursor: ScreenPoint;
  geometry: ScreenGeometry;
  /** The start of the line when it is at a vertex (enables the angle sections). */
  start?: SnapStart | null;
  /** CSS pixels; default {@link defaultSnapThresholdPx}. */
  thresholdPx?: number;
  /** False while the snapping modifier is held: the cursor is returned as is. */
  enabled?: boolean;
}

export function snapPoint(input: SnapInput): SnapResult {
  const { cursor, geometry } = input;
  const threshold = input.thresholdPx ?? defaultSnapThresholdPx;
  if (input.enabled === false) return free(cursor);
  const vertex = snapToVertex(cursor, geometry, threshold);
  if (vertex) return vertex;
  const division = snapToDivision(cursor, geometry, threshold);
  const angle = input.start ? snapToAngle(cursor, input.start, geometry, threshold) : null;
  // A division and an angle ray crossing an edge both close by (a bisector
  // that meets an edge a pixel from its middle): the one the cursor is at.
  if (division && angle?.guide.kind === 'angle' && angle.guide.onEdge) {
    return distance(cursor, angle.point) < distance(cursor, division.point) ? angle : division;
  }
  return division ?? angle ?? snapToEdge(cursor, geometry, threshold) ?? free(cursor);
}

/**
 * Vertices this close on screen (CSS px) are one corner to the eye: the
 * corners of several layers lying on one another (a folded base's open
 * corner, a flap folded over at its corner).
 */
export const coincidentVertexPx = 0.5;

/**
 * The angle-section input for a line starting at vertex `vertex`, from the
 * visible geometry; null if the vertex is not visible. The directions are
 * those of every visible edge that ends at the corner seen there, whichever
 * layer's vertex it ends at: a flap folded over at the corner shows its own
 * edges there, and the layer beside it its own.
 */
export function snapStartAt(vertex: number, geometry: ScreenGeometry): SnapStart | null {
  const v = geometry.vertices.find((candidate) => candidate.id === vertex);
  if (!v) return null;
  const here = (end: SnapEdgeEnd) => end.vertex === vertex || distance(end.screen, v.screen) <= coincidentVertexPx;
  const directions: ScreenPoint[] = [];
  for (const edge of geometry.edges) {
    if (here(edge.a)) directions.push(minus(edge.b.screen, edge.a.screen));
    else if (here(edge.b)) directions.push(minus(edge.a.screen, edge.b.screen));
  }
  return { vertex, point: v.screen, directions };
}

/** The start info for whatever the line's start snapped to: angle sections only start at a vertex. */
export function snapStartFor(snap: SnapResult, geometry: ScreenGeometry): SnapStart | null {
  return snap.guide.kind === 'vertex' ? snapStartAt(snap.guide.vertex, geometry) : null;
}

// ------------------------------------------------------------------ the rules

function snapToVertex(cursor: ScreenPoint, geometry: ScreenGeometry, threshold: number): SnapResult | null {
  let best: SnapVertex | null = null;
  let bestDistance = threshold;
  for (const v of geometry.vertices) {
    const d = distance(cursor, v.screen);
    if (d <= bestDistance) {
      best = v;
      bestDistance = d;
    }
  }
  if (!best) return null;
  return { point: best.screen, creasePattern: best.creasePattern, guide: { kind: 'vertex', vertex: best.id, at: best.screen } };
}

/** The k of each n that are not already a point of a higher-priority n (2/4 is 1/2). */
function divisionSteps(n: Division): number[] {
  return n === 4 ? [1, 3] : n === 2 ? [1] : [1, 2];
}

function snapToDivision(cursor: ScreenPoint, geometry: ScreenGeometry, threshold: number): SnapResult | null {
  for (const n of divisionPriority) {
    let best: SnapResult | null = null;
    let bestDistance = threshold;
    for (const edge of geometry.edges) {
      for (const k of divisionSteps(n)) {
        const t = k / n;
        const at = screenAt(edge, t);
        const d = distance(cursor, at);
        if (d <= bestDistance) {
          bestDistance = d;
          best = {
            point: at,
            creasePattern: creasePatternAt(edge, t),
            guide: { kind: 'division', edge: edge.id, n, k, label: `${k}/${n}`, t, at, segment: segmentOf(edge) },
          };
        }
      }
    }
    if (best) return best;
  }
  return null;
}

function snapToAngle(cursor: ScreenPoint, start: SnapStart, geometry: ScreenGeometry, threshold: number): SnapResult | null {
  const c = minus(cursor, start.point);
  if (Math.hypot(c.x, c.y) < 1e-9) return null;
  const sector = sectorContaining(start.directions, Math.atan2(c.y, c.x));
  if (!sector) return null;
  for (const n of divisionPriority) {
    let best: { k: number; along: number; direction: ScreenPoint } | null = null;
    let bestDistance = threshold;
    for (const k of divisionSteps(n)) {
      const angle = sector.from + (k * sector.width) / n;
      const direction = { x: Math.cos(angle), y: Math.sin(angle) };
      const along = c.x * direction.x + c.y * direction.y;
      if (along <= 0) continue;
      const off = Math.abs(c.x * direction.y - c.y * direction.x);
      if (off <= bestDistance) {
        bestDistance = off;
        best = { k, along, direction };
      }
    }
    if (!best) continue;
    const projected = { x: start.point.x + best.along * best.direction.x, y: start.point.y + best.along * best.direction.y };
    const crossing = nearestCrossing(start.point, best.direction, cursor, geometry, threshold);
    const at = crossing ? crossing.at : projected;
    return {
      point: at,
      creasePattern: crossing ? creasePatternAt(crossing.edge, crossing.t) : null,
      guide: {
        kind: 'angle',
        vertex: start.vertex,
        n,
        k: best.k,
        label: `${best.k}/${n}`,
        ray: { from: start.point, to: at },
        at,
        onEdge: crossing ? { edge: crossing.edge.id, t: crossing.t } : null,
      },
    };
  }
  return null;
}

/**
 * The sector between consecutive edge directions that contains `angle`
 * (radians, screen space): its first edge's angle and its width. With one
 * direction the sector is the whole turn; with none there is no sector.
 */
function sectorContaining(directions: readonly ScreenPoint[], angle: number): { from: number; width: number } | null {
  const angles = directions
    .filter((d) => Math.hypot(d.x, d.y) > 1e-9)
    .map((d) => Math.atan2(d.y, d.x))
    .sort((a, b) => a - b)
    .filter((a, i, all) => i === 0 || a - all[i - 1]! > 1e-9);
  if (angles.length === 0) return null;
  const last = angles[angles.length - 1]!;
  if (angles.length === 1 || last - angles[0]! > 2 * Math.PI - 1e-9) return { from: angles[0]!, width: 2 * Math.PI };
  for (let i = 0; i < angles.length; i++) {
    const from = angles[i]!;
    const to = i + 1 < angles.length ? angles[i + 1]! : angles[0]! + 2 * Math.PI;
    const a = wrapFrom(angle, from);
    if (a < to) return { from, width: to - from };
  }
  return null; // unreachable: the sectors cover the whole turn
}

/** `angle` shifted by whole turns into [from, from + 2π). */
function wrapFrom(angle: number, from: number): number {
  const turn = 2 * Math.PI;
  return from + ((((angle - from) % turn) + turn) % turn);
}

/** Where the ray from `origin` along unit `direction` crosses an edge within `threshold` of the cursor, nearest first. */
function nearestCrossing(
  origin: ScreenPoint,
  direction: ScreenPoint,
  cursor: ScreenPoint,
  geometry: ScreenGeometry,
  threshold: number,
): { edge: SnapEdge; t: number; at: ScreenPoint } | null {
  let best: { edge: SnapEdge; t: number; at: ScreenPoint } | null = null;
  let bestDistance = threshold;
  for (const edge of geometry.edges) {
    const e = minus(edge.b.screen, edge.a.screen);
    const denominator = direction.x * e.y - direction.y * e.x;
    if (Math.abs(denominator) < 1e-12) continue; // parallel
    const w = minus(edge.a.screen, origin);
    const along = (w.x * e.y - w.y * e.x) / denominator;
    const s = (w.x * direction.y - w.y * direction.x) / denominator;
    if (along <= 1e-9 || s < 0 || s > 1) continue;
    const at = { x: origin.x + along * direction.x, y: origin.y + along * direction.y };
    const d = distance(cursor, at);
    if (d <= bestDistance) {
      bestDistance = d;
      best = { edge, t: paperFraction(edge, s), at };
    }
  }
  return best;
}

function snapToEdge(cursor: ScreenPoint, geometry: ScreenGeometry, threshold: number): SnapResult | null {
  let best: SnapResult | null = null;
  let bestDistance = threshold;
  for (const edge of geometry.edges) {
    const e = minus(edge.b.screen, edge.a.screen);
    const lengthSquared = e.x * e.x + e.y * e.y;
    if (lengthSquared < 1e-18) continue;
    const w = minus(cursor, edge.a.screen);
    const s = Math.min(1, Math.max(0, (w.x * e.x + w.y * e.y) / lengthSquared));
    const at = { x: edge.a.screen.x + s * e.x, y: edge.a.screen.y + s * e.y };
    const d = distance(cursor, at);
    if (d <= bestDistance) {
      bestDistance = d;
      const t = paperFraction(edge, s);
      best = { point: at, creasePattern: creasePatternAt(edge, t), guide: { kind: 'edge', edge: edge.id, t, at, segment: segmentOf(edge) } };
    }
  }
  return best;
}

function free(cursor: ScreenPoint): SnapResult {
  const at = { x: cursor.x, y: cursor.y };
  return { point: at, creasePattern: null, guide: { kind: 'free', at } };
}

// ------------------------------------------------------------------ perspective-correct fractions

/**
 * The screen point at paper fraction t along the edge. The world point
 * (1−t)·A + t·B has clip coordinates (1−t)·Ac + t·Bc, and Ac.xy = wa·a, so on
 * screen it is ((1−t)·wa·a + t·wb·b) / ((1−t)·wa + t·wb).
 */
export function screenAt(edge: SnapEdge, t: number): ScreenPoint {
  const ia = (1 - t) * (edge.a.w ?? 1);
  const ib = t * (edge.b.w ?? 1);
  const sum = ia + ib;
  return { x: (ia * edge.a.screen.x + ib * edge.b.screen.x) / sum, y: (ia * edge.a.screen.y + ib * edge.b.screen.y) / sum };
}

/** The inverse of {@link screenAt}: the paper fraction of screen fraction s, t = (s/wb) / ((1−s)/wa + s/wb) (attributes interpolate linearly in 1/w). */
export function paperFraction(edge: SnapEdge, s: number): number {
  const wa = edge.a.w ?? 1;
  const wb = edge.b.w ?? 1;
  return (s * wa) / ((1 - s) * wb + s * wa);
}

function creasePatternAt(edge: SnapEdge, t: number): Vec2 {
  const a = edge.a.creasePattern;
  const b = edge.b.creasePattern;
  return [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
}

function segmentOf(edge: SnapEdge): Segment {
  return { from: edge.a.screen, to: edge.b.screen };
}

function minus(a: ScreenPoint, b: ScreenPoint): ScreenPoint {
  return { x: a.x - b.x, y: a.y - b.y };
}

function distance(a: ScreenPoint, b: ScreenPoint): number {
  return Math.hypot(a.x - b.x, a.y - b.y);
}
