// The paper's reference integrator (tests/bench/reference-integrator.ts) and
// the WASM production solver relax the same springs from the same start to a
// rest state; and the production solver is deterministic across runs.

import { describe, expect, it } from 'vitest';
import { maxRelativeError, referenceDefaults, referenceRelax } from '../bench/reference-integrator';
import { loadSolver } from './support/real-wasm';
import { faceLoops } from '../../web/solver/model-buffers';

const Paper = loadSolver();
type PaperInstance = InstanceType<typeof Paper>;

/** A sheet with three crossing creases and the corner face turned 20°, with the springs alone to follow. */
function turnedCorner(): { paper: PaperInstance; face: number } {
  const paper = new Paper();
  paper.splitOrthographic([0, 0.6, 5], [1, 0.4, 5], [0, 0, -1]);
  paper.splitOrthographic([0.3, 0, 5], [0.6, 1, 5], [0, 0, -1]);
  paper.splitOrthographic([0, 0.2, 5], [1, 0.9, 5], [0, 0, -1]);
  paper.setPredictFlap(false);
  const face = paper.faceAt(0.01, 0.01);
  paper.beginRotation(face, paper.axisForCreasePattern(face, [0, 0]));
  paper.setRotation((20 * Math.PI) / 180);
  return { paper, face };
}

/**
 * The square creased along x = 0.5 and y = 0.5, the right half folded up 90°,
 * then the top-right quarter turned 30° further with the springs alone to
 * follow: its neighbour across x = 0.5 must turn along the degree-4 vertex.
 */
function turnedQuarter(): { paper: PaperInstance; face: number } {
  const paper = new Paper();
  paper.splitOrthographic([0.5, -1, 5], [0.5, 2, 5], [0, 0, -1]);
  const right = paper.faceAt(0.9, 0.5);
  paper.rotateFace(right, paper.axisForCreasePattern(right, [0.9, 0.5]), Math.PI / 2, 0.1);
  paper.splitOrthographic([-1, 0.5, 5], [2, 0.5, 5], [0, 0, -1]);
  paper.setPredictFlap(false);
  const face = paper.faceAt(0.25, 0.9);
  paper.beginRotation(face, paper.axisForCreasePattern(face, [0.25, 0.95]));
  paper.setRotation((30 * Math.PI) / 180);
  return { paper, face };
}

function faceVertices(paper: PaperInstance, face: number): number[] {
  return Array.from(faceLoops(paper.faceVertices())[face]!);
}

describe('reference integrator and production solver', () => {
  it('both settle the same springs from the same start, and the turned face stays put', () => {
    const { paper, face } = turnedQuarter();
    const start = paper.positionsF64();
    const pinned = new Uint8Array(paper.vertexCount());
    for (const v of faceVertices(paper, face)) pinned[v] = 1;
    const model = { positions: start.slice(), springs: paper.springs(), rest: paper.springRestLengths(), pinned };
    expect(maxRelativeError(model)).toBeGreaterThan(1e-2);

    const reference = referenceRelax(model, { ...referenceDefaults, tolerance: 1e-4, maxSteps: 2_000_000 });
    expect(reference.settled).toBe(true);
    expect(maxRelativeError(model)).toBeLessThanOrEqual(1e-4);

    let result = paper.relax(50, 1e-4);
    for (let calls = 0; !result.settled && calls < 200; calls++) result = paper.relax(50, 1e-4);
    expect(result.settled).toBe(true);
    expect(paper.maxSpringError()).toBeLessThanOrEqual(1e-4);

    const solved = paper.positionsF64();
    for (const v of faceVertices(paper, face)) {
      for (let c = 0; c < 3; c++) {
        expect(solved[3 * v + c]).toBe(start[3 * v + c]);
        expect(model.positions[3 * v + c]).toBe(start[3 * v + c]);
      }
    }
    paper.free();
  });

  it('gives bit-identical positions for the same operations', () => {
    const run = () => {
      const { paper } = turnedCorner();
      for (let k = 0; k < 20; k++) paper.relax(5, 1e-6);
      paper.endRotation();
      paper.commitSquash([0.1, 0.2, -1], [0, 0, 0], 0.5);
      for (let k = 0; k < 20; k++) paper.relax(5, 1e-6);
      const positions = paper.positionsF64();
      paper.free();
      return positions;
    };
    const [a, b] = [run(), run()];
    expect(a.every(Number.isFinite)).toBe(true);
    expect(Array.from(a)).toEqual(Array.from(b));
  });
});
