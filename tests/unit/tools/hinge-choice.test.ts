import { describe, expect, it } from 'vitest';
import type { Hinge } from '../../../web/solver/paper';
import { chooseHinge, mirrorAcross } from '../../../web/tools/hinge-choice';
import type { Vec3 } from '../../../web/tools/vec3';
import { topView } from './support/fake-context';

// The four base creases of the unit square, seen from above.
const hinge = (edge: number, a: Vec3, b: Vec3): Hinge => ({ edge, ends: [a, b] });
const diagonal = hinge(1, [0, 0, 0], [1, 1, 0]);
const antiDiagonal = hinge(2, [1, 0, 0], [0, 1, 0]);
const vertical = hinge(3, [0.5, 0, 0], [0.5, 1, 0]);
const horizontal = hinge(4, [0, 0.5, 0], [1, 0.5, 0]);
const all = [diagonal, antiDiagonal, vertical, horizontal];

/** A drag from the pressed point towards a sheet point, in screen terms. */
function dragTowards(pressed: Vec3, target: Vec3) {
  return { from: topView.project(pressed), to: topView.project(target) };
}

describe('choosing the hinge by the drag', () => {
  it('mirrors a point across a line', () => {
    expect(mirrorAcross([0.9, 0.1, 0], [0, 0, 0], [1, 1, 0])).toEqual([0.1, 0.9, 0].map((x) => expect.closeTo(x, 12)));
    expect(mirrorAcross([0.3, 0.2, 0], [0, 0.5, 0], [1, 0.5, 0])).toEqual([0.3, 0.8, 0].map((x) => expect.closeTo(x, 12)));
    expect(mirrorAcross([0.3, 0.2, 0], [1, 1, 1], [1, 1, 1])).toBeNull();
  });

  it('a corner dragged towards the opposite corner folds along the diagonal', () => {
    const corner: Vec3 = [0.92, 0.1, 0];
    expect(chooseHinge(all, corner, dragTowards(corner, [0.1, 0.9, 0]), topView.project)).toBe(diagonal);
  });

  it('the same corner dragged up folds along the horizontal midline, dragged left along the vertical one', () => {
    const corner: Vec3 = [0.92, 0.1, 0];
    expect(chooseHinge(all, corner, dragTowards(corner, [0.92, 0.3, 0]), topView.project)).toBe(horizontal);
    expect(chooseHinge(all, corner, dragTowards(corner, [0.7, 0.1, 0]), topView.project)).toBe(vertical);
  });

  it('breaks a tie in favour of the nearer line, and needs a direction', () => {
    const near = hinge(5, [0, 0.3, 0], [1, 0.3, 0]);
    const press: Vec3 = [0.5, 0.1, 0];
    expect(chooseHinge([horizontal, near], press, dragTowards(press, [0.5, 0.2, 0]), topView.project)).toBe(near);
    expect(chooseHinge(all, press, { from: { x: 5, y: 5 }, to: { x: 5, y: 5 } }, topView.project)).toBeNull();
    expect(chooseHinge([], press, dragTowards(press, [0.5, 0.2, 0]), topView.project)).toBeNull();
  });

  it('a line through the press is no way to go, however its mirror image falls', () => {
    // Pressed a hair off the diagonal and dragged square across it towards a parallel line beyond: both
    // mirror images lie the drag's way, a tie the diagonal's (a fraction of a pixel away) would win.
    const beyond = hinge(6, [0, 0.4, 0], [0.6, 1, 0]);
    const press: Vec3 = [0.3 + 5e-5, 0.3 - 5e-5, 0];
    const across = dragTowards(press, [0.1, 0.5, 0]);
    expect(chooseHinge([diagonal, beyond], press, across, topView.project)).toBe(beyond);
  });
});
