// Crease kinds read from the positions (what the crease-pattern view shows
// while a fold is being made) agree with the solver's own assignment, on the
// real solver.

import { describe, expect, it } from 'vitest';
import { creaseKindsFromPositions } from '../../web/render/crease-kinds';
import { edgeFaces } from '../../web/render/paper-geometry';
import { readModelBuffers } from '../../web/solver/model-buffers';
import { EdgeKind } from '../../web/solver/protocol';
import { loadSolver, relaxFully } from './support/real-wasm';

const PaperClass = loadSolver();

/** The square creased at x = 0.5 with the right half turned by `degrees` (the solver's sense about the crease). */
function halfFolded(degrees: number) {
  const paper = new PaperClass();
  paper.splitOrthographic([0.5, -0.5, 1], [0.5, 1.5, 1], [0, 0, -1]);
  const right = paper.faceAt(0.75, 0.5);
  if (degrees !== 0) paper.rotateFace(right, paper.axisFor(right, [0.9, 0.5, 0]), (degrees * Math.PI) / 180, (5 * Math.PI) / 180);
  relaxFully(paper);
  const model = readModelBuffers(paper);
  paper.free();
  const crease = Array.from({ length: model.edgeCount }, (_, e) => e).find((e) => model.edges[e * 3 + 2] !== EdgeKind.boundary)!;
  return { model, crease, kinds: creaseKindsFromPositions(model, edgeFaces(model), model) };
}

describe('crease kinds from positions', () => {
  it.each([90, -90, 45, -135])('match the solver at %i°', (degrees) => {
    const { model, crease, kinds } = halfFolded(degrees);
    expect(model.edges[crease * 3 + 2]).not.toBe(EdgeKind.flat);
    expect(kinds[crease]).toBe(model.edges[crease * 3 + 2]);
  });

  it('call an unfolded crease flat, and the boundary boundary', () => {
    const { model, crease, kinds } = halfFolded(0);
    expect(kinds[crease]).toBe(EdgeKind.flat);
    for (let e = 0; e < model.edgeCount; e++) if (e !== crease) expect(kinds[e]).toBe(EdgeKind.boundary);
  });

  it('cannot tell at a flat fold, and say so (−1) rather than guess', () => {
    const { crease, kinds } = halfFolded(180);
    expect(kinds[crease]).toBe(-1);
  });
});
