// The geometry the renderer draws, from the real solver's buffers.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  creaseSegments,
  edgeFaces,
  faceLoops,
  layerGap,
  layerOffsets,
  locateOnSheet,
  sheetTriangles,
} from '../../web/render/paper-geometry';
import { readFoldModel, readModelBuffers } from '../../web/solver/model-buffers';
import { foldedInHalf, loadSolver } from './support/real-wasm';

const Paper = loadSolver();
const unit = fc.double({ min: 0.001, max: 0.999, noNaN: true });

describe('on the fresh sheet', () => {
  const model = readModelBuffers(new Paper());

  it('faces face +z, and the sheet is drawn as separate triangles with that normal', () => {
    expect(Array.from(model.faceNormals)).toEqual([0, 0, 1]);
    const { position, normal } = sheetTriangles(model, model);
    expect(position.length).toBe((model.triangles.length / 4) * 9);
    for (let i = 0; i < normal.length; i += 3) expect([normal[i], normal[i + 1], normal[i + 2]]).toEqual([0, 0, 1]);
  });

  it('every crease-pattern point inside the square is where it was drawn', () => {
    fc.assert(
      fc.property(unit, unit, (x, y) => {
        const located = locateOnSheet(model, model, [x, y]);
        expect(located).not.toBeNull();
        expect(located!.point[0]).toBeCloseTo(x, 6);
        expect(located!.point[1]).toBeCloseTo(y, 6);
        expect(located!.point[2]).toBeCloseTo(0, 6);
      }),
    );
  });

  it('points off the sheet are not found', () => {
    fc.assert(
      fc.property(fc.double({ min: 1.001, max: 10, noNaN: true }), unit, (x, y) => {
        expect(locateOnSheet(model, model, [x, y])).toBeNull();
        expect(locateOnSheet(model, model, [y, -x])).toBeNull();
      }),
    );
  });

  it('the boundary outline is four edges of length 1, each with one face', () => {
    const faces = edgeFaces(model);
    const offsets = layerOffsets(model, model.faceNormals);
    const { lineDistance } = creaseSegments(model, faces, model.positions, offsets);
    for (let e = 0; e < model.edgeCount; e++) {
      expect(faces[e * 2]).toBe(0);
      expect(faces[e * 2 + 1]).toBe(-1);
      expect(lineDistance[e * 2]).toBe(0);
      expect(lineDistance[e * 2 + 1]).toBeCloseTo(1, 6);
    }
  });
});

describe('folded in half', () => {
  const paper = foldedInHalf(Paper);
  const model = readFoldModel(paper);
  const normals = model.faceNormals;
  const offsets = layerOffsets(model, normals);

  it('the two halves face opposite ways and are drawn apart in their layer order', () => {
    const [n0z, n1z] = [normals[2]!, normals[5]!];
    expect(n0z * n1z).toBeCloseTo(-1, 4);
    // Drawn height of each face = its offset along z; FOLD faceOrders [f, g, s] says f is above g
    // (s = +1) or below (−1) on the side g's normal points to.
    const [f, g, s] = Array.from(model.faceOrders) as [number, number, number];
    const height = (face: number) => offsets[face * 3 + 2]!;
    const gNormalZ = normals[g * 3 + 2]!;
    expect(Math.sign((height(f) - height(g)) * gNormalZ)).toBe(s);
    expect(Math.abs(height(f) - height(g))).toBeCloseTo(layerGap * Math.abs(model.faceLayers[f]! - model.faceLayers[g]!), 8);
  });

  it('the edge between the halves has both faces beside it', () => {
    const faces = edgeFaces(model);
    const shared = Array.from({ length: model.edgeCount }, (_, e) => e).filter((e) => faces[e * 2 + 1]! >= 0);
    expect(shared).toHaveLength(1);
    expect(new Set([faces[shared[0]! * 2], faces[shared[0]! * 2 + 1]])).toEqual(new Set([0, 1]));
  });

  it('a point of the right half lands mirrored onto the left half, on its own layer', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.51, max: 0.99, noNaN: true }), unit, (x, y) => {
        const located = locateOnSheet(model, model, [x, y])!;
        expect(located.face).toBe(paper.faceAt(x, y));
        expect(located.point[0]).toBeCloseTo(1 - x, 3);
        expect(located.point[1]).toBeCloseTo(y, 3);
        expect(located.point[2]).toBeCloseTo(offsets[located.face * 3 + 2]!, 3);
      }),
    );
  });

  it('a point on the fold is reported on the face nearest the viewer', () => {
    const fromAbove = locateOnSheet(model, model, [0.5, 0.5], (p) => p[2])!;
    const fromBelow = locateOnSheet(model, model, [0.5, 0.5], (p) => -p[2])!;
    expect(fromAbove.face).not.toBe(fromBelow.face);
    expect(fromAbove.point[2]).toBeGreaterThan(fromBelow.point[2]);
  });

  it('face loops list every vertex of every face', () => {
    const loops = faceLoops(model.faceVertices);
    expect(loops).toHaveLength(model.faceCount);
    expect(new Set(loops.flatMap((l) => Array.from(l)))).toEqual(new Set(Array.from({ length: model.vertexCount }, (_, v) => v)));
  });
});
