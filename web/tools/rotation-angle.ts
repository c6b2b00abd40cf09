// The rotation disc (paper §3.2): the cursor mapped onto the plane through the
// pressed point perpendicular to the axis, and the angle, seen from the axis,
// between the press and the cursor.
//
// The angle is signed right-handed about the axis direction, which is what the
// solver's setRotation takes (its axis runs from the crease's first vertex to
// its second). The paper measures the angle between the two points and takes
// its sign from the dot product of the view (Z) axis and the rotation axis; the
// two agree: for press and cursor directions u, w on the disc, u × w is
// parallel to the axis a, so the angle seen on screen (counter-clockwise
// positive, looking along −Z) has the sign of (u × w)·Z = sign(angle)·(a·Z).
// The tests check this equivalence.

import type { ScreenPoint } from './snapping';
import { add, cross, dot, length, normalize, scale, sub, type Vec3 } from './vec3';

export interface Axis {
  point: Vec3;
  /** Unit length. */
  direction: Vec3;
}

export interface Ray {
  origin: Vec3;
  direction: Vec3;
}

export interface Disc {
  /** The foot of the pressed point on the axis. */
  centre: Vec3;
  /** The disc's normal: the axis direction. */
  normal: Vec3;
  radius: number;
  /** Unit vector from the centre towards the pressed point: angle 0. */
  start: Vec3;
}

export interface DiscHit {
  /** Radians in (−π, π], right-handed about the axis direction, from the press to the cursor. */
  angle: number;
  /** Where the cursor's ray meets the disc's plane. */
  point: Vec3;
}

/** The axis from `a` to `b` (a crease's first and second vertex); null when they coincide. */
export function axisThrough(a: Vec3, b: Vec3): Axis | null {
  const direction = normalize(sub(b, a));
  return direction ? { point: a, direction } : null;
}

/** The disc through `pressed` perpendicular to the axis; null when the press is on the axis itself. */
export function discFor(axis: Axis, pressed: Vec3): Disc | null {
  const offset = sub(pressed, axis.point);
  const centre = add(axis.point, scale(axis.direction, dot(offset, axis.direction)));
  const radial = sub(pressed, centre);
  const radius = length(radial);
  if (radius < 1e-9) return null;
  return { centre, normal: axis.direction, radius, start: scale(radial, 1 / radius) };
}

/**
 * Where the ray meets the disc's plane; null when it runs parallel to it, or
 * meets it only behind its origin.
 */
export function intersectDiscPlane(disc: Disc, ray: Ray): Vec3 | null {
  const denominator = dot(ray.direction, disc.normal);
  if (Math.abs(denominator) < 1e-9 * Math.max(1e-300, length(ray.direction))) return null;
  const t = dot(sub(disc.centre, ray.origin), disc.normal) / denominator;
  if (t < 0) return null;
  return add(ray.origin, scale(ray.direction, t));
}

/** The angle of the cursor's ray on the disc; null when the ray misses the plane or meets it on the axis. */
export function angleOnDisc(disc: Disc, ray: Ray): DiscHit | null {
  const point = intersectDiscPlane(disc, ray);
  if (!point) return null;
  const radial = sub(point, disc.centre);
  // Remove any drift along the normal (rounding) before measuring.
  const inPlane = sub(radial, scale(disc.normal, dot(radial, disc.normal)));
  if (length(inPlane) < 1e-9 * disc.radius) return null;
  const angle = Math.atan2(dot(disc.normal, cross(disc.start, inPlane)), dot(disc.start, inPlane));
  return { angle: angle === -Math.PI ? Math.PI : angle, point };
}

/** The disc through `pressed` and the cursor's angle on it, in one call. */
export function rotationAngle(axis: Axis, pressed: Vec3, ray: Ray): (DiscHit & { disc: Disc }) | null {
  const disc = discFor(axis, pressed);
  if (!disc) return null;
  const hit = angleOnDisc(disc, ray);
  return hit ? { ...hit, disc } : null;
}

/** Where the pressed point is once the face has turned by `angle` about the axis. */
export function pointOnDisc(disc: Disc, angle: number): Vec3 {
  const across = cross(disc.normal, disc.start);
  return add(disc.centre, add(scale(disc.start, disc.radius * Math.cos(angle)), scale(across, disc.radius * Math.sin(angle))));
}

/**
 * Below this, the pressed point's first motion runs across the line of
 * sight (|tangent · toward the eye| < it): the disc is seen nearly face-on
 * and the cursor's angle on it is well defined, both ways.
 */
export const faceOnLimit = 0.25;

/**
 * The sign of the angles that first carry the pressed point towards the eye
 * (+1 or −1), or 0 when the disc is seen nearly face-on. `towardEye` is the
 * unit direction from the pressed point to the eye (minus the view ray).
 *
 * The point moves along t = axis × start at angle 0, so turning by a small
 * positive angle brings it nearer the eye when t · towardEye > 0.
 */
export function towardViewerSign(disc: Disc, towardEye: Vec3): -1 | 0 | 1 {
  const t = dot(cross(disc.normal, disc.start), towardEye);
  if (Math.abs(t) < faceOnLimit) return 0;
  return t > 0 ? 1 : -1;
}

export interface FollowHit {
  /** Radians, within the range searched. */
  angle: number;
  /** The pressed point turned by `angle`. */
  point: Vec3;
  /** CSS pixels from the pointer to where that point is on screen. */
  distance: number;
}

/**
 * The angle in [lo, hi] that puts the pressed point nearest the pointer on
 * screen: the pressed point follows the pointer, as a corner does a finger.
 * Seen from above, the circle the point travels is edge-on and the cursor's
 * angle on the disc is badly conditioned; where the point lands on screen is
 * not. The search samples the range by the degree, then narrows the best
 * sample's neighbourhood by golden sections (the distance is smooth and has
 * one minimum there). `previous` (the angle before) settles near ties.
 */
export function followPointer(
  disc: Disc,
  project: (world: Vec3) => ScreenPoint,
  pointer: ScreenPoint,
  lo: number,
  hi: number,
  previous = 0,
): FollowHit {
  /** Samples this much farther (CSS pixels) than the nearest count as as near. */
  const tiePx = 1;
  const distance = (angle: number) => {
    const s = project(pointOnDisc(disc, angle));
    return Math.hypot(s.x - pointer.x, s.y - pointer.y);
  };
  const samples = Math.max(2, Math.ceil((hi - lo) / (Math.PI / 180)));
  const step = (hi - lo) / samples;
  const distances = Array.from({ length: samples + 1 }, (_, k) => distance(lo + k * step));
  const golden = (Math.sqrt(5) - 1) / 2;
  /** The minimum of the distance between two samples around sample k, by golden sections. */
  const refine = (k: number): number => {
    let a = lo + Math.max(0, k - 1) * step;
    let b = lo + Math.min(samples, k + 1) * step;
    let c = b - golden * (b - a);
    let d = a + golden * (b - a);
    let [fc, fd] = [distance(c), distance(d)];
    for (let i = 0; i < 60 && b - a > 1e-13; i++) {
      if (fc <= fd) {
        [b, d, fd] = [d, c, fc];
        c = b - golden * (b - a);
        fc = distance(c);
      } else {
        [a, c, fc] = [c, d, fd];
        d = a + golden * (b - a);
        fd = distance(d);
      }
    }
    let angle = (a + b) / 2;
    // An end of the range (dragging past a flat fold) is its own best.
    for (const end of [lo, hi]) if (Math.abs(end - angle) <= step && distance(end) <= distance(angle)) angle = end;
    return angle;
  };
  // Every local minimum, refined. Seen from the side, the half-turn can come
  // back over itself on screen: among the minima about as near as the
  // nearest, the one nearest the angle before, so that the fold goes on the
  // way it was going.
  const minima: { angle: number; distance: number }[] = [];
  for (let k = 0; k <= samples; k++) {
    // A minimum, or the first sample of a level run that is one.
    if ((k > 0 && distances[k - 1]! <= distances[k]!) || (k < samples && distances[k + 1]! < distances[k]!)) continue;
    const angle = refine(k);
    minima.push({ angle, distance: distance(angle) });
  }
  const nearest = Math.min(...minima.map((m) => m.distance));
  const angle = minima
    .filter((m) => m.distance <= nearest + tiePx)
    .reduce((best, m) => (Math.abs(m.angle - previous) < Math.abs(best.angle - previous) ? m : best)).angle;
  return { angle, point: pointOnDisc(disc, angle), distance: distance(angle) };
}

/**
 * A raw angle in (−π, π] made continuous with the previous one (the turn
 * nearest to it), then held within ±limit: dragging past a flat fold stays at
 * the flat fold rather than jumping a whole turn the other way.
 */
export function continueAngle(previous: number, raw: number, limit = Math.PI): number {
  const turn = 2 * Math.PI;
  const unwrapped = raw + turn * Math.round((previous - raw) / turn);
  return Math.min(limit, Math.max(-limit, unwrapped));
}

/** The angles the rotation snaps to, degrees. */
export const snapAnglesDegrees: readonly number[] = [0, 90, -90, 180, -180];

export const defaultAngleSnapDegrees = 4;

export interface AngleSnap {
  angle: number;
  /** Degrees of the angle snapped to, or null. */
  snappedTo: number | null;
}

export function snapAngle(angle: number, options: { enabled?: boolean; toleranceDegrees?: number } = {}): AngleSnap {
  if (options.enabled === false) return { angle, snappedTo: null };
  const tolerance = ((options.toleranceDegrees ?? defaultAngleSnapDegrees) * Math.PI) / 180;
  for (const degrees of snapAnglesDegrees) {
    const target = (degrees * Math.PI) / 180;
    if (Math.abs(angle - target) <= tolerance) return { angle: target, snappedTo: degrees };
  }
  return { angle, snappedTo: null };
}

/** "90°", "−45°": the angle as the disc's label shows it, to the degree. */
export function formatAngle(angle: number): string {
  const degrees = Math.round((angle * 180) / Math.PI);
  return degrees < 0 ? `\u2212${-degrees}°` : `${degrees}°`;
}
