// The FOLD export of a real fold sequence (replayed in the real WASM), read
// back by the FOLD authors' own library: the crease pattern at the top level,
// the folded form, one frame per step, and the log that reopens as the
// sequence.

import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import type { FoldFile, FoldFrame, FoldStep } from '../../web/fold-export';
import { openFoldFile } from '../../web/sequence/fold-import';
import type { RecordedOperation } from '../../web/sequence/recorded-operation';
import { exportedFold } from './support/gallery-exports';

const require = createRequire(import.meta.url);
interface FoldObject {
  vertices_coords?: number[][];
  edges_vertices?: number[][];
  edges_assignment?: string[];
  faces_vertices?: number[][];
  faces_edges?: number[][];
  vertices_flatFoldCoords?: number[][];
}
const fold = require('fold') as {
  filter: {
    numVertices(f: object): number;
    numEdges(f: object): number;
    numFaces(f: object): number;
    mountainEdges(f: object): number[];
    valleyEdges(f: object): number[];
    flatEdges(f: object): number[];
    boundaryEdges(f: object): number[];
  };
  convert: {
    faces_vertices_to_edges(f: object): { edges_vertices: number[][]; edges_assignment: (string | null)[] };
    edges_vertices_to_faces_vertices(f: FoldObject): FoldObject;
    flatFoldedGeometry(f: FoldObject, rootFace?: number): number;
  };
};

const edgeKey = ([a, b]: readonly number[]) => `${Math.min(a!, b!)}-${Math.max(a!, b!)}`;
/** A face loop up to where it starts: the same face whichever vertex a tool lists first. */
const faceKey = (loop: readonly number[]) => {
  const start = loop.indexOf(Math.min(...loop));
  return [...loop.slice(start), ...loop.slice(0, start)].join(',');
};

/** Replays a log from a fresh sheet as the worker does, with the model after every step. */
function exportOf(operations: RecordedOperation[]): { file: FoldFile; steps: FoldStep[] } {
  const { file, steps } = exportedFold(operations, 'Test fold');
  return { file: JSON.parse(JSON.stringify(file)) as FoldFile, steps };
}

const creaseInHalf: RecordedOperation = { kind: 'crease', segments: [0.5, 0, 0.5, 1] };
const creaseDiagonal: RecordedOperation = { kind: 'crease', segments: [0, 0, 0.5, 0.5] };
/** Turns the right half by 180° about x = 0.5, towards its front (a valley fold). */
const valleyRight: RecordedOperation = { kind: 'fold', face: [0.75, 0.5], axis: [0.5, 0.5], angle: 18000 };
const mountainRight: RecordedOperation = { kind: 'fold', face: [0.75, 0.5], axis: [0.5, 0.5], angle: -18000 };
const squash: RecordedOperation = { kind: 'squash', direction: [0, 0, -1], point: [0.5, 0.5, 0], factor: 1000 };

function signedArea(loop: readonly number[], coords: number[][]): number {
  let area = 0;
  loop.forEach((v, i) => {
    const [x0, y0] = coords[v]!;
    const [x1, y1] = coords[loop[(i + 1) % loop.length]!]!;
    area += x0! * y1! - x1! * y0!;
  });
  return area / 2;
}

describe('toFold: a valley fold in half, then a squash', () => {
  const operations = [creaseInHalf, valleyRight, squash];
  const { file, steps } = exportOf(operations);
  const finalModel = steps.at(-1)!.model;

  it('frame 0 is the final crease pattern, in 2D, as the fold library counts it', () => {
    expect(file.file_spec).toBe(1.2);
    expect(file.frame_classes).toEqual(['creasePattern']);
    expect(file.frame_attributes).toEqual(['2D']);
    expect(file.file_title).toBe('Test fold');
    expect(fold.filter.numVertices(file)).toBe(finalModel.vertexCount);
    expect(fold.filter.numFaces(file)).toBe(finalModel.faceCount);
    expect(fold.filter.numEdges(file)).toBe(finalModel.edgeCount);
    for (const coords of file.vertices_coords!) expect(coords).toHaveLength(2);
    // The unfolded unit square, with the crease at x = 0.5.
    const xs = file.vertices_coords!.map(([x]) => x!);
    expect([Math.min(...xs), Math.max(...xs)]).toEqual([0, 1]);
  });

  it('the crease made is the one valley, at +180°, and everything else boundary', () => {
    const valleys = fold.filter.valleyEdges(file);
    expect(valleys).toHaveLength(1);
    expect(fold.filter.mountainEdges(file)).toHaveLength(0);
    expect(fold.filter.boundaryEdges(file)).toHaveLength(file.edges_vertices!.length - 1);
    const [a, b] = file.edges_vertices![valleys[0]!]!;
    expect([file.vertices_coords![a]![0], file.vertices_coords![b]![0]]).toEqual([0.5, 0.5]);
    expect(file.edges_foldAngle![valleys[0]!]).toBeCloseTo(180, 0);
    file.edges_foldAngle!.forEach((angle, e) => {
      if (e !== valleys[0]) expect(angle).toBe(0);
    });
  });

  it('faces are counter-clockwise, the very faces the fold library traces from the edges', () => {
    for (const face of file.faces_vertices!) expect(signedArea(face, file.vertices_coords!)).toBeGreaterThan(0);
    const traced: FoldObject = { vertices_coords: file.vertices_coords!, edges_vertices: file.edges_vertices! };
    fold.convert.edges_vertices_to_faces_vertices(traced);
    // The library also returns the outer face (clockwise): keep the counter-clockwise ones.
    const inner = traced.faces_vertices!.filter((loop) => signedArea(loop, file.vertices_coords!) > 0);
    expect(new Set(inner.map(faceKey))).toEqual(new Set(file.faces_vertices!.map(faceKey)));
    const derived = fold.convert.faces_vertices_to_edges({ faces_vertices: file.faces_vertices });
    expect(new Set(derived.edges_vertices.map(edgeKey))).toEqual(new Set(file.edges_vertices!.map(edgeKey)));
  });

  it('the folded-form frame is the 3D state, where the fold library folds the crease pattern flat', () => {
    const folded = file.file_frames[0]!;
    expect(folded).toMatchObject({ frame_classes: ['foldedForm'], frame_attributes: ['3D'], frame_parent: 0, frame_inherit: true });
    expect(folded.vertices_coords).toHaveLength(finalModel.vertexCount);
    for (const coords of folded.vertices_coords!) expect(coords).toHaveLength(3);
    expect(folded.faceOrders).toEqual(
      Array.from({ length: finalModel.faceOrders.length / 3 }, (_, i) => Array.from(finalModel.faceOrders.subarray(i * 3, i * 3 + 3))),
    );
    expect(folded.faceOrders).toHaveLength(1);
    // The face that stayed put is the root of the library's reflections.
    const cp = file.vertices_coords!;
    const root = file.faces_vertices!.findIndex((loop) =>
      loop.every((v) => Math.hypot(folded.vertices_coords![v]![0]! - cp[v]![0]!, folded.vertices_coords![v]![1]! - cp[v]![1]!) < 1e-3),
    );
    expect(root).toBe(1); // the left half, the face the valley fold left in place
    const copy: FoldObject = structuredClone({
      vertices_coords: cp,
      edges_vertices: file.edges_vertices!,
      edges_assignment: file.edges_assignment!,
      faces_vertices: file.faces_vertices!,
      faces_edges: [], // the library fills it in, but only when it exists
    });
    fold.convert.flatFoldedGeometry(copy, root);
    copy.vertices_flatFoldCoords!.forEach(([x, y], v) => {
      expect(folded.vertices_coords![v]![0]).toBeCloseTo(x!, 3);
      expect(folded.vertices_coords![v]![1]).toBeCloseTo(y!, 3);
      expect(Math.abs(folded.vertices_coords![v]![2]!)).toBeLessThan(1e-3);
    });
  });

  it('has one frame per step, each its own topology, named for the step', () => {
    const stepFrames = file.file_frames.slice(1);
    expect(stepFrames).toHaveLength(operations.length);
    expect(stepFrames.map((f) => f.frame_title)).toEqual(['Crease', 'Valley fold', 'Squash']);
    stepFrames.forEach((frame: FoldFrame, i) => {
      const model = steps[i]!.model;
      expect(frame).toMatchObject({ frame_classes: ['foldedForm'], frame_inherit: false });
      expect(fold.filter.numVertices(frame)).toBe(model.vertexCount);
      expect(fold.filter.numFaces(frame)).toBe(model.faceCount);
      expect(frame.edges_assignment).toHaveLength(model.edgeCount);
      const derived = fold.convert.faces_vertices_to_edges({ faces_vertices: frame.faces_vertices });
      expect(new Set(derived.edges_vertices.map(edgeKey))).toEqual(new Set(frame.edges_vertices!.map(edgeKey)));
    });
    // After the crease: two flat faces and an unfolded crease; after the fold: folded.
    expect(stepFrames[0]!.faces_vertices).toHaveLength(2);
    expect(fold.filter.flatEdges(stepFrames[0]!)).toHaveLength(1);
    expect(stepFrames[0]!.vertices_coords!.every(([, , z]) => Math.abs(z!) < 1e-6)).toBe(true);
    expect(fold.filter.valleyEdges(stepFrames[1]!)).toHaveLength(1);
    expect(stepFrames[1]!.vertices_coords!.some(([x]) => x! > 0.6)).toBe(false);
  });

  it('carries the operation log under tsuru:ops, and opens again as that sequence', () => {
    expect(file['tsuru:ops']).toEqual(operations);
    expect(openFoldFile(JSON.stringify(file))).toEqual({ kind: 'sequence', title: 'Test fold', operations });
  });
});

describe('toFold: step names', () => {
  it('a fold the other way is a mountain fold, at −180°, and a second crease makes more faces', () => {
    const { file } = exportOf([creaseInHalf, mountainRight, creaseDiagonal]);
    expect(file.file_frames.slice(1).map((f) => f.frame_title)).toEqual(['Crease', 'Mountain fold', 'Crease']);
    // The fold line at x = 0.5, in two edges now that the diagonal ends on it.
    const mountains = fold.filter.mountainEdges(file);
    expect(mountains).toHaveLength(2);
    expect(fold.filter.valleyEdges(file)).toHaveLength(0);
    for (const e of mountains) {
      expect(file.edges_foldAngle![e]).toBeCloseTo(-180, 0);
      for (const v of file.edges_vertices![e]!) expect(file.vertices_coords![v]![0]).toBe(0.5);
    }
    expect(file.file_frames.slice(1).map((frame) => frame.faces_vertices!.length)).toEqual([2, 2, 3]);
  });

  it('a fresh sheet is one boundary square and no steps', () => {
    const { file } = exportOf([]);
    expect(file.file_frames).toHaveLength(1);
    expect(file.faces_vertices).toHaveLength(1);
    expect(fold.filter.boundaryEdges(file)).toHaveLength(4);
    expect(file['tsuru:ops']).toEqual([]);
  });
});
