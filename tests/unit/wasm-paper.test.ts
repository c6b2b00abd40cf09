// The real solver WASM, loaded in Node through the worker's glue: the calls
// the worker makes, and what they give back.

import { describe, expect, it } from 'vitest';
import { faceLoops, readModelBuffers } from '../../web/solver/model-buffers';
import { solverLimits } from '../../web/solver/paper';
import { ANGLE_STEPS_PER_DEGREE, FACTOR_STEPS, GRID } from '../../web/sequence/recorded-operation';
import { MAX_OPERATIONS, MAX_SEGMENTS } from '../../web/sequence/share-link';
import { EdgeKind } from '../../web/solver/protocol';
import { operationOf } from '../../web/sequence/share-link';
import { MAX_PATTERN_EDGES } from '../../web/sequence/fold-import';
import { foldedInHalf, loadSolver, relaxFully } from './support/real-wasm';

const Paper = loadSolver();

describe('the WASM Paper', () => {
  it('starts as the unit square: one face, four vertices, four boundary edges', () => {
    const paper = new Paper();
    const model = readModelBuffers(paper);
    expect([model.faceCount, model.vertexCount, model.edgeCount, model.creaseCount]).toEqual([1, 4, 4, 0]);
    expect(model.positions.length).toBe(4 * 3);
    const xs = [0, 1, 2, 3].map((v) => model.positions[v * 3]!);
    const ys = [0, 1, 2, 3].map((v) => model.positions[v * 3 + 1]!);
    expect([Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)]).toEqual([0, 1, 0, 1]);
    expect(Array.from({ length: 4 }, (_, v) => model.positions[v * 3 + 2])).toEqual([0, 0, 0, 0]);
    for (let e = 0; e < model.edgeCount; e++) expect(model.edges[e * 3 + 2]).toBe(EdgeKind.boundary);
    paper.free();
  });

  it('is already settled, and relax says so', () => {
    const paper = new Paper();
    expect(paper.relax(25, 1e-5)).toEqual({ iterations: 0, maxError: 0, settled: true });
    paper.free();
  });

  it('triangles face the front (+z) on the fresh sheet', () => {
    const paper = new Paper();
    const { triangles, positions } = readModelBuffers(paper);
    for (let i = 0; i < triangles.length; i += 4) {
      const [a, b, c] = [triangles[i]! * 3, triangles[i + 1]! * 3, triangles[i + 2]! * 3];
      const cross =
        (positions[b]! - positions[a]!) * (positions[c + 1]! - positions[a + 1]!) -
        (positions[b + 1]! - positions[a + 1]!) * (positions[c]! - positions[a]!);
      expect(cross).toBeGreaterThan(0);
    }
    paper.free();
  });

  it('a split through the middle makes two faces and one flat crease', () => {
    const paper = new Paper();
    expect(paper.splitOrthographic([0.5, -0.5, 1], [0.5, 1.5, 1], [0, 0, -1])).toBe(1);
    const model = readModelBuffers(paper);
    expect(model.faceCount).toBe(2);
    expect(model.creaseCount).toBe(1);
    const kinds = Array.from({ length: model.edgeCount }, (_, e) => model.edges[e * 3 + 2]);
    expect(kinds.filter((k) => k === EdgeKind.flat)).toHaveLength(1);
    paper.free();
  });

  it('folding in half stacks the two halves, and the snapshot restores it exactly', () => {
    const paper = foldedInHalf(Paper);
    const model = readModelBuffers(paper);
    // Every vertex now lies on the left half.
    for (let v = 0; v < model.vertexCount; v++) expect(model.positions[v * 3]!).toBeLessThan(0.5 + 1e-4);
    // The crease is folded all the way: a mountain or valley at ±180°.
    const crease = Array.from({ length: model.edgeCount }, (_, e) => e).find(
      (e) => model.edges[e * 3 + 2] === EdgeKind.mountain || model.edges[e * 3 + 2] === EdgeKind.valley,
    )!;
    expect(Math.abs(model.foldAngles[crease]!)).toBeCloseTo(180, 0);
    // The two faces are stacked in different layers, and the order says which is above.
    expect(model.faceLayers[0]).not.toBe(model.faceLayers[1]);
    expect(paper.faceOrders().length).toBe(3);

    const restored = Paper.fromSnapshot(paper.snapshot());
    expect(Array.from(restored.positionsF64())).toEqual(Array.from(paper.positionsF64()));
    expect(Array.from(restored.faceLayers())).toEqual(Array.from(model.faceLayers));
    restored.free();
    paper.free();
  });

  it('bad snapshot bytes throw an ordinary error, not a panic', () => {
    let caught: unknown;
    try {
      Paper.fromSnapshot(new Uint8Array([1, 2, 3]));
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(Error);
    expect(caught).not.toBeInstanceOf(WebAssembly.RuntimeError);
    expect(caught).toMatchObject({ reason: 'bad-snapshot' });
  });

  it('one model view: face loops, the faces of each edge and the front normals', () => {
    const paper = new Paper();
    paper.splitOrthographic([0.5, -0.5, 1], [0.5, 1.5, 1], [0, 0, -1]);
    const model = readModelBuffers(paper);
    const loops = [...faceLoops(model.faceVertices)].map((loop) => Array.from(loop));
    expect(loops.map((loop) => loop.length)).toEqual([4, 4]);
    expect(new Set(loops.flat()).size).toBe(model.vertexCount);
    const { NO_FACE } = solverLimits();
    const faces = Array.from({ length: model.edgeCount }, (_, e) => [model.edgeFaces[2 * e]!, model.edgeFaces[2 * e + 1]!]);
    // Six boundary edges have one face, the crease has both.
    expect(faces.filter(([, g]) => g === NO_FACE)).toHaveLength(6);
    expect(faces.filter(([, g]) => g !== NO_FACE).map(([f, g]) => [f, g].sort())).toEqual([[0, 1]]);
    expect(Array.from(model.faceNormals)).toEqual([0, 0, 1, 0, 0, 1]);
    // The normals of positions the paper is not at (a frame shown, not made): stood up on the x axis, (x, y, 0) → (x, 0, y), the fronts face −y.
    const standing = model.positions.map((_, i) => (i % 3 === 1 ? 0 : i % 3 === 2 ? model.positions[i - 1]! : model.positions[i]!));
    expect(Array.from(paper.faceNormalsOf(standing))).toEqual([0, -1, 0, 0, -1, 0]);
    expect(() => paper.faceNormalsOf(new Float32Array(3))).toThrow(expect.objectContaining({ reason: 'bad-positions' }));
    paper.free();
  });

  it('exports the constants the solver owns', () => {
    expect(solverLimits()).toEqual({
      NO_FACE: 0xffff_ffff, MAX_FACES: 20_001, MAX_PATTERN_SEGMENTS: 4_000, ANGLE_STEP_DEGREES: 0.01, SEGMENT_TOLERANCE: 1e-5,
      GRID: 2 ** 20, FACTOR_STEPS: 1000, MAX_OPERATIONS: 2_000, MAX_SEGMENTS: 20_000,
    });
    // The page opens crease patterns and reads links without the WASM: its caps and grid must be the solver's.
    expect(MAX_PATTERN_EDGES).toBe(solverLimits().MAX_PATTERN_SEGMENTS);
    expect([GRID, ANGLE_STEPS_PER_DEGREE * solverLimits().ANGLE_STEP_DEGREES, FACTOR_STEPS]).toEqual([solverLimits().GRID, 1, solverLimits().FACTOR_STEPS]);
    expect([MAX_OPERATIONS, MAX_SEGMENTS]).toEqual([solverLimits().MAX_OPERATIONS, solverLimits().MAX_SEGMENTS]);
  });

  it('relaxation converges after a rotation is set live', () => {
    const paper = new Paper();
    paper.splitOrthographic([0.5, -0.5, 1], [0.5, 1.5, 1], [0, 0, -1]);
    const right = paper.faceAt(0.75, 0.5);
    paper.beginRotation(right, paper.axisFor(right, [0.9, 0.5, 0]));
    paper.setRotation(Math.PI / 2);
    const { maxError, settled } = relaxFully(paper);
    expect(settled).toBe(true);
    expect(maxError).toBeLessThan(1e-5);
    expect(paper.rotationAxis()?.angle).toBe(Math.PI / 2);
    // Ending the gesture commits it: the fold as recorded, about the crease's midpoint, by a quarter turn.
    const recorded = operationOf(paper.endRotation());
    expect(recorded).toMatchObject({ kind: 'fold', axis: [0.5, 0.5] });
    if (recorded.kind !== 'fold') throw new Error('not a fold');
    expect(Math.abs(recorded.angle)).toBe(9000);
    // The right half stands up: some vertex has left the table.
    const z = Array.from(paper.positions()).filter((_, i) => i % 3 === 2);
    expect(Math.max(...z.map(Math.abs))).toBeGreaterThan(0.4);
    paper.free();
  });
});
