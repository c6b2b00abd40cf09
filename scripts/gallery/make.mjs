#!/usr/bin/env node
// Folds the gallery's crane by engine calls and writes public/gallery/crane.json.
// The other models are folded in the page by mouse, as a person folds them
// (scripts/gallery/make.spec.ts, tests/e2e/support/models/); the crane stays
// here until its hand steps (the petal folds, the narrowing flaps) are
// gestures too, then joins them and this script goes. Run after the WASM is
// built: `node scripts/gallery/make.mjs` (`npm run gallery` runs both). The
// files are committed; tests/unit/gallery.test.ts replays them and pins their
// results.

import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { covers } from './flaps.mjs';
import { Folder, loadTsuru } from './fold.mjs';

const t = await loadTsuru();
const root = join(import.meta.dirname, '..', '..');
const out = join(root, 'public', 'gallery');

const models = {
  /**
   * The crane (折鶴): square base, bird base by two petal folds, the legs
   * narrowed front and back, inside-reverse-folded up as neck and tail, the
   * head reverse-folded, the wings folded down and opened. The bird's axis
   * runs along the sheet's diagonal from (0, 0); the front layer of the
   * square base (the quarter at (0, 0)) stays where it is.
   */
  crane() {
    const f = new Folder(t);
    const k = Math.tan(Math.PI / 8) / 2; // where the kite folds meet the centre lines
    const j = 1 - k;
    const r = Math.SQRT1_2;
    // World points by (s along the bird's axis from the bottom corner, w across it to the right).
    const at = (s, w) => [r * (s + w), r * (s - w)];
    const axial = ([x, y]) => [r * (x + y), r * (x - y)];
    // The front half of the layers: the half of the sheet on the (0, 0) side of the other diagonal.
    const front = (face) => face.cpCentre[0] + face.cpCentre[1] < 1;
    const sideOf = ([a, b], c) => Math.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    const deg = Math.PI / 180;

    creaseDiagonalsAndCentreLines(f);
    f.collapse('Collapse into the square base: the other diagonal folds in, the centre lines behind', [0.4, 0.1], [
      [0, 0.5, 1, 0.5, -180],
      [0.5, 0, 0.5, 1, -180],
      [1, 0, 0, 1, 180],
    ]);
    f.crease('Crease the lower right edges to the centre line', [0, 0], [0.5, k]);
    f.crease('Crease the lower left edges to the centre line', [0, 0], [k, 0.5]);
    f.crease('Crease the top triangle down over them', [k, 0.5], [0.5, k]);
    // Petal fold: the front layer's bottom corner lifts about the top
    // crease, its sides fold in along the kite creases, and the layers
    // under them tuck in between the layers of the legs.
    f.collapse('Petal-fold the front: lift the bottom corner, the sides fold in', [0.4, 0.45], [
      [k, 0.5, 0.5, k, 180],
      [0, 0, 0.5, k, 180],
      [0, 0, k, 0.5, 180],
      [1, 0, 0.5, k, 180],
      [0, 1, k, 0.5, 180],
      [0.5, 0, 0.5, k, 0],
      [0, 0.5, k, 0.5, 0],
    ]);
    f.collapse('Petal-fold the back the same way: the bird base', [0.4, 0.45], [
      [j, 0.5, 0.5, j, 180],
      [1, 1, 0.5, j, 180],
      [1, 1, j, 0.5, 180],
      [1, 0, j, 0.5, 180],
      [0, 1, 0.5, j, 180],
      [1, 0.5, j, 0.5, 0],
      [0.5, 1, 0.5, j, 0],
    ]);
    // Narrow the legs: the lower edges to the centre line, front and back.
    const n = Math.tan(Math.PI / 16);
    const right = [[0, 0], at(1.2, 1.2 * n)];
    const left = [[0, 0], at(1.2, -1.2 * n)];
    const rightFold = [right, f.crease('Crease the right leg narrower', ...right)];
    const leftFold = [left, f.crease('Crease the left leg narrower', ...left)];
    f.flap('Narrow the right leg: its lower edge to the centre line', rightFold, { seeds: (x) => front(x) && sideOf(right, x.centre) < 0 });
    f.flap('Narrow the left leg', leftFold, { seeds: (x) => front(x) && sideOf(left, x.centre) > 0 });
    f.flap('Narrow the right leg behind', rightFold, { seeds: (x) => !front(x) && sideOf(right, x.centre) < 0, up: -1 });
    f.flap('Narrow the left leg behind', leftFold, { seeds: (x) => !front(x) && sideOf(left, x.centre) > 0, up: -1 });
    // Where the wings will fold: across the petals just above the body's
    // widest point (creased now, while the legs are still below it).
    const wing = [at(0.58, -0.12), at(0.58, 0.12)];
    const wingFold = [wing, f.crease('Crease where the wings will fold', ...wing)];
    // Neck and tail: each leg inside-reverse-folded up, 30° out from the axis.
    const reverseLine = (sign) => [at(0.48, -0.002 * sign), at(0.48 + 0.12 * Math.cos(105 * deg), sign * (-0.002 + 0.12 * Math.sin(105 * deg)))];
    const beyond = (line, sign) => (x) => sideOf(line, x.centre) === sideOf(line, [0, 0]) && axial(x.centre)[1] * sign > 0;
    const tail = reverseLine(1);
    const neck = reverseLine(-1);
    const tailFold = [tail, f.crease('Crease the tail', ...tail)];
    const neckFold = [neck, f.crease('Crease the neck', ...neck)];
    f.flap('Inside-reverse-fold the tail up', tailFold, { seeds: beyond(tail, 1), kind: 'reverse', front });
    f.flap('Inside-reverse-fold the neck up', neckFold, { seeds: beyond(neck, -1), kind: 'reverse', front });
    // The head: the neck's tip inside-reverse-folded down and out.
    const tip = worldOfCorner(f.paper, 0, 1);
    const root = [(neck[0][0] + neck[1][0]) / 2, (neck[0][1] + neck[1][1]) / 2];
    const length = Math.hypot(tip[0] - root[0], tip[1] - root[1]);
    const d = [(tip[0] - root[0]) / length, (tip[1] - root[1]) / length];
    const centre = [tip[0] - 0.1 * d[0], tip[1] - 0.1 * d[1]];
    const turn = -65 * deg;
    const across = [d[0] * Math.cos(turn) - d[1] * Math.sin(turn), d[0] * Math.sin(turn) + d[1] * Math.cos(turn)];
    const head = [-0.06, 0.06].map((u) => [centre[0] + u * across[0], centre[1] + u * across[1]]);
    const headFold = [head, f.crease('Crease the head', ...head)];
    f.flap('Inside-reverse-fold the head', headFold, {
      seeds: (x) => sideOf(head, x.centre) === sideOf(head, tip) && Math.hypot(x.centre[0] - tip[0], x.centre[1] - tip[1]) < 0.1,
      kind: 'reverse',
      front,
    });
    // The wings: each petal folds down along its crease, then opens.
    const petal = (isFront) => (x) => isFront(x) && covers(x, at(0.9, 0.001));
    f.flap('Fold the front wing down', wingFold, { seeds: petal(front) });
    const frontWing = f.lastFlap;
    f.flap('Fold the back wing down behind', wingFold, { seeds: petal((x) => !front(x)), up: -1 });
    const backWing = f.lastFlap;
    f.flap('Open the front wing', wingFold, { seeds: (x) => frontWing.has(x.face), kind: 'open', degrees: 90 });
    f.flap('Open the back wing: the crane', wingFold, { seeds: (x) => backWing.has(x.face), kind: 'open', degrees: 90 });
    return f.sequence('crane', 'Crane (折鶴)');
  },
};

/** The four creases the square base is collapsed from. */
function creaseDiagonalsAndCentreLines(f) {
    f.crease('Crease the diagonal', [0, 0], [1, 1]);
    f.crease('Crease the other diagonal', [1, 0], [0, 1]);
    f.crease('Crease the horizontal centre line', [0, 0.5], [1, 0.5]);
    f.crease('Crease the vertical centre line', [0.5, 0], [0.5, 1]);
}

/** The world (x, y) of the vertex at a crease-pattern corner. */
function worldOfCorner(paper, u, v) {
  const cp = paper.creasePatternPositionsF64();
  const pos = paper.positionsF64();
  for (let q = 0; q < cp.length / 2; q++) if (cp[2 * q] === u && cp[2 * q + 1] === v) return [pos[3 * q], pos[3 * q + 1]];
  throw new Error(`no vertex at (${u}, ${v})`);
}

for (const [name, make] of Object.entries(models)) {
  const sequence = make();
  writeFileSync(join(out, `${name}.json`), `${JSON.stringify(sequence, null, 1)}\n`);
  const link = t.encodeShareFragment(sequence.steps.map((s) => s.operation));
  const p = t.Paper.replay(t.encodeLog(sequence.steps.map((s) => s.operation)));
  console.log(
    `${name}: ${sequence.steps.length} steps, ${p.faceCount()} faces, max spring error ${p.maxSpringError().toExponential(2)}, share link ${link.length} characters`,
  );
  p.free();
}
