// Loads the real solver WASM, as built by scripts/setup.mjs, into Node through
// the same typed wrapper (web/solver/paper.ts) the worker uses.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadSolverSync, Paper, type SolveReport } from '../../../web/solver/paper';
import { encodeLog } from '../../../web/sequence/share-link';
import type { RecordedOperation } from '../../../web/sequence/recorded-operation';

let loaded = false;

export function loadSolver(): typeof Paper {
  if (!loaded) {
    loadSolverSync(readFileSync(fileURLToPath(new URL('../../../web/solver-wasm/solver_bg.wasm', import.meta.url))));
    loaded = true;
  }
  return Paper;
}

/** A log replayed from a fresh sheet by the solver, as the worker replays it. */
export function replayed(ops: readonly RecordedOperation[]): Paper {
  return loadSolver().replay(encodeLog(ops));
}

/** Relaxes until settled, as the worker's slices would. */
export function relaxFully(paper: Paper, maxCalls = 10_000): SolveReport {
  let result = paper.relax(25, 1e-5);
  for (let calls = 1; !result.settled && calls < maxCalls; calls++) result = paper.relax(25, 1e-5);
  return result;
}

/** The unit square folded in half along x = 0.5: the right half turned over onto the left. */
export function foldedInHalf(PaperClass: typeof Paper): Paper {
  const paper = new PaperClass();
  const split = paper.splitOrthographic([0.5, -0.5, 1], [0.5, 1.5, 1], [0, 0, -1]);
  if (split !== 1) throw new Error(`expected one face split, got ${split}`);
  const right = paper.faceAt(0.75, 0.5);
  const axis = paper.axisFor(right, [0.9, 0.5, 0]);
  paper.rotateFace(right, axis, Math.PI, (5 * Math.PI) / 180);
  relaxFully(paper);
  return paper;
}
