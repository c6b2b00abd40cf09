// Pure geometry over the solver's flat buffers: what the sheet's mesh and
// crease lines are drawn from, and where a crease-pattern point is now.
// No three.js here, so all of it runs headless in unit tests.

import { faceLoops } from '../solver/model-buffers';
import type { ModelBuffers, PaperPose } from '../solver/protocol';

export { faceLoops };

/**
 * Gap between stacked layers, in sheet units (the sheet is 1 wide). Faces that
 * lie in one plane are drawn this far apart, in layer order, so the depth
 * buffer always sees the top one first. Large enough for a 24-bit depth buffer
 * at the camera's near plane; small enough to look like paper thickness.
 */
export const layerGap = 4e-4;

/**
 * Per face: the displacement that puts it at its layer. The solver's layer is
 * an offset in layer units along the face's own front normal (a face turned
 * over moves the other way), so every face of a stack lands in its order.
 */
export function layerOffsets(
  model: Pick<ModelBuffers, 'faceLayers' | 'faceCount'>,
  normals: Float32Array,
  gap = layerGap,
): Float32Array {
  const offsets = new Float32Array(model.faceCount * 3);
  for (let f = 0; f < model.faceCount; f++) {
    const distance = (model.faceLayers[f] ?? 0) * gap;
    for (let axis = 0; axis < 3; axis++) offsets[f * 3 + axis] = normals[f * 3 + axis]! * distance;
  }
  return offsets;
}

/**
 * The sheet as separate triangles (three corners each, no sharing): each face
 * carries its own layer offset and flat normal, which shared vertices could not.
 * Writes into `out` when it has the right size, so per-frame updates do not allocate.
 */
export function sheetTriangles(
  model: Pick<ModelBuffers, 'triangles' | 'faceCount' | 'faceLayers'>,
  { positions, faceNormals: normals }: PaperPose,
  out?: { position: Float32Array; normal: Float32Array },
): { position: Float32Array; normal: Float32Array } {
  const t = model.triangles;
  const corners = (t.length / 4) * 3;
  const position = out && out.position.length === corners * 3 ? out.position : new Float32Array(corners * 3);
  const normal = out && out.normal.length === corners * 3 ? out.normal : new Float32Array(corners * 3);
  const offsets = layerOffsets(model, normals);
  let o = 0;
  for (let i = 0; i < t.length; i += 4) {
    const face = t[i + 3]!;
    for (let k = 0; k < 3; k++) {
      const v = t[i + k]! * 3;
      for (let axis = 0; axis < 3; axis++) {
        position[o + axis] = positions[v + axis]! + offsets[face * 3 + axis]!;
        normal[o + axis] = normals[face * 3 + axis]!;
      }
      o += 3;
    }
  }
  return { position, normal };
}

/**
 * Per edge: the faces on either side, the lower handle first, −1 where there
 * is none: the solver's `edgeFaces`, whose `NO_FACE` (2³² − 1) reads −1 as a
 * signed index.
 */
export function edgeFaces(model: Pick<ModelBuffers, 'edgeFaces'>): Int32Array {
  const faces = new Int32Array(model.edgeFaces.buffer, model.edgeFaces.byteOffset, model.edgeFaces.length);
  const result = new Int32Array(faces.length);
  for (let e = 0; e < faces.length; e += 2) {
    const [f, g] = [faces[e]!, faces[e + 1]!];
    [result[e], result[e + 1]] = g < 0 || f < g ? [f, g] : [g, f];
  }
  return result;
}

/**
 * Crease and boundary segments: two points per edge, placed midway between
 * the layers of the faces on either side (the shader lifts them a little
 * towards the camera, less than one layer gap, so the face above a crease
 * still hides it, like ink on paper), with each segment's own length for its
 * dash pattern.
 */
export function creaseSegments(
  model: Pick<ModelBuffers, 'edges' | 'faceCount'>,
  facesOfEdge: Int32Array,
  positions: Float32Array,
  offsets: Float32Array,
  out?: { position: Float32Array; lineDistance: Float32Array },
): { position: Float32Array; lineDistance: Float32Array } {
  const edgeCount = model.edges.length / 3;
  const position = out && out.position.length === edgeCount * 6 ? out.position : new Float32Array(edgeCount * 6);
  const lineDistance = out && out.lineDistance.length === edgeCount * 2 ? out.lineDistance : new Float32Array(edgeCount * 2);
  for (let e = 0; e < edgeCount; e++) {
    const f0 = facesOfEdge[e * 2]!;
    const f1 = facesOfEdge[e * 2 + 1]!;
    const sides = [f0, f1].filter((f) => f >= 0);
    for (let end = 0; end < 2; end++) {
      const v = model.edges[e * 3 + end]! * 3;
      for (let axis = 0; axis < 3; axis++) {
        let offset = 0;
        for (const f of sides) offset += offsets[f * 3 + axis]! / sides.length;
        position[e * 6 + end * 3 + axis] = positions[v + axis]! + offset;
      }
    }
    lineDistance[e * 2] = 0;
    lineDistance[e * 2 + 1] = Math.hypot(
      position[e * 6 + 3]! - position[e * 6]!,
      position[e * 6 + 4]! - position[e * 6 + 1]!,
      position[e * 6 + 5]! - position[e * 6 + 2]!,
    );
  }
  return { position, lineDistance };
}

/** Barycentric coordinates of p in the 2D triangle abc, or null when it is degenerate. */
function barycentric2d(
  px: number, py: number,
  ax: number, ay: number, bx: number, by: number, cx: number, cy: number,
): [number, number, number] | null {
  const det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy);
  if (Math.abs(det) < 1e-12) return null;
  const u = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det;
  const v = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det;
  return [u, v, 1 - u - v];
}

export interface PointOnSheet {
  face: number;
  /** World position, with the face's layer offset: what is seen on screen. */
  point: [number, number, number];
}

/**
 * Where the crease-pattern point [x, y] is now. A point on a crease belongs
 * to several faces, which may lie stacked: it is reported on the one seen
 * first, the one with the greatest `nearness` (by default the highest z, for
 * a view from above; pass the negated distance to the camera). Faces are
 * rigid, so the point keeps its barycentric coordinates in its triangle.
 * Null when the point is off the sheet.
 */
export function locateOnSheet(
  model: Pick<ModelBuffers, 'triangles' | 'creasePatternPositions' | 'faceLayers' | 'faceCount'>,
  { positions, faceNormals }: PaperPose,
  [x, y]: readonly [number, number],
  nearness: (point: readonly [number, number, number]) => number = (p) => p[2],
): PointOnSheet | null {
  const tolerance = 1e-7;
  const cp = model.creasePatternPositions;
  const t = model.triangles;
  const offsets = layerOffsets(model, faceNormals);
  let best: (PointOnSheet & { nearness: number }) | null = null;
  for (let i = 0; i < t.length; i += 4) {
    const face = t[i + 3]!;
    const [a, b, c] = [t[i]!, t[i + 1]!, t[i + 2]!];
    const w = barycentric2d(x, y, cp[a * 2]!, cp[a * 2 + 1]!, cp[b * 2]!, cp[b * 2 + 1]!, cp[c * 2]!, cp[c * 2 + 1]!);
    if (!w || w[0] < -tolerance || w[1] < -tolerance || w[2] < -tolerance) continue;
    const point: [number, number, number] = [0, 0, 0];
    for (let axis = 0; axis < 3; axis++) {
      point[axis] =
        w[0] * positions[a * 3 + axis]! +
        w[1] * positions[b * 3 + axis]! +
        w[2] * positions[c * 3 + axis]! +
        offsets[face * 3 + axis]!;
    }
    const near = nearness(point);
    if (!best || near > best.nearness) best = { face, point, nearness: near };
  }
  return best ? { face: best.face, point: best.point } : null;
}

/** Axis-aligned bounds of the positions: [minX, minY, minZ, maxX, maxY, maxZ]. */
export function bounds(positions: Float32Array): [number, number, number, number, number, number] {
  const b: [number, number, number, number, number, number] = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let axis = 0; axis < 3; axis++) {
      b[axis] = Math.min(b[axis]!, positions[i + axis]!);
      b[axis + 3] = Math.max(b[axis + 3]!, positions[i + axis]!);
    }
  }
  return b;
}
