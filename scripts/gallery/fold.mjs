// Folding in Tsuru from a script, by the app's own code path: every step is
// a gesture committed by the solver (recorded on the live paper, the paper
// back to the state before, the recorded operation applied), then settled
// as the app's worker settles it, so a gallery sequence is a sequence
// folded in Tsuru. Used by scripts/gallery/make.mjs.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { runnerImport } from 'vite';
import { flapOf, foldLine, foldTargets, openTargets, readModel, segmentsOf } from './flaps.mjs';

const root = join(import.meta.dirname, '..', '..');

/** The solver's typed wrapper, the model view and the log codec, as the app uses them. */
export async function loadTsuru() {
  const load = async (path) => (await runnerImport(join(root, path), { logLevel: 'silent', configFile: false })).module;
  const solver = await load('web/solver/paper.ts');
  solver.loadSolverSync(readFileSync(join(root, 'web', 'solver-wasm', 'solver_bg.wasm')));
  const model = await load('web/solver/model-buffers.ts');
  const link = await load('web/sequence/share-link.ts');
  return { ...solver, ...model, ...link };
}

/** A folding session: a paper, its log, captions. */
export class Folder {
  constructor(tsuru) {
    this.t = tsuru;
    this.paper = new tsuru.Paper();
    this.steps = [];
  }

  /** Keeps what a committed gesture recorded, once the paper has settled as the worker settles it. */
  committed(caption, { recorded }) {
    if (!recorded) throw new Error(`${caption}: nothing changed`);
    this.paper.settleFinish();
    const operation = this.t.operationOf(recorded);
    this.steps.push({ caption, operation });
    return operation;
  }

  /** A fold line seen from above through two world points (x, y), through every layer under it. */
  crease(caption, [x0, y0], [x1, y1]) {
    const [dx, dy] = [(x1 - x0) * 1e-3, (y1 - y0) * 1e-3];
    const commit = this.paper.commitOrthographic([x0 - dx, y0 - dy, 5], [x1 + dx, y1 + dy, 5], [0, 0, -1]);
    if (commit.facesSplit === 0) throw new Error(`${caption}: the line cut nothing`);
    return this.committed(caption, commit);
  }

  /**
   * Turns the face at crease-pattern point `at` about its crease through
   * crease-pattern point `axis`, by `degrees`; `towards` +1 lifts it
   * towards the viewer (+z) first, −1 away.
   */
  fold(caption, at, axis, degrees, towards = 1) {
    const p = this.paper;
    const face = p.faceAt(at[0], at[1]);
    if (face < 0) throw new Error(`${caption}: no face at ${at}`);
    const edge = p.edgeAt(face, axis[0], axis[1]);
    if (edge < 0 || p.edgeFaces()[2 * edge + 1] === this.t.solverLimits().NO_FACE) throw new Error(`${caption}: no crease of that face at ${axis}`);
    const angle = ((degrees * Math.PI) / 180) * p.turnSense(face, edge, at, [0, 0, towards]);
    return this.committed(caption, p.commitRotate(face, edge, angle));
  }

  /**
   * A collapse: every crease on each crease-pattern segment [x0, y0, x1, y1,
   * degrees] driven to its angle (positive valley) together, the face at
   * crease-pattern point `fixed` staying where it is.
   */
  collapse(caption, fixed, creases) {
    const commit = this.paper.commitCollapse(
      fixed,
      creases.flatMap((c) => c.slice(0, 4)),
      creases.map((c) => (c[4] * Math.PI) / 180),
    );
    return this.committed(caption, commit);
  }

  /**
   * A flat fold planned on the model: the flap cut loose by a fold line —
   * [world line, the crease operation that creased it] — and grown from the faces `seeds(face)` picks on the
   * side of `towards` … turns over the line as one (`kind` 'valley': it
   * rises first when `up` is 1, sinks when −1), or is inside-reverse-folded
   * (`kind` 'reverse': the layers `front(face)` picks turn in from the
   * front, the others from the back, and the flap turns inside out), or
   * turned back towards flat by `degrees` as one piece (`kind` 'open').
   * Committed as a collapse, with a face off the flap staying still.
   */
  flap(caption, [world, creaseOp], { seeds, kind = 'valley', up = 1, front, degrees = 90 }) {
    const p = this.paper;
    const line = foldLine(this.t, world, creaseOp);
    const model = readModel(this.t, p);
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
      targets = foldTargets(p, model, line, moving, (e) => (isFront(still(e)) ? -1 : 1), inside);
    } else if (kind === 'open') {
      targets = openTargets(p, model, line, moving, degrees);
    } else {
      targets = foldTargets(p, model, line, moving, () => up);
    }
    const fixed = model.faces.find((f) => !moving.has(f.face) && p.faceAt(f.cpCentre[0], f.cpCentre[1]) === f.face);
    const segments = segmentsOf(targets);
    const commit = p.commitCollapse(fixed.cpCentre, segments.flatMap((c) => c.slice(0, 4)), segments.map((c) => (c[4] * Math.PI) / 180));
    return this.committed(caption, commit);
  }

  sequence(name, title) {
    return { format: 1, name, title, steps: this.steps };
  }
}
