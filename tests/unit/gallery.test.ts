// Every gallery model replays in the real solver to a sound final state,
// and that state is pinned: a change of the solver that changes how a
// gallery model folds shows up here. Every model (the airplane, the cup,
// the waterbomb base, the crane) was folded by mouse in the page (scripts/gallery/
// make.spec.ts; tests/e2e/gallery-by-hand checks that their gestures still
// record these files), so their geometry is a hand's: flat folds land
// where the snapped lines put them, to the 2⁻²⁰ grid of the log.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { galleryModels, parseGallerySequence } from '../../web/sequence/gallery';
import type { Paper as PaperType } from '../../web/solver/paper';
import { creaseKindsAt, faceGeometry, hullAreaXY, layersAt, maekawaFailures, worstFaceDefect } from './support/folded-geometry';
import { replayed } from './support/real-wasm';

/** FNV-1a over the bits of every f64 coordinate. */
function hash(values: Float64Array): string {
  let h = 0xcbf29ce484222325n;
  const bytes = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
  for (const byte of bytes) h = ((h ^ BigInt(byte)) * 0x100000001b3n) & 0xffffffffffffffffn;
  return h.toString(16).padStart(16, '0');
}

const pinned: Record<string, string> = {
  airplane: '531ba89390f477fd',
  cup: 'b995c747f641a9c5',
  waterbomb: '5a8a7964432dcc32',
  crane: '9c4991b1598fd4e6',
};

/** The world point of the vertex at crease-pattern point (u, v). */
function vertexAt(paper: PaperType, u: number, v: number): [number, number, number] {
  const cp = paper.creasePatternPositionsF64();
  const pos = paper.positionsF64();
  for (let k = 0; k < cp.length / 2; k++) if (Math.hypot(cp[2 * k]! - u, cp[2 * k + 1]! - v) < 1e-5) return [pos[3 * k]!, pos[3 * k + 1]!, pos[3 * k + 2]!];
  throw new Error(`no vertex at (${u}, ${v})`);
}

const near = (p: readonly number[], q: readonly number[], tolerance: number) =>
  expect(Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, (p[2] ?? 0) - (q[2] ?? 0)), `${p.join(', ')} near ${q.join(', ')}`).toBeLessThan(tolerance);

/** The world point of the vertex at a crease-pattern corner (exactly there). */
function cornerAt(paper: PaperType, u: number, v: number): [number, number, number] {
  const cp = paper.creasePatternPositionsF64();
  const pos = paper.positionsF64();
  for (let k = 0; k < cp.length / 2; k++) if (cp[2 * k] === u && cp[2 * k + 1] === v) return [pos[3 * k]!, pos[3 * k + 1]!, pos[3 * k + 2]!];
  throw new Error(`no corner (${u}, ${v})`);
}

/**
 * How far from flat and convex a face may end (world units): exact for the
 * flat folds. The crane's second wing, turned about its hinge while the
 * first stands open, leaves the body bent by some 1.5e-4 out of its plane
 * (the springs settle to 1e-5 of length; bending is what they hold least).
 */
const faceDefect: Record<string, number> = { crane: 5e-4 };

/** What each model must look like at the end, from its final positions. */
const looks: Partial<Record<string, (paper: PaperType) => void>> = {
  airplane(paper) {
    // The dart: the body flat in the sheet's plane along the keel (the
    // centre line, x = 0.5, nose at the top), each wing folded along the
    // line from the nose to the middle of the bottom edge and standing
    // square to the body, the near one towards the viewer and the far one
    // behind, mirror images of each other.
    const t = Math.tan(Math.PI / 8);
    near(vertexAt(paper, 0.5, 1), [0.5, 1, 0], 1e-9);
    near(vertexAt(paper, 0.5, 0), [0.5, 0, 0], 1e-9);
    const cp = paper.creasePatternPositionsF64();
    const pos = paper.positionsF64();
    for (let k = 0; k < cp.length / 2; k++) {
      const [u, v] = [cp[2 * k]!, cp[2 * k + 1]!];
      // The far wing is the near one mirrored through the body's plane.
      near(vertexAt(paper, 1 - u, v), [pos[3 * k]!, pos[3 * k + 1]!, -pos[3 * k + 2]!], 1e-5);
      // The near half (u > 0.5) towards the viewer, the far half behind; the body within the springs' noise of its plane.
      expect(pos[3 * k + 2]! * Math.sign(u - 0.5)).toBeGreaterThan(-1e-5);
    }
    for (const f of faceGeometry(paper)) {
      const lifted = f.world.some((p) => Math.abs(p[2]) > 1e-4);
      // A face is in the body's plane, or a wing's face square to it.
      expect(Math.abs(f.normal[2])).toBeCloseTo(lifted ? 0 : 1, 5);
    }
    // The wing's tip, where the edges folded to the centre line meet the
    // bottom edge, stands as far from the body as it lay from the wing's line.
    const tip = (t / 2) / Math.hypot(1, t / 2);
    expect(vertexAt(paper, 0.5 + t, 0)[2]).toBeCloseTo(tip, 5);
    expect(vertexAt(paper, 0.5 - t, 0)[2]).toBeCloseTo(-tip, 5);
    expect(paper.faceCount()).toBe(16);
  },
  cup(paper) {
    // Flat: the triangle's two corners folded across (each tip on the
    // opposite edge, where the other corner's line meets it), the flaps of
    // its right angle folded down front and behind onto them. Seen from
    // above, inside the box [√2 − 1, 1] × [0, 2 − √2], half of it.
    const s = Math.SQRT2 - 1;
    for (const f of faceGeometry(paper)) for (const p of f.world) expect(Math.abs(p[2])).toBeLessThan(1e-9);
    expect(hullAreaXY(paper)).toBeCloseTo(s * s, 5);
    near(vertexAt(paper, 1, 1), [1 - s, 0, 0], 1e-5);
    near(vertexAt(paper, 0, 0), [1, s, 0], 2e-5);
    near(vertexAt(paper, 0, 1), [1 - s, s, 0], 2e-5);
    near(vertexAt(paper, 1, 0), [1 - s, s, 0], 2e-5);
    expect(maekawaFailures(paper)).toEqual([]);
    expect(faceGeometry(paper).filter((f) => f.normal[2] > 0.999).length).toBe(4);
    expect(faceGeometry(paper).filter((f) => f.normal[2] < -0.999).length).toBe(4);
  },
  waterbomb(paper) {
    // Flat in the sheet's plane: a right triangle with the sheet's side as
    // its hypotenuse and the sheet's centre as its apex, a quarter of the
    // sheet's area, four layers thick everywhere.
    for (const f of faceGeometry(paper)) for (const p of f.world) expect(Math.abs(p[2])).toBeLessThan(1e-9);
    expect(hullAreaXY(paper)).toBeCloseTo(0.25, 9);
    const pos = paper.positionsF64();
    const xs = pos.filter((_, k) => k % 3 === 0);
    const ys = pos.filter((_, k) => k % 3 === 1);
    const box = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    [0, 1, 0, 0.5].forEach((expected, k) => expect(box[k]).toBeCloseTo(expected, 9));
    for (const [x, y] of [[0.3, 0.1], [0.7, 0.1], [0.45, 0.4], [0.55, 0.2]] as const) expect(layersAt(paper, x, y)).toBe(4);
    expect(layersAt(paper, 0.2, 0.4)).toBe(0);
    // Four flaps meet at the apex: the diagonals fold one way, the
    // horizontal centre line the other (Maekawa: M − V = ±2).
    expect(creaseKindsAt(paper, 0.5, 0.5)).toEqual([4, 2]);
    // The front and back triangles and the four halves of the sides tucked
    // in between (the vertical midline is not creased: nothing folds there).
    expect(faceGeometry(paper).filter((f) => f.normal[2] > 0.999).length).toBe(3);
    expect(faceGeometry(paper).filter((f) => f.normal[2] < -0.999).length).toBe(3);
  },
  crane(paper) {
    // Folded by mouse (tests/e2e/support/crane.ts): the body, neck, tail and head flat in one plane, the wings
    // (the petals, whose tips are the sheet's corners (1, 0) and (0, 1)) standing square to it, one on either
    // side, a wing's length out.
    const pos = paper.positionsF64();
    const zs = Array.from({ length: pos.length / 3 }, (_, v) => pos[3 * v + 2]!).sort((a, b) => a - b);
    const plane = zs[Math.floor(zs.length / 2)]!;
    const [front, back] = [cornerAt(paper, 1, 0), cornerAt(paper, 0, 1)];
    const [a, b] = [front[2] - plane, back[2] - plane];
    expect(Math.sign(a) * Math.sign(b), 'the wings on either side of the body').toBe(-1);
    expect(Math.abs(a)).toBeGreaterThan(0.3);
    expect(Math.abs(Math.abs(a) - Math.abs(b))).toBeLessThan(1e-3);
    // Square to the body: each tip straight out from its hinge, over the same point of the body.
    expect(Math.hypot(front[0] - back[0], front[1] - back[1])).toBeLessThan(1e-3);
    // Every face lies in the body's plane or square to it (a wing's, opened to the disc's 90°: within 0.3°).
    for (const f of faceGeometry(paper)) {
      const lifted = f.world.some((p) => Math.abs(p[2] - plane) > 1e-3);
      expect(Math.abs(f.normal[2])).toBeCloseTo(lifted ? 0 : 1, 2);
    }
    // Tail and neck: the legs' tips (the corners (0, 0) and (1, 1)) in the body's plane, out on either side of
    // the wings' hinge; the head (the neck's tip, turned down) nearer to it than the tail's tip.
    const [tail, head] = [cornerAt(paper, 0, 0), cornerAt(paper, 1, 1)]; // which is which: see ../e2e/support/crane.ts
    for (const tip of [tail, head]) expect(Math.abs(tip[2] - plane)).toBeLessThan(1e-3);
    const across = (p: readonly number[]) => Math.hypot(p[0]! - front[0], p[1]! - front[1]);
    expect(across(tail)).toBeGreaterThan(0.2);
    expect(across(head)).toBeGreaterThan(0.2);
    const [tx, ty, hx, hy] = [tail[0] - front[0], tail[1] - front[1], head[0] - front[0], head[1] - front[1]];
    expect(tx * hx + ty * hy, 'neck and tail on either side').toBeLessThan(0);
    expect(paper.faceCount()).toBe(104);
  },
};

describe('the gallery', () => {
  for (const name of galleryModels) {
    it(`${name} replays to a sound state`, () => {
      const json: unknown = JSON.parse(readFileSync(new URL(`../../public/gallery/${name}.json`, import.meta.url), 'utf8'));
      const sequence = parseGallerySequence(json);
      expect(sequence.name).toBe(name);
      const paper = replayed(sequence.steps.map((s) => s.operation));
      const positions = paper.positionsF64();
      expect(positions.every(Number.isFinite)).toBe(true);
      expect(paper.maxSpringError()).toBeLessThanOrEqual(1e-5);
      expect(paper.faceCount()).toBeGreaterThan(sequence.steps.length / 2);
      expect(worstFaceDefect(paper)).toBeLessThan(faceDefect[name] ?? 1e-6);
      looks[name]?.(paper);
      expect(hash(positions)).toBe(pinned[name]);
      paper.free();
    });
  }

  it('the crane passes through a sound square base and bird base', () => {
    const json: unknown = JSON.parse(readFileSync(new URL('../../public/gallery/crane.json', import.meta.url), 'utf8'));
    const steps = parseGallerySequence(json).steps;
    const upTo = (caption: RegExp, step: number) => {
      const end = steps.findIndex((s) => caption.test(s.caption));
      expect(end).toBe(step);
      return replayed(steps.slice(0, end + 1).map((s) => s.operation));
    };
    const corners = [[0, 0], [1, 0], [1, 1], [0, 1]] as const;
    // The square base: a quarter of the sheet, four layers, flat, every corner at one point.
    const square = upTo(/square base/, 4);
    expect(hullAreaXY(square)).toBeCloseTo(0.25, 9);
    const open = cornerAt(square, 0, 0);
    expect(layersAt(square, open[0] + 0.25 * (0.5 - open[0]) + 0.05, open[1] + 0.25 * (0.5 - open[1]))).toBe(4);
    for (const [u, v] of corners) near(cornerAt(square, u, v), open, 1e-6);
    expect(maekawaFailures(square)).toEqual([]);
    expect(creaseKindsAt(square, 0.5, 0.5)).toEqual([4, 2]);
    square.free();
    // The bird base: a long diamond from the legs' tips (two corners of the sheet) to the petals' (the other
    // two), the sheet's side apart, as wide as the kite lines leave it (tan 22.5° either side at half
    // height); flat, and a flat fold at every vertex (Maekawa).
    const bird = upTo(/bird base/, 8);
    const pos = bird.positionsF64();
    for (let v = 0; v < pos.length / 3; v++) expect(Math.abs(pos[3 * v + 2]!)).toBeLessThan(1e-9);
    expect(hullAreaXY(bird)).toBeCloseTo((1 * 2 * 0.5 * Math.tan(Math.PI / 8)) / 2, 5);
    expect(maekawaFailures(bird)).toEqual([]);
    expect(worstFaceDefect(bird)).toBeLessThan(1e-6);
    const [legs, petals] = [cornerAt(bird, 0, 0), cornerAt(bird, 1, 0)];
    near(cornerAt(bird, 1, 1), legs, 1e-5);
    near(cornerAt(bird, 0, 1), petals, 1e-5);
    expect(Math.hypot(legs[0] - petals[0], legs[1] - petals[1])).toBeCloseTo(1, 4);
    bird.free();
  });

  it('rejects a broken file with a message', () => {
    expect(() => parseGallerySequence({ format: 1, name: 'x', title: 'X', steps: [{ caption: 'c', operation: { kind: 'crease', segments: [0, 0, 5, 5] } }] })).toThrow();
    expect(() => parseGallerySequence({ format: 2 })).toThrow();
  });
});
