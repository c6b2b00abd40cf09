// The one model view: everything the page draws, read from a `Paper` in one
// place (the worker uses it, and so do the tests that load the real WASM in
// Node), and the one reader of its face loops.

import type { Paper } from './paper';

/**
 * Where the paper is: the vertex positions and, for exactly those positions,
 * each face's front normal, both from the solver (the page computes no
 * normals of its own). Sent with every `positions` event, and part of a model.
 */
export interface PaperPose {
  /** xyz per vertex handle (stride 3), world units, the unfolded sheet is [0,1]² at z = 0. */
  positions: Float32Array;
  /** Per face, its unit front normal at `positions` (stride 3; zero for a degenerate face). */
  faceNormals: Float32Array;
}

/** Everything needed to draw the paper; sent after every change of topology. */
export interface ModelBuffers extends PaperPose {
  /** xy per vertex handle on the unfolded sheet (stride 2). */
  creasePatternPositions: Float32Array;
  /** a, b, c, face per triangle (stride 4); a fan of each convex face, CCW seen from the front. */
  triangles: Uint32Array;
  /** a, b, kind per edge (stride 3); kind is an `EdgeKind` (./protocol). */
  edges: Uint32Array;
  /** Per edge: the sense its crease was made with (1 valley, −1 mountain, from the paper's front; 0 none). */
  edgeSenses: Int8Array;
  /** The two faces of each edge (stride 2); the solver's `NO_FACE` in the second slot of a boundary edge. */
  edgeFaces: Uint32Array;
  /** Per edge, degrees: + valley, − mountain, 0 for boundary and flat creases. */
  foldAngles: Float32Array;
  /** [n, v0 … v(n−1), n, …]: each face's vertex loop, CCW in the crease pattern; read it with `faceLoops`. */
  faceVertices: Uint32Array;
  /** Per face: stacking offset in layer units along the face's own front normal (higher: further out front). */
  faceLayers: Int32Array;
  faceCount: number;
  vertexCount: number;
  edgeCount: number;
  creaseCount: number;
}

/**
 * A model as a FOLD file writes it: with its `faceOrders`, which only an
 * export reads. They are not part of what is posted on every change (all
 * stacked pairs: as many as the layers' overlaps, quadratic in a stack's
 * depth).
 */
export interface FoldModel extends ModelBuffers {
  /** FOLD faceOrders [f, g, s] for every pair of stacked faces (stride 3). */
  faceOrders: Int32Array;
}

/** What an export writes of a paper: its model and its face orders. */
export function readFoldModel(paper: Paper): FoldModel {
  return { ...readModelBuffers(paper), faceOrders: paper.faceOrders() };
}

export function readModelBuffers(paper: Paper): ModelBuffers {
  return {
    positions: paper.positions(),
    creasePatternPositions: paper.creasePatternPositions(),
    triangles: paper.triangles(),
    edges: paper.edges(),
    edgeSenses: paper.edgeSenses(),
    edgeFaces: paper.edgeFaces(),
    foldAngles: paper.foldAngles(),
    faceVertices: paper.faceVertices(),
    faceNormals: paper.faceNormals(),
    faceLayers: paper.faceLayers(),
    faceCount: paper.faceCount(),
    vertexCount: paper.vertexCount(),
    edgeCount: paper.edgeCount(),
    creaseCount: paper.creaseCount(),
  };
}

/** Each face's vertex loop from the [n, v0 … v(n−1), n, …] list, indexed by face handle (views, not copies). */
export function faceLoops(faceVertices: Uint32Array): Uint32Array[] {
  const loops: Uint32Array[] = [];
  for (let at = 0; at < faceVertices.length; ) {
    const n = faceVertices[at]!;
    loops.push(faceVertices.subarray(at + 1, at + 1 + n));
    at += n + 1;
  }
  return loops;
}

/** The buffers of a model, to transfer rather than copy. */
export function modelBuffersOf(m: ModelBuffers | FoldModel): ArrayBufferLike[] {
  return [
    ...('faceOrders' in m ? [m.faceOrders.buffer] : []),
    m.positions.buffer,
    m.creasePatternPositions.buffer,
    m.triangles.buffer,
    m.edges.buffer,
    m.edgeSenses.buffer,
    m.edgeFaces.buffer,
    m.foldAngles.buffer,
    m.faceVertices.buffer,
    m.faceNormals.buffer,
    m.faceLayers.buffer,
  ];
}
