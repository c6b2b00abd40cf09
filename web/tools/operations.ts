// Building paper operations (the logged, replayable data) from what the camera
// sees. Kept apart from the tools so that replay and tests can build the same
// operations without a gesture.

import type { CreaseSense } from '../solver/paper';
import type { PaperOperation } from '../solver/protocol';
import type { Ray } from './rotation-angle';
import type { Vec3 } from './vec3';

/**
 * The split for a fold line whose ends are seen along rays `a` and `b`
 * (paper §3.3: the wedge between the two rays from the eye). Under
 * perspective both rays start at the eye; under an orthographic camera they
 * are parallel and start on the near plane.
 */
export function splitOperation(a: Ray, b: Ray, isPerspective: boolean, sense?: CreaseSense): PaperOperation {
  const senseOf = sense ? { sense } : {};
  if (isPerspective) return { kind: 'splitPerspective', eye: a.origin, rayA: a.direction, rayB: b.direction, ...senseOf };
  return { kind: 'splitOrthographic', pointA: a.origin, pointB: b.origin, viewDirection: a.direction, ...senseOf };
}

/** Squash (paper §3.4): compress along the view direction towards the plane through `point`; factor 1 flattens. */
export function squashOperation(viewDirection: Vec3, point: Vec3, factor = 1): PaperOperation {
  return { kind: 'squash', direction: viewDirection, point, factor };
}
