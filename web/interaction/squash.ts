// Squash (paper §3.4) as the page makes it: flat along the view, towards the
// plane through the model's centre (the middle of its bounding box, so that
// the squashed model stays where it was on screen); the springs relax after.

import { bounds } from '../render/paper-geometry';
import type { PaperOperation, Vec3 } from '../solver/protocol';
import { squashOperation } from '../tools/operations';

/** The centre of the positions' axis-aligned bounding box: what squash flattens towards and turning over turns about. */
export function modelCentre(positions: Float32Array): Vec3 {
  const [minX, minY, minZ, maxX, maxY, maxZ] = bounds(positions);
  return [(minX + maxX) / 2, (minY + maxY) / 2, (minZ + maxZ) / 2];
}

/** The squash that flattens the model seen along `viewDirection`. */
export function squashAlongView(positions: Float32Array, viewDirection: Vec3): PaperOperation {
  return squashOperation(viewDirection, modelCentre(positions), 1);
}
