// Which way each crease is folded now, read from the positions alone, so
// that the crease-pattern view can follow a fold while it is being made (the
// solver's own assignment arrives with the next model, after the gesture).

import type { ModelBuffers, PaperPose } from '../solver/protocol';
import { EdgeKind } from '../solver/protocol';
import { faceLoops } from './paper-geometry';

/** Below this dihedral angle a crease counts as unfolded (the solver uses the same, 0.5°). */
const flatAngleRadians = (0.5 * Math.PI) / 180;
/** How far (share of the distance) a face must lie off the other's plane for the fold's side to be clear. */
const sideTolerance = 1e-3;

/**
 * Per edge: its kind as the positions show it, or −1 where they cannot tell
 * (a fold close to 180°, whose two faces lie on each other). A crease is a
 * valley when the faces turn towards their front sides, i.e. when one face
 * lies on the front side of the other's plane.
 */
export function creaseKindsFromPositions(
  model: Pick<ModelBuffers, 'edges' | 'faceVertices' | 'triangles' | 'faceCount'>,
  facesOfEdge: Int32Array,
  { positions, faceNormals: normals }: PaperPose,
): Int8Array {
  const edgeCount = model.edges.length / 3;
  const kinds = new Int8Array(edgeCount);
  const loops = faceLoops(model.faceVertices);
  const centroid = (face: number, axis: number) => {
    const loop = loops[face]!;
    let sum = 0;
    for (const v of loop) sum += positions[v * 3 + axis]!;
    return sum / loop.length;
  };
  const cosFlat = Math.cos(flatAngleRadians);
  for (let e = 0; e < edgeCount; e++) {
    const [f0, f1] = [facesOfEdge[e * 2]!, facesOfEdge[e * 2 + 1]!];
    if (f0 < 0 || f1 < 0) {
      kinds[e] = EdgeKind.boundary;
      continue;
    }
    let cos = 0;
    for (let k = 0; k < 3; k++) cos += normals[f0 * 3 + k]! * normals[f1 * 3 + k]!;
    if (cos > cosFlat) {
      kinds[e] = EdgeKind.flat;
      continue;
    }
    const a = model.edges[e * 3]! * 3;
    let side = 0;
    let distance = 0;
    for (let k = 0; k < 3; k++) {
      const d = centroid(f1, k) - positions[a + k]!;
      side += normals[f0 * 3 + k]! * d;
      distance += d * d;
    }
    const share = side / Math.sqrt(distance || 1);
    kinds[e] = Math.abs(share) < sideTolerance ? -1 : share > 0 ? EdgeKind.valley : EdgeKind.mountain;
  }
  return kinds;
}
