import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angleOnDisc,
  axisThrough,
  continueAngle,
  discFor,
  followPointer,
  formatAngle,
  pointOnDisc,
  rotationAngle,
  snapAngle,
  towardViewerSign,
  type Axis,
  type Ray,
} from '../../../web/tools/rotation-angle';
import { cross, dot, normalize, rotateAbout, scale, sub, type Vec3 } from '../../../web/tools/vec3';

const xAxis: Axis = { point: [0, 0, 0], direction: [1, 0, 0] };
const deg = (d: number) => (d * Math.PI) / 180;

/** An orthographic ray looking down `direction` that passes through `target`. */
function rayThrough(target: Vec3, direction: Vec3): Ray {
  return { origin: sub(target, scale(direction, 10)), direction };
}

const unitVector = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .map((v) => normalize(v))
  .filter((v): v is Vec3 => v !== null);

describe('the disc', () => {
  it('is centred on the foot of the press on the axis, with the press at angle 0', () => {
    const disc = discFor({ point: [0, 0, 0], direction: [1, 0, 0] }, [3, 0, 2])!;
    expect(disc.centre).toEqual([3, 0, 0]);
    expect(disc.radius).toBe(2);
    expect(disc.start).toEqual([0, 0, 1]);
    expect(disc.normal).toEqual([1, 0, 0]);
  });

  it('does not exist for a press on the axis, nor for an axis of zero length', () => {
    expect(discFor(xAxis, [5, 0, 0])).toBeNull();
    expect(axisThrough([1, 2, 3], [1, 2, 3])).toBeNull();
    expect(axisThrough([1, 0, 0], [1, 0, 4])).toEqual({ point: [1, 0, 0], direction: [0, 0, 1] });
  });
});

describe('the rotation angle', () => {
  it('axis +x, press (0,1,0), cursor at (0,0,1): +90°', () => {
    const r = rotationAngle(xAxis, [0, 1, 0], rayThrough([0, 0, 1], normalize([1, 1, -1])!))!;
    expect(r.angle).toBeCloseTo(Math.PI / 2, 12);
    expect(r.point[0]).toBeCloseTo(0, 12);
    expect(r.point[1]).toBeCloseTo(0, 12);
    expect(r.point[2]).toBeCloseTo(1, 12);
  });

  it('is right-handed about the axis: the other way round is −90°, and reversing the axis flips the sign', () => {
    const view = normalize([1, 1, -1])!;
    expect(rotationAngle(xAxis, [0, 1, 0], rayThrough([0, 0, -1], view))!.angle).toBeCloseTo(-Math.PI / 2, 12);
    const reversed: Axis = { point: [0, 0, 0], direction: [-1, 0, 0] };
    expect(rotationAngle(reversed, [0, 1, 0], rayThrough([0, 0, 1], view))!.angle).toBeCloseTo(-Math.PI / 2, 12);
  });

  it('measures from the foot point on the axis, wherever the press is along it', () => {
    // Axis along +z through (1, 1, 0); press at (2, 1, 5); the cursor at (1, 0, 5) is a quarter turn on.
    const axis: Axis = { point: [1, 1, 0], direction: [0, 0, 1] };
    const r = rotationAngle(axis, [2, 1, 5], rayThrough([1, 0, 5], normalize([0.3, 0.2, -1])!))!;
    expect(r.angle).toBeCloseTo(-Math.PI / 2, 12);
    expect(r.disc.centre).toEqual([1, 1, 5]);
    // Half way round: 180°, reported as +π (the range is (−π, π]).
    expect(rotationAngle(axis, [2, 1, 5], rayThrough([0, 1, 5], [0, 0, -1]))!.angle).toBe(Math.PI);
  });

  it('agrees with the angle seen on screen, signed by the view axis · rotation axis (the paper)', () => {
    // Orthographic camera looking down `view`; screen basis (right, up); Z = −view points at the viewer.
    fc.assert(
      fc.property(unitVector, unitVector, fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: 0.1, max: 3, noNaN: true }), (axisDirection, view, turn, radius) => {
        const viewDotAxis = dot(view, axisDirection);
        fc.pre(Math.abs(viewDotAxis) > 0.2 && Math.abs(Math.sin(turn)) > 0.05);
        const axis: Axis = { point: [0.5, -0.2, 0.1], direction: axisDirection };
        const radial = normalize(cross(axisDirection, Math.abs(axisDirection[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]))!;
        const pressed: Vec3 = [0.5 + radius * radial[0], -0.2 + radius * radial[1], 0.1 + radius * radial[2]];
        const target = [0, 1, 2].map((i) => axis.point[i]! + rotateAbout(scale(radial, radius), axisDirection, turn)[i]!) as unknown as Vec3;
        const r = rotationAngle(axis, pressed, rayThrough(target, view))!;
        expect(r.angle).toBeCloseTo(turn, 8);
        // The paper's reading: the unsigned angle between the two directions, its sign from the screen and (view Z · axis).
        const right = normalize(cross(view, Math.abs(view[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0]))!;
        const up = cross(right, view);
        const screen = (p: Vec3): [number, number] => [dot(sub(p, r.disc.centre), right), dot(sub(p, r.disc.centre), up)];
        const [ux, uy] = screen(pressed);
        const [wx, wy] = screen(target);
        const counterClockwiseOnScreen = Math.sign(ux * wy - uy * wx);
        const zDotAxis = dot(scale(view, -1), axisDirection);
        expect(Math.sign(r.angle)).toBe(counterClockwiseOnScreen * Math.sign(zDotAxis));
      }),
    );
  });

  it('is always within (−π, π]', () => {
    fc.assert(
      fc.property(unitVector, unitVector, fc.double({ min: -1e3, max: 1e3, noNaN: true }), (axisDirection, view, turn) => {
        const axis: Axis = { point: [0, 0, 0], direction: axisDirection };
        const radial = normalize(cross(axisDirection, Math.abs(axisDirection[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]))!;
        const r = rotationAngle(axis, radial, rayThrough(rotateAbout(radial, axisDirection, turn), view));
        if (r) {
          expect(r.angle).toBeGreaterThan(-Math.PI);
          expect(r.angle).toBeLessThanOrEqual(Math.PI);
        }
      }),
    );
  });

  it('returns null for a ray parallel to the disc, or meeting it behind the eye', () => {
    const disc = discFor(xAxis, [0, 1, 0])!;
    expect(angleOnDisc(disc, { origin: [0, 5, 5], direction: [0, 0, -1] })).toBeNull();
    expect(angleOnDisc(disc, { origin: [1, 0, 1], direction: [1, 0, 0] })).toBeNull();
    // The same ray turned round meets it in front: a quarter turn.
    expect(angleOnDisc(disc, { origin: [1, 0, 1], direction: [-1, 0, 0] })!.angle).toBeCloseTo(Math.PI / 2, 12);
  });
});

describe('continuing and snapping the angle', () => {
  it('continues across ±180° instead of jumping a turn, and holds at the flat fold', () => {
    expect(continueAngle(deg(170), deg(-175))).toBe(Math.PI);
    expect(continueAngle(deg(-170), deg(175))).toBe(-Math.PI);
    expect(continueAngle(deg(10), deg(20))).toBeCloseTo(deg(20), 12);
    expect(continueAngle(deg(179), deg(-179), deg(270))).toBeCloseTo(deg(181), 12);
  });

  it('snaps to 0, ±90 and ±180 within the tolerance, and not outside it', () => {
    expect(snapAngle(deg(87))).toEqual({ angle: Math.PI / 2, snappedTo: 90 });
    expect(snapAngle(deg(-92.5))).toEqual({ angle: -Math.PI / 2, snappedTo: -90 });
    expect(snapAngle(deg(177))).toEqual({ angle: Math.PI, snappedTo: 180 });
    expect(snapAngle(deg(-176.5))).toEqual({ angle: -Math.PI, snappedTo: -180 });
    expect(snapAngle(deg(3))).toEqual({ angle: 0, snappedTo: 0 });
    expect(snapAngle(deg(85))).toEqual({ angle: deg(85), snappedTo: null });
    expect(snapAngle(deg(85), { toleranceDegrees: 6 })).toEqual({ angle: Math.PI / 2, snappedTo: 90 });
    expect(snapAngle(deg(45))).toEqual({ angle: deg(45), snappedTo: null });
  });

  it('does not snap when disabled', () => {
    expect(snapAngle(deg(89), { enabled: false })).toEqual({ angle: deg(89), snappedTo: null });
  });

  it('labels angles in whole degrees with a true minus sign', () => {
    expect(formatAngle(Math.PI / 2)).toBe('90°');
    expect(formatAngle(deg(-45.4))).toBe('\u221245°');
    expect(formatAngle(0)).toBe('0°');
  });
});

describe('the pressed point following the pointer', () => {
  // The disc of a press at (0.5, 1, 0) about the crease y = 0.5 of the sheet (axis +x).
  const disc = discFor({ point: [0, 0.5, 0], direction: [1, 0, 0] }, [0.5, 1, 0])!;

  it('carries the pressed point round the axis: at half a turn it lies on its mirror image', () => {
    expect(pointOnDisc(disc, 0)).toEqual([0.5, 1, 0]);
    const flat = pointOnDisc(disc, Math.PI);
    [0.5, 0, 0].forEach((x, k) => expect(flat[k]).toBeCloseTo(x, 12));
    expect(pointOnDisc(disc, Math.PI / 2)[2]).toBeCloseTo(0.5, 12);
  });

  it('knows which way is towards the viewer, and when the disc faces the viewer', () => {
    expect(towardViewerSign(disc, [0, 0, 1])).toBe(1); // from above: positive angles lift the point
    expect(towardViewerSign(disc, [0, 0, -1])).toBe(-1); // from below
    expect(towardViewerSign(disc, [1, 0, 0])).toBe(0); // looking along the axis: the disc faces the viewer
  });

  it('finds the angle of any point of the half-turn from where it is on screen, from any view', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.02, max: Math.PI - 0.02, noNaN: true }),
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.3, max: 1, noNaN: true })),
        (angle, towardsEye) => {
          const view = normalize(towardsEye as Vec3)!;
          // Looking across the axis at a slant, the half-turn comes back over itself on screen.
          fc.pre(Math.abs(view[0]) > 0.2 || Math.abs(view[1]) < 0.05);
          // An orthographic camera looking along −view.
          const right = normalize(cross([0, 1, 0], view)) ?? [1, 0, 0];
          const up = cross(view, right);
          const project = (p: Vec3) => ({ x: 400 * dot(p, right), y: -400 * dot(p, up) });
          const pointer = project(pointOnDisc(disc, angle));
          const hit = followPointer(disc, project, pointer, 0, Math.PI);
          // Within a pixel always (near ties go the way the fold was going), exact where the disc is seen at a slant.
          expect(hit.distance).toBeLessThan(1);
          if (Math.abs(view[0]) > 0.2) expect(hit.angle).toBeCloseTo(angle, 5);
        },
      ),
    );
  });

  it('past the end of the half-turn stays at its end', () => {
    const project = (p: Vec3) => ({ x: 100 * p[0], y: -100 * p[1] }); // from above
    expect(followPointer(disc, project, { x: 50, y: 80 }, 0, Math.PI).angle).toBe(Math.PI);
    expect(followPointer(disc, project, { x: 50, y: -200 }, 0, Math.PI).angle).toBe(0);
  });
});
