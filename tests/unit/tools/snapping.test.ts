import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  paperFraction,
  screenAt,
  snapPoint,
  snapStartAt,
  snapStartFor,
  type ScreenGeometry,
  type ScreenPoint,
  type SnapEdge,
} from '../../../web/tools/snapping';
import { squareGeometry } from './support/fake-context';

// The unit square seen from above, 100 px per unit: corners at (100,300),
// (200,300), (200,200), (100,200); edge 0 is the bottom side, (100,300)→(200,300).
const square = squareGeometry();

function snap(x: number, y: number, extra: Partial<Parameters<typeof snapPoint>[0]> = {}) {
  return snapPoint({ cursor: { x, y }, geometry: square, ...extra });
}

function polar(origin: ScreenPoint, degrees: number, distance: number, offset = 0): ScreenPoint {
  const a = (degrees * Math.PI) / 180;
  // `offset` is perpendicular to the direction.
  return { x: origin.x + distance * Math.cos(a) - offset * Math.sin(a), y: origin.y + distance * Math.sin(a) + offset * Math.cos(a) };
}

describe('snapping to vertices', () => {
  it('snaps to a vertex within the threshold and gives its crease-pattern point', () => {
    const r = snap(105, 297);
    expect(r.guide).toEqual({ kind: 'vertex', vertex: 0, at: { x: 100, y: 300 } });
    expect(r.point).toEqual({ x: 100, y: 300 });
    expect(r.creasePattern).toEqual([0, 0]);
  });

  it('measures the threshold in the pixels given: 5.8 px away snaps at 10 px, not at 5 px', () => {
    expect(snap(105, 297, { thresholdPx: 10 }).guide.kind).toBe('vertex');
    expect(snap(105, 297, { thresholdPx: 5 }).guide.kind).not.toBe('vertex');
  });

  it('picks the nearest of several vertices within the threshold', () => {
    const geometry: ScreenGeometry = {
      vertices: [
        { id: 7, screen: { x: 0, y: 0 }, creasePattern: [0, 0] },
        { id: 8, screen: { x: 8, y: 0 }, creasePattern: [1, 0] },
      ],
      edges: [],
    };
    const r = snapPoint({ cursor: { x: 5, y: 0 }, geometry });
    expect(r.guide.kind === 'vertex' && r.guide.vertex).toBe(8);
  });

  it('prefers a vertex to a nearer edge midpoint', () => {
    // A 16 px edge: its end 5 px away, its midpoint 3 px away.
    const geometry: ScreenGeometry = {
      vertices: [{ id: 0, screen: { x: 0, y: 0 }, creasePattern: [0, 0] }],
      edges: [{ id: 0, a: { vertex: 0, screen: { x: 0, y: 0 }, creasePattern: [0, 0] }, b: { vertex: 1, screen: { x: 16, y: 0 }, creasePattern: [1, 0] } }],
    };
    expect(snapPoint({ cursor: { x: 5, y: 0 }, geometry }).guide.kind).toBe('vertex');
  });
});

describe('snapping to edge divisions', () => {
  it('snaps to the midpoint of an edge, labelled 1/2', () => {
    const r = snap(153, 304);
    expect(r.guide).toMatchObject({ kind: 'division', edge: 0, n: 2, k: 1, label: '1/2', t: 0.5 });
    expect(r.point).toEqual({ x: 150, y: 300 });
    expect(r.creasePattern).toEqual([0.5, 0]);
  });

  it('snaps to the quarter points, labelled 1/4 and 3/4', () => {
    const quarter = snap(127, 303);
    expect(quarter.guide).toMatchObject({ kind: 'division', n: 4, k: 1, label: '1/4' });
    expect(quarter.point).toEqual({ x: 125, y: 300 });
    expect(quarter.creasePattern).toEqual([0.25, 0]);
    const threeQuarters = snap(176, 302);
    expect(threeQuarters.guide).toMatchObject({ kind: 'division', n: 4, k: 3, label: '3/4' });
    expect(threeQuarters.creasePattern).toEqual([0.75, 0]);
  });

  it('snaps to the third points, labelled 1/3 and 2/3, on any edge', () => {
    const third = snap(134, 305);
    expect(third.guide).toMatchObject({ kind: 'division', edge: 0, n: 3, k: 1, label: '1/3' });
    expect(third.point.x).toBeCloseTo(100 + 100 / 3, 12);
    expect(third.creasePattern![0]).toBeCloseTo(1 / 3, 12);
    // The right side runs (200,300) → (200,200): its 2/3 point is at y = 233.3, crease pattern (1, 2/3).
    const right = snap(203, 236);
    expect(right.guide).toMatchObject({ kind: 'division', edge: 1, n: 3, k: 2, label: '2/3' });
    expect(right.creasePattern![0]).toBe(1);
    expect(right.creasePattern![1]).toBeCloseTo(2 / 3, 12);
  });

  it('gives 1/4 priority over a nearer 1/3, and 1/2 over a nearer 1/4', () => {
    // x = 131: the 1/3 point (133.3) is 2.3 px away, the 1/4 point (125) 6 px.
    expect(snap(131, 300).guide).toMatchObject({ kind: 'division', n: 4, k: 1 });
    // A short edge, 24 px: 1/2 at 12, 1/4 at 6. The cursor at 7 is 1 px from 1/4, 5 px from 1/2.
    const geometry: ScreenGeometry = {
      vertices: [],
      edges: [{ id: 3, a: { vertex: 0, screen: { x: 0, y: 0 }, creasePattern: [0, 0] }, b: { vertex: 1, screen: { x: 24, y: 0 }, creasePattern: [1, 0] } }],
    };
    expect(snapPoint({ cursor: { x: 7, y: 0 }, geometry }).guide).toMatchObject({ kind: 'division', n: 2 });
    // With a threshold of 3 px the midpoint is out of reach, and 1/4 wins.
    expect(snapPoint({ cursor: { x: 7, y: 0 }, geometry, thresholdPx: 3 }).guide).toMatchObject({ kind: 'division', n: 4 });
  });

  it('under perspective, snaps to the true midpoint of the paper, not the midpoint on screen', () => {
    // A pinhole camera at the origin looking down −z, 100 px per unit at depth 1.
    const project = (p: readonly [number, number, number]): ScreenPoint => ({ x: (100 * p[0]) / -p[2], y: (100 * p[1]) / -p[2] });
    const A = [0, 0, -1] as const;
    const B = [1, 0, -3] as const;
    const edge: SnapEdge = {
      id: 0,
      a: { vertex: 0, screen: project(A), creasePattern: [0, 0], w: 1 },
      b: { vertex: 1, screen: project(B), creasePattern: [1, 0], w: 3 },
    };
    const worldMidpoint = project([0.5, 0, -2]); // x = 25 on screen; the screen midpoint is at 16.7
    const r = snapPoint({ cursor: { x: 24, y: 1 }, geometry: { vertices: [], edges: [edge] } });
    expect(r.guide).toMatchObject({ kind: 'division', n: 2 });
    expect(r.point.x).toBeCloseTo(worldMidpoint.x, 12);
    expect(r.creasePattern).toEqual([0.5, 0]);
    // And the screen midpoint is the paper's quarter point seen from there, which is not at the world midpoint.
    expect(screenAt(edge, 0.25).x).toBeCloseTo(project([0.25, 0, -1.5]).x, 12);
    expect(paperFraction(edge, 0.75)).toBeCloseTo(0.5, 12);
  });
});

describe('snapping to angle sections at the start vertex', () => {
  // The corner (0,0) at (100,300): its edges go right (0°) and up (−90° on screen, y down).
  const corner = { x: 100, y: 300 };
  const start = snapStartAt(0, square)!;

  it('finds the start vertex and its edge directions', () => {
    expect(start.point).toEqual(corner);
    expect(start.directions).toHaveLength(2);
    expect(snapStartFor(snap(101, 301), square)).toEqual(start);
    expect(snapStartFor(snap(150, 250), square)).toBeNull();
  });

  it('snaps to the bisector of the corner (n = 2), projecting the cursor onto the ray', () => {
    const cursor = polar(corner, -45, 70, 4);
    const r = snapPoint({ cursor, geometry: square, start });
    expect(r.guide).toMatchObject({ kind: 'angle', vertex: 0, n: 2, k: 1, label: '1/2', onEdge: null });
    const expected = polar(corner, -45, 70);
    expect(r.point.x).toBeCloseTo(expected.x, 9);
    expect(r.point.y).toBeCloseTo(expected.y, 9);
    expect(r.creasePattern).toBeNull();
    if (r.guide.kind === 'angle') expect(r.guide.ray).toEqual({ from: corner, to: r.point });
  });

  it('snaps to the quarter directions (n = 4) of the sector the cursor is in', () => {
    // From the first edge of the sector (up, −90°), a quarter of 90° is −67.5°, three quarters −22.5°.
    const r = snapPoint({ cursor: polar(corner, -22.5, 80, 3), geometry: square, start });
    expect(r.guide).toMatchObject({ kind: 'angle', n: 4, k: 3, label: '3/4' });
    const onRay = polar(corner, -22.5, 80);
    expect(r.point.x).toBeCloseTo(onRay.x, 9);
    expect(r.point.y).toBeCloseTo(onRay.y, 9);
    expect(snapPoint({ cursor: polar(corner, -67.5, 80, -3), geometry: square, start }).guide).toMatchObject({ kind: 'angle', n: 4, k: 1 });
  });

  it('snaps to the third directions (n = 3) when no 1/2 or 1/4 ray is within the threshold', () => {
    const r = snapPoint({ cursor: polar(corner, -30, 100, 2), geometry: square, start });
    expect(r.guide).toMatchObject({ kind: 'angle', n: 3, k: 2, label: '2/3' });
    const onRay = polar(corner, -30, 100);
    expect(r.point.x).toBeCloseTo(onRay.x, 9);
    expect(r.point.y).toBeCloseTo(onRay.y, 9);
  });

  it('prefers the 1/2 ray to nearer 1/4 and 1/3 rays', () => {
    // Close to the corner the rays crowd: at 24 px along −30°, the 1/3 ray is 0 px away, the 1/4 ray 3.1 px, the 1/2 ray 6.2 px.
    const r = snapPoint({ cursor: polar(corner, -30, 24), geometry: square, start });
    expect(r.guide).toMatchObject({ kind: 'angle', n: 2 });
  });

  it('divides the outer sector too: its bisector points away from the paper', () => {
    // The outer sector runs from 0° clockwise on screen through 90°, 180° to 270°: bisector 135°.
    const r = snapPoint({ cursor: polar(corner, 135, 60, 5), geometry: square, start });
    expect(r.guide).toMatchObject({ kind: 'angle', n: 2, k: 1 });
    const onRay = polar(corner, 135, 60);
    expect(r.point.x).toBeCloseTo(onRay.x, 9);
    expect(r.point.y).toBeCloseTo(onRay.y, 9);
  });

  it('does not snap to the backward extension of a ray', () => {
    // One edge, pointing right: the whole turn is one sector, its bisector points left (180°).
    const geometry: ScreenGeometry = { vertices: [{ id: 0, screen: { x: 0, y: 0 }, creasePattern: [0, 0] }], edges: [] };
    const s = { vertex: 0, point: { x: 0, y: 0 }, directions: [{ x: 1, y: 0 }] };
    const ahead = snapPoint({ cursor: { x: -50, y: 3 }, geometry, start: s });
    expect(ahead.guide).toMatchObject({ kind: 'angle', n: 2 });
    expect(ahead.point.x).toBeCloseTo(-50, 9);
    expect(ahead.point.y).toBeCloseTo(0, 9);
    // 3 px off that ray's line, but behind the start.
    expect(snapPoint({ cursor: { x: 50, y: 3 }, geometry, start: s }).guide.kind).toBe('free');
  });

  it('lands where the ray crosses an edge near the cursor, with the crease-pattern point', () => {
    // A start at the origin with edges right and up, and a long far edge x = 200, y from −300 to 300.
    const geometry: ScreenGeometry = {
      vertices: [{ id: 0, screen: { x: 0, y: 0 }, creasePattern: [0, 0] }],
      edges: [{ id: 9, a: { vertex: 5, screen: { x: 200, y: -300 }, creasePattern: [2, 3] }, b: { vertex: 6, screen: { x: 200, y: 300 }, creasePattern: [2, -3] } }],
    };
    const s = { vertex: 0, point: { x: 0, y: 0 }, directions: [{ x: 1, y: 0 }, { x: 0, y: -1 }] };
    // The bisector (−45°) crosses the far edge at (200, −200); the cursor is near both.
    const r = snapPoint({ cursor: { x: 195, y: -197 }, geometry, start: s });
    expect(r.guide).toMatchObject({ kind: 'angle', n: 2, onEdge: { edge: 9 } });
    expect(r.point.x).toBeCloseTo(200, 9);
    expect(r.point.y).toBeCloseTo(-200, 9);
    // 100 px down the 600 px edge from (2, 3) to (2, −3): (2, 2).
    expect(r.creasePattern![0]).toBeCloseTo(2, 9);
    expect(r.creasePattern![1]).toBeCloseTo(2, 9);
  });

  it('a ray crossing an edge nearer the cursor than a division point of it wins; farther, the division wins', () => {
    // The edge x = 200 from (200, −203) to (200, 197): its middle is (200, −3).
    const geometry: ScreenGeometry = {
      vertices: [{ id: 0, screen: { x: 0, y: 0 }, creasePattern: [0, 0] }],
      edges: [{ id: 9, a: { vertex: 5, screen: { x: 200, y: -203 }, creasePattern: [2, 3] }, b: { vertex: 6, screen: { x: 200, y: 197 }, creasePattern: [2, -1] } }],
    };
    // A start whose bisector is the −1° ray: edges at 0° and −2°.
    const s = { vertex: 0, point: { x: 0, y: 0 }, directions: [{ x: 1, y: 0 }, { x: Math.cos((-2 * Math.PI) / 180), y: Math.sin((-2 * Math.PI) / 180) }] };
    const crossing = { x: 200, y: -200 * Math.tan(Math.PI / 180) }; // (200, −3.49): 0.49 px from the middle
    const nearRay = snapPoint({ cursor: { x: 199, y: crossing.y - 0.1 }, geometry, start: s });
    expect(nearRay.guide).toMatchObject({ kind: 'angle', n: 2, onEdge: { edge: 9 } });
    expect(nearRay.point.y).toBeCloseTo(crossing.y, 9);
    const nearMiddle = snapPoint({ cursor: { x: 199, y: -2.9 }, geometry, start: s });
    expect(nearMiddle.guide).toMatchObject({ kind: 'division', n: 2 });
  });

  it('takes the edges of every layer whose corner lies there: a flap folded over at the corner and the layer beside it', () => {
    // Two vertices at one corner (0, 0): the flap's (id 1), with edges at 22.5° and 45° above the x axis, and the
    // layer's beside it (id 2), with edges at 45° and 90°. The bisector between 45° and 90° is 67.5°.
    const at = (deg: number): ScreenPoint => polar({ x: 0, y: 0 }, -deg, 100);
    const end = (vertex: number, screen: ScreenPoint) => ({ vertex, screen, creasePattern: [0, 0] as const });
    const geometry: ScreenGeometry = {
      vertices: [{ id: 1, screen: { x: 0, y: 0 }, creasePattern: [1, 1] }],
      edges: [
        { id: 0, a: end(1, { x: 0, y: 0 }), b: end(3, at(22.5)) },
        { id: 1, a: end(4, at(45)), b: end(1, { x: 0, y: 0 }) },
        { id: 2, a: end(2, { x: 0.1, y: -0.1 }), b: end(5, at(45)) },
        { id: 3, a: end(2, { x: 0.1, y: -0.1 }), b: end(6, at(90)) },
      ],
    };
    const s = snapStartAt(1, geometry)!;
    expect(s.directions).toHaveLength(4);
    const r = snapPoint({ cursor: polar({ x: 0, y: 0 }, -67.5, 80, 4), geometry, start: s });
    expect(r.guide).toMatchObject({ kind: 'angle', n: 2, k: 1 });
    // A vertex a few pixels away is another corner.
    expect(snapStartAt(1, { ...geometry, edges: [...geometry.edges, { id: 4, a: end(7, { x: 3, y: 0 }), b: end(8, at(120)) }] })!.directions).toHaveLength(4);
  });

  it('has no angle sections without a start vertex', () => {
    expect(snapPoint({ cursor: polar(corner, -45, 70, 4), geometry: square }).guide.kind).toBe('free');
  });
});

describe('the edge fallback, free points and switching snapping off', () => {
  it('snaps onto an edge when nothing better is near, with the fraction and crease-pattern point', () => {
    const r = snap(112, 305);
    expect(r.guide).toMatchObject({ kind: 'edge', edge: 0 });
    expect(r.point).toEqual({ x: 112, y: 300 });
    expect(r.creasePattern![0]).toBeCloseTo(0.12, 12);
    expect(r.creasePattern![1]).toBe(0);
  });

  it('ranks the edge below the angle sections', () => {
    const start = snapStartAt(0, square)!;
    // 16 px out along −22.5°: 6.1 px above the bottom edge, 6.1 px from the bisector ray, 12 px from the 1/4 point.
    const cursor = polar({ x: 100, y: 300 }, -22.5, 16);
    const r = snapPoint({ cursor, geometry: square, start });
    expect(r.guide.kind).toBe('angle');
    expect(snapPoint({ cursor, geometry: square }).guide.kind).toBe('edge');
  });

  it('returns the cursor itself, free, away from everything', () => {
    const r = snap(150, 250);
    expect(r).toEqual({ point: { x: 150, y: 250 }, creasePattern: null, guide: { kind: 'free', at: { x: 150, y: 250 } } });
  });

  it('does not snap at all when disabled, even on a vertex', () => {
    const r = snap(101, 299, { enabled: false });
    expect(r.guide.kind).toBe('free');
    expect(r.point).toEqual({ x: 101, y: 299 });
  });
});

describe('snapping properties', () => {
  const point = fc.record({ x: fc.double({ min: 0, max: 400, noNaN: true }), y: fc.double({ min: 0, max: 400, noNaN: true }) });
  const geometry = fc
    .array(point, { minLength: 2, maxLength: 12 })
    .chain((points) =>
      fc.record({
        points: fc.constant(points),
        pairs: fc.array(fc.tuple(fc.nat(points.length - 1), fc.nat(points.length - 1)), { maxLength: 12 }),
      }),
    )
    .map(({ points, pairs }): ScreenGeometry => ({
      vertices: points.map((screen, id) => ({ id, screen, creasePattern: [screen.x / 400, screen.y / 400] })),
      edges: pairs
        .filter(([a, b]) => a !== b)
        .map(([a, b], id) => ({
          id,
          a: { vertex: a, screen: points[a]!, creasePattern: [points[a]!.x / 400, points[a]!.y / 400] },
          b: { vertex: b, screen: points[b]!, creasePattern: [points[b]!.x / 400, points[b]!.y / 400] },
        })),
    }));

  it('never moves the cursor farther than the threshold, and "free" is the cursor itself', () => {
    fc.assert(
      fc.property(geometry, point, fc.double({ min: 1, max: 40, noNaN: true }), fc.boolean(), (g, cursor, thresholdPx, withStart) => {
        const start = withStart ? snapStartAt(0, g) : null;
        const r = snapPoint({ cursor, geometry: g, thresholdPx, start });
        const moved = Math.hypot(r.point.x - cursor.x, r.point.y - cursor.y);
        if (r.guide.kind === 'free') expect(r.point).toEqual(cursor);
        else expect(moved).toBeLessThanOrEqual(thresholdPx * (1 + 1e-9) + 1e-9);
      }),
    );
  });

  it('snaps to a vertex whenever one is within the threshold, and to the nearest one', () => {
    fc.assert(
      fc.property(geometry, point, (g, cursor) => {
        const distances = g.vertices.map((v) => Math.hypot(v.screen.x - cursor.x, v.screen.y - cursor.y));
        const nearest = Math.min(...distances);
        const r = snapPoint({ cursor, geometry: g });
        if (nearest <= 10) {
          expect(r.guide.kind).toBe('vertex');
          expect(Math.hypot(r.point.x - cursor.x, r.point.y - cursor.y)).toBe(nearest);
        } else {
          expect(r.guide.kind).not.toBe('vertex');
        }
      }),
    );
  });
});
