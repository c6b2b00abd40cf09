// Every gallery model replays in the real solver to a sound final state,
// and that state is pinned: a change of the solver that changes how a
// gallery model folds shows up here. The airplane, the cup and the
// waterbomb base were folded by mouse in the page (scripts/gallery/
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
  crane: 'e583fe87d749226b',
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

/** The world point of the vertex at a crease-pattern corner, in the crane's frame (see below). */
function craneFrame(paper: PaperType) {
  const cp = paper.creasePatternPositionsF64();
  const pos = paper.positionsF64();
  // The crane is folded along the sheet's diagonal: s runs up the body's
  // axis from the sheet's corner (0, 0), w across it, z out of the body's plane.
  const r = Math.SQRT1_2;
  const frame = (v: number) => ({ s: r * (pos[3 * v]! + pos[3 * v + 1]!), w: r * (pos[3 * v]! - pos[3 * v + 1]!), z: pos[3 * v + 2]! });
  const corner = (u: number, v: number) => {
    for (let k = 0; k < cp.length / 2; k++) if (cp[2 * k] === u && cp[2 * k + 1] === v) return frame(k);
    throw new Error(`no corner (${u}, ${v})`);
  };
  return { corner, all: Array.from({ length: paper.vertexCount() }, (_, v) => frame(v)) };
}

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
    const { corner, all } = craneFrame(paper);
    // The wings are the petals, folded down across the crease at s = 0.58
    // and opened square to the body: their tips (the corners (0, 0) and
    // (1, 1)) stand straight out of the body's plane, a wing's length away.
    const wingLength = 1 - 0.58;
    for (const [u, side] of [[0, 1], [1, -1]] as const) {
      const tip = corner(u, u);
      expect(tip.s).toBeCloseTo(0.58, 5);
      expect(tip.w).toBeCloseTo(0, 5);
      expect(tip.z * side).toBeCloseTo(wingLength, 5);
    }
    // Everything else — body, neck, tail, head — lies flat in one plane.
    const inPlane = all.filter((p) => Math.abs(p.z) < 1e-6);
    const outOfPlane = all.filter((p) => Math.abs(p.z) >= 1e-6);
    // Only the wings leave the plane: six vertices.
    expect(outOfPlane).toHaveLength(6);
    for (const p of outOfPlane) expect(p.s).toBeGreaterThan(0.58 - 1e-5);
    for (const f of faceGeometry(paper)) {
      const lifted = f.world.some((p) => Math.abs(p[2]) >= 1e-6);
      // A face is in the body's plane, or a wing's face square to it.
      expect(Math.abs(f.normal[2])).toBeCloseTo(lifted ? 0 : 1, 5);
    }
    // The bounding box: the span of the opened wings is about twice the
    // height of the flat part (the legs reverse-folded up leave nothing
    // below the body).
    const span = Math.max(...all.map((p) => p.z)) - Math.min(...all.map((p) => p.z));
    const height = Math.max(...inPlane.map((p) => p.s)) - Math.min(...inPlane.map((p) => p.s));
    const width = Math.max(...inPlane.map((p) => p.w)) - Math.min(...inPlane.map((p) => p.w));
    expect(span).toBeCloseTo(2 * wingLength, 5);
    expect(span / height).toBeGreaterThan(1.6);
    expect(span / height).toBeLessThan(2.2);
    expect(width).toBeLessThan(span);
    expect(Math.min(...inPlane.map((p) => p.s))).toBeGreaterThan(0.4);
    // Tail and neck: the legs' tips (the corners (1, 0) and (0, 1)) now
    // point up, out to either side; the tail 30° out from the axis as
    // folded, the head turned down below the top of the neck.
    const tail = corner(1, 0);
    const head = corner(0, 1);
    expect(tail.w).toBeGreaterThan(0.2);
    expect((Math.atan2(tail.w, tail.s - 0.48) * 180) / Math.PI).toBeCloseTo(30, 0);
    expect(head.w).toBeLessThan(-0.05);
    const neckTop = Math.max(...inPlane.filter((p) => p.w < 0).map((p) => p.s));
    expect(head.s).toBeLessThan(neckTop - 0.02);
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
      expect(worstFaceDefect(paper)).toBeLessThan(1e-6);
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
    const r = Math.SQRT1_2;
    // The square base: a quarter of the sheet, four layers, flat.
    const square = upTo(/square base/, 4);
    expect(hullAreaXY(square)).toBeCloseTo(0.25, 9);
    expect(layersAt(square, 0.3, 0.1)).toBe(4);
    expect(maekawaFailures(square)).toEqual([]);
    expect(creaseKindsAt(square, 0.5, 0.5)).toEqual([4, 2]);
    square.free();
    // The bird base: a long diamond from the bottom corner to the petals'
    // tips (the sheet's side away), as wide as the kite folds leave it
    // (tan 22.5° either side at half height); flat, and a flat fold at every
    // vertex (Maekawa).
    const bird = upTo(/bird base/, 9);
    const pos = bird.positionsF64();
    for (let v = 0; v < pos.length / 3; v++) expect(Math.abs(pos[3 * v + 2]!)).toBeLessThan(1e-9);
    expect(hullAreaXY(bird)).toBeCloseTo((1 * 2 * 0.5 * Math.tan(Math.PI / 8)) / 2, 5);
    expect(maekawaFailures(bird)).toEqual([]);
    expect(worstFaceDefect(bird)).toBeLessThan(1e-6);
    // Four layers in each leg, below the petals' hinge; the petals' tips
    // (both of the sheet's corners (0, 0) and (1, 1)) at the top.
    expect(layersAt(bird, r * (0.3 + 0.03), r * (0.3 - 0.03))).toBe(4);
    expect(layersAt(bird, r * (0.3 - 0.03), r * (0.3 + 0.03))).toBe(4);
    bird.free();
  });

  it('rejects a broken file with a message', () => {
    expect(() => parseGallerySequence({ format: 1, name: 'x', title: 'X', steps: [{ caption: 'c', operation: { kind: 'crease', segments: [0, 0, 5, 5] } }] })).toThrow();
    expect(() => parseGallerySequence({ format: 2 })).toThrow();
  });
});
