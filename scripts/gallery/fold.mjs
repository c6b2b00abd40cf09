// Folding in Tsuru from a script: the same recorded operations and the same
// commit path as the app's worker (record the gesture, return to the state
// before it, apply the recorded operation, settle), so a gallery sequence is
// a sequence folded in Tsuru. Used by scripts/gallery/make.mjs.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { runnerImport } from 'vite';
import { flapOf, foldLine, foldTargets, openTargets, readModel, segmentsOf } from './flaps.mjs';

const root = join(import.meta.dirname, '..', '..');

export async function loadTsuru() {
  const glue = await import(join(root, 'web', 'solver-wasm', 'solver.js'));
  glue.initSync({ module: readFileSync(join(root, 'web', 'solver-wasm', 'solver_bg.wasm')) });
  const load = async (path) => (await runnerImport(join(root, path), { logLevel: 'silent', configFile: false })).module;
  const recorded = await load('web/sequence/recorded-operation.ts');
  const replay = await load('web/sequence/replay.ts');
  return { Paper: glue.Paper, ...recorded, ...replay };
}

/** A folding session: a paper, its log, captions. */
export class Folder {
  constructor(tsuru) {
    this.t = tsuru;
    this.paper = new tsuru.Paper();
    this.steps = [];
  }

  /** Commits a gesture made by `live(paper)` that leaves paper.lastCreaseSegments / a rotation to record. */
  commit(caption, record) {
    const { t } = this;
    t.settleFully(this.paper);
    const before = this.paper.snapshot();
    const op = record(this.paper);
    this.paper.free();
    this.paper = t.Paper.fromSnapshot(before);
    t.replayStep(this.paper, op, this.steps.length);
    this.steps.push({ caption, operation: op });
    return op;
  }

  /** A fold line seen from above through two world points (x, y), through every layer under it. */
  crease(caption, [x0, y0], [x1, y1]) {
    const [dx, dy] = [(x1 - x0) * 1e-3, (y1 - y0) * 1e-3];
    return this.commit(caption, (p) => {
      const split = p.splitOrthographic([x0 - dx, y0 - dy, 5], [x1 + dx, y1 + dy, 5], [0, 0, -1]);
      if (split === 0) throw new Error(`${caption}: the line cut nothing`);
      return this.t.recordCrease(p);
    });
  }

  /**
   * Turns the face at crease-pattern point `at` about its crease through
   * crease-pattern point `axis`, by `degrees`; `towards` +1 lifts it
   * towards the viewer (+z) first, −1 away.
   */
  fold(caption, at, axis, degrees, towards = 1) {
    return this.commit(caption, (p) => {
      const face = p.faceAt(at[0], at[1]);
      if (face < 0) throw new Error(`${caption}: no face at ${at}`);
      const edge = p.edgeAt(face, axis[0], axis[1]);
      if (edge < 0 || p.edgeFaces()[2 * edge + 1] === 0xffffffff) throw new Error(`${caption}: no crease of that face at ${axis}`);
      const e = p.edges();
      const pos = p.positions();
      const [a, b] = [e[3 * edge], e[3 * edge + 1]];
      const press = p.worldPointOf(face, [at[0], at[1]]);
      const ax = [pos[3 * b] - pos[3 * a], pos[3 * b + 1] - pos[3 * a + 1]];
      const toPress = [press[0] - pos[3 * a], press[1] - pos[3 * a + 1]];
      // Right-handed about a → b, a positive angle lifts what lies to the left of the axis.
      const left = ax[0] * toPress[1] - ax[1] * toPress[0] > 0;
      const angle = (degrees * Math.PI) / 180 * towards * (left ? 1 : -1);
      return this.t.recordFold(p, face, edge, angle);
    });
  }

  /**
   * A collapse: every crease on each crease-pattern segment [x0, y0, x1, y1,
   * degrees] driven to its angle (positive valley) together, the face at
   * crease-pattern point `fixed` staying where it is.
   */
  collapse(caption, fixed, creases) {
    return this.commit(caption, () =>
      this.t.recordCollapse(
        fixed,
        creases.flatMap((c) => c.slice(0, 4)),
        creases.map((c) => (c[4] * Math.PI) / 180),
      ),
    );
  }

  /**
   * A flat fold planned on the model: the flap cut loose by a fold line —
   * [world line, the crease operation that creased it] — and grown from the faces `seeds(face)` picks on the
   * side of `towards` … turns over the line as one (`kind` 'valley': it
   * rises first when `up` is 1, sinks when −1), or is inside-reverse-folded
   * (`kind` 'reverse': the layers `front(face)` picks turn in from the
   * front, the others from the back, and the flap turns inside out), or
   * turned back towards flat by `degrees` as one piece (`kind` 'open').
   * Recorded as a collapse, with a face off the flap staying still.
   */
  flap(caption, [world, creaseOp], { seeds, kind = 'valley', up = 1, front, degrees = 90 }) {
    const line = foldLine(world, creaseOp);
    return this.commit(caption, (p) => {
      const model = readModel(p);
      const picked = model.faces.filter((f) => seeds(f)).map((f) => f.face);
      if (picked.length === 0) throw new Error(`${caption}: no seed faces`);
      const moving = flapOf(model, line, picked);
      this.lastFlap = moving;
      let targets;
      if (kind === 'reverse') {
        const isFront = (face) => front(model.faces[face]);
        const still = (e) => (moving.has(e.faces[0]) ? e.faces[1] : e.faces[0]);
        const inside = model.edges.filter(
          (e) => e.crease && moving.has(e.faces[0]) && moving.has(e.faces[1]) && isFront(e.faces[0]) !== isFront(e.faces[1]) && Math.abs(e.angle) > Math.PI / 2,
        );
        targets = foldTargets(model, line, moving, (e) => (isFront(still(e)) ? -1 : 1), inside);
      } else if (kind === 'open') {
        targets = openTargets(model, line, moving, degrees);
      } else {
        targets = foldTargets(model, line, moving, () => up);
      }
      const fixed = model.faces.find((f) => !moving.has(f.face) && p.faceAt(f.cpCentre[0], f.cpCentre[1]) === f.face);
      const segments = segmentsOf(targets);
      return this.t.recordCollapse(fixed.cpCentre, segments.flatMap((c) => c.slice(0, 4)), segments.map((c) => (c[4] * Math.PI) / 180));
    });
  }

  sequence(name, title) {
    return { format: 1, name, title, steps: this.steps };
  }
}
