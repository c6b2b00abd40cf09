// The probe the tools see the scene through, on the real solver's model and
// three.js's real raycaster (both run in Node): picking finds the layer on
// top, and only the topmost vertices and edges are offered for snapping, from
// above and from below.

import { BackSide, BufferAttribute, BufferGeometry, FrontSide, Mesh, MeshBasicMaterial, PerspectiveCamera } from 'three';
import { describe, expect, it } from 'vitest';
import { PaperProbe, type ProbeSource } from '../../web/interaction/paper-probe';
import { sheetTriangles } from '../../web/render/paper-geometry';
import { readModelBuffers } from '../../web/solver/model-buffers';
import { loadSolver, relaxFully } from './support/real-wasm';

const PaperClass = loadSolver();

/** The square folded along the diagonal (0,0)–(1,1): the corner (1,0) turned over onto (0,1), on top. */
function diagonalFold() {
  const paper = new PaperClass();
  paper.splitOrthographic([0, 0, 1], [1, 1, 1], [0, 0, -1]);
  const face = paper.faceAt(0.8, 0.2);
  paper.rotateFace(face, paper.axisFor(face, [0.8, 0.2, 0]), -Math.PI, (5 * Math.PI) / 180);
  relaxFully(paper);
  const model = readModelBuffers(paper);
  paper.free();
  return { model, folded: face };
}

function sourceFor(model: ReturnType<typeof diagonalFold>['model'], eyeZ: number): ProbeSource & { sheetVersion: number } {
  const geometry = new BufferGeometry();
  const sheet = sheetTriangles(model, model);
  geometry.setAttribute('position', new BufferAttribute(sheet.position, 3));
  const meshes = [new Mesh(geometry, new MeshBasicMaterial({ side: FrontSide })), new Mesh(geometry, new MeshBasicMaterial({ side: BackSide }))];
  const camera = new PerspectiveCamera(40, 1, 0.05, 50);
  camera.position.set(0.5, 0.5, eyeZ);
  camera.up.set(0, 1, 0);
  camera.lookAt(0.5, 0.5, 0);
  camera.updateMatrixWorld();
  return { camera, sheetMeshes: meshes, current: { model, positions: model.positions, faceNormals: model.faceNormals }, viewVersion: 0, sheetVersion: 0, viewSize: () => ({ width: 400, height: 400 }) };
}

const cpKey = (p: readonly [number, number]) => p.map((x) => x.toFixed(3)).join(',');

describe('the paper probe', () => {
  const { model, folded } = diagonalFold();

  it('the fold lies flat (the model this test relies on)', () => {
    expect(model.faceCount).toBe(2);
    for (let v = 0; v < model.vertexCount; v++) expect(Math.abs(model.positions[v * 3 + 2]!)).toBeLessThan(1e-6);
  });

  it('picks the folded layer from above and the other from below, with its crease-pattern point', () => {
    const above = new PaperProbe(sourceFor(model, 3));
    const hit = above.pick(above.project([0.25, 0.7, 0]))!;
    expect(hit.face).toBe(folded);
    // Turned over about the diagonal: world (x, y) is crease-pattern (y, x) on the folded layer.
    expect(hit.creasePattern[0]).toBeCloseTo(0.7, 4);
    expect(hit.creasePattern[1]).toBeCloseTo(0.25, 4);

    const below = new PaperProbe(sourceFor(model, -3));
    const under = below.pick(below.project([0.25, 0.7, 0]))!;
    expect(under.face).not.toBe(folded);
    expect(under.creasePattern[0]).toBeCloseTo(0.25, 4);
    expect(under.creasePattern[1]).toBeCloseTo(0.7, 4);
    expect(below.pick(below.project([0.8, 0.2, 0]))).toBeNull(); // nothing is left there
  });

  it('offers only the topmost vertices and edges for snapping', () => {
    const above = new PaperProbe(sourceFor(model, 3)).visibleGeometry();
    // The corner (0,1) lies under the folded corner (1,0).
    expect(above.vertices.map((v) => cpKey(v.creasePattern)).sort()).toEqual(['0.000,0.000', '1.000,0.000', '1.000,1.000']);
    // The folded triangle's two sides and the diagonal; the sides beneath are hidden.
    const edgeKeys = above.edges.map((e) => [cpKey(e.a.creasePattern), cpKey(e.b.creasePattern)].sort().join(' '));
    expect(edgeKeys.sort()).toEqual(['0.000,0.000 1.000,0.000', '0.000,0.000 1.000,1.000', '1.000,0.000 1.000,1.000']);
    // Edge ends carry their depth along the view axis (the eye is 3 above the sheet).
    for (const edge of above.edges) expect(edge.a.w).toBeCloseTo(3, 2);

    const below = new PaperProbe(sourceFor(model, -3)).visibleGeometry();
    expect(below.vertices.map((v) => cpKey(v.creasePattern)).sort()).toEqual(['0.000,0.000', '0.000,1.000', '1.000,1.000']);
  });

  it('sees the sheet where it is after it moved (the BVH is refitted)', () => {
    const source = sourceFor(model, 3);
    const probe = new PaperProbe(source);
    const screen = probe.project([0.1, 0.8, 0]);
    expect(probe.pick(screen)).not.toBeNull();
    // Move the drawn sheet 0.5 to the right, in place, as the scene does with new positions.
    const position = source.sheetMeshes[0]!.geometry.getAttribute('position');
    for (let i = 0; i < position.count; i++) position.setX(i, position.getX(i) + 0.5);
    source.sheetVersion++;
    expect(probe.pick(screen)).toBeNull();
    expect(probe.pick(probe.project([0.6, 0.8, 0]))?.face).toBe(folded);
  });
});
