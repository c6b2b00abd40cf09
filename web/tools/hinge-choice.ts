// Which line a fold turns about, chosen by where the hand drags the paper.
//
// A person folding paper does not pick a crease; they take the paper near a
// corner or an edge and move it towards where it must go. With several lines
// of creases on the sheet (the four base creases: two diagonals, two
// midlines), the press alone cannot say which is meant: the same corner folds
// along a diagonal onto the opposite corner, or along a midline onto the
// neighbouring one. The drag does: folded flat about a line, the pressed
// point lands on its mirror image across the line, so the line meant is the
// one whose mirror image lies in the direction of the drag, on screen.

import type { Hinge } from '../solver/paper';
import type { ScreenPoint } from './snapping';
import { add, dot, normalize, scale, sub, type Vec3 } from './vec3';

/** Where `point` lands when turned half a turn about the line through `a` and `b`. */
export function mirrorAcross(point: Vec3, a: Vec3, b: Vec3): Vec3 | null {
  const direction = normalize(sub(b, a));
  if (!direction) return null;
  const foot = add(a, scale(direction, dot(sub(point, a), direction)));
  return sub(scale(foot, 2), point);
}

/** Cosines closer than this count as a tie, broken in favour of the nearer landing. */
const TIE = 0.02;

/**
 * A landing nearer the pressed point than this on screen (CSS px) is no way
 * to go: the line runs (all but) through the press, and its mirror image
 * points wherever a pixel's noise puts it. Were it kept, the tie-break
 * (nearest landing) would choose it over the line the drag means.
 */
const MIN_REACH_PX = 3;

/**
 * Of things a drag could make, each landing the pressed point somewhere
 * (`landingOf`, world space; null: nowhere), the one whose landing lies the
 * way the drag goes on screen (the largest cosine between the drag and the
 * point's way to its landing); among near ties, the nearest landing. A
 * landing within a few pixels of the press counts as none. Null when none
 * lands anywhere, or the drag has no direction yet.
 */
export function chooseByLanding<T>(
  items: readonly T[],
  landingOf: (item: T) => Vec3 | null,
  pressed: Vec3,
  drag: { from: ScreenPoint; to: ScreenPoint },
  project: (world: Vec3) => ScreenPoint,
): T | null {
  const dx = drag.to.x - drag.from.x;
  const dy = drag.to.y - drag.from.y;
  const dragLength = Math.hypot(dx, dy);
  if (dragLength === 0) return null;
  const at = project(pressed);
  let best: { item: T; cosine: number; reach: number } | null = null;
  for (const item of items) {
    const world = landingOf(item);
    if (!world) continue;
    const landing = project(world);
    const [mx, my] = [landing.x - at.x, landing.y - at.y];
    const reach = Math.hypot(mx, my);
    if (reach < MIN_REACH_PX) continue;
    const cosine = (mx * dx + my * dy) / (reach * dragLength);
    const better = !best || cosine > best.cosine + TIE || (cosine > best.cosine - TIE && reach < best.reach);
    if (better) best = { item, cosine, reach };
  }
  return best?.item ?? null;
}

/**
 * The hinge whose flat fold sends the pressed point the way the drag goes on
 * screen: folded flat about a line, the point lands on its mirror image.
 */
export function chooseHinge(
  hinges: readonly Hinge[],
  pressed: Vec3,
  drag: { from: ScreenPoint; to: ScreenPoint },
  project: (world: Vec3) => ScreenPoint,
): Hinge | null {
  return chooseByLanding(hinges, (hinge) => mirrorAcross(pressed, hinge.ends[0], hinge.ends[1]), pressed, drag, project);
}
