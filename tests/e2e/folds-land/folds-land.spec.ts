// Folds that land, made as a person makes them: press the paper where a
// hand would take it and drag in a straight line to where that point must
// go, with real mouse events at the positions `screenOf` gives for points of
// the sheet. From above (the view the page opens with) the rotation disc is
// edge-on; the pressed point follows the pointer all the same, lifted towards
// the viewer (a valley fold as the viewer sees it), or taken behind with
// Shift (a mountain fold).

import { expect, test, type Page } from '@playwright/test';
import { openTsuru } from '../support/app';
import { drawLine, foldOnto, footprintArea, isFlat, layersAt, screenOf, settle, whereIs } from '../support/folding';

type Point2 = readonly [number, number];

test.describe.configure({ timeout: 120_000 });

async function lastFold(page: Page) {
  const ops = await page.evaluate(() => window.tsuru.ops());
  const op = ops.at(-1)!;
  expect(op.kind).toBe('hingeFold');
  return op.kind === 'hingeFold' ? op : null;
}

/** Which half of the book fold the cursor meets first above the footprint's middle. */
async function topHalfAt(page: Page, point: Point2): Promise<'upper' | 'lower'> {
  const at = await screenOf(page, point);
  const hit = await page.evaluate(([x, y]) => window.tsuru.pickAt(x, y), at);
  expect(hit).not.toBeNull();
  return hit!.creasePattern[1] > 0.5 ? 'upper' : 'lower';
}

test('book fold from above: the top edge dragged straight onto the bottom edge lands flat on top', async ({ page }) => {
  const log = await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await foldOnto(page, [0.5, 0.95], [0.5, 0.05]);
  const fold = await lastFold(page);
  expect(fold!.angle).toBe(18000);
  const state = await page.evaluate(() => window.tsuru.state());
  expect(state.operations).toBe(2);
  expect(state.maxSpringError).toBeLessThanOrEqual(1e-6);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.5, 6);
  expect(layersAt(file, [0.5, 0.25])).toBe(2);
  const corner = await whereIs(page, [0, 1]);
  expect(Math.hypot(corner[0], corner[1])).toBeLessThan(1e-6);
  // Folded towards the viewer: the upper half now lies on top, and the step is named a valley fold.
  expect(await topHalfAt(page, [0.5, 0.25])).toBe('upper');
  await expect(page.locator('#steps')).toContainText('Valley fold');
  expect(log.errors).toEqual([]);
});

test('mountain fold from above: the same drag with Shift held takes the half behind', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await foldOnto(page, [0.5, 0.95], [0.5, 0.05], { shift: true });
  expect((await lastFold(page))!.angle).toBe(-18000);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.5, 6);
  // The half went under: what the viewer sees is the lower half, still in place.
  expect(await topHalfAt(page, [0.5, 0.25])).toBe('lower');
  await expect(page.locator('#steps')).toContainText('Mountain fold');
});

test('a corner dragged straight to the other corner folds the diagonal flat, towards the viewer', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0], [1, 1]);
  await foldOnto(page, [0.97, 0.03], [0.03, 0.97]);
  expect((await lastFold(page))!.angle).toBe(18000);
  const corner = await whereIs(page, [1, 0]);
  expect(Math.hypot(corner[0], corner[1] - 1)).toBeLessThan(1e-6);
  expect(Math.abs(corner[2])).toBeLessThan(1e-6);
  expect((await page.evaluate(() => window.tsuru.state())).maxSpringError).toBeLessThanOrEqual(1e-6);
});

test('an edge folded to the centre line lands on it, flat', async ({ page }) => {
  await openTsuru(page);
  // The fold line at three quarters of the width (snapped to the 1/4 points of the edges).
  await drawLine(page, [0.75, 0], [0.75, 1], [3, 2]);
  const crease = (await page.evaluate(() => window.tsuru.ops()))[0]!;
  expect(crease).toEqual({ kind: 'crease', segments: [0.75, 0, 0.75, 1] });
  // The right edge's middle, dragged straight onto the centre line.
  await foldOnto(page, [0.97, 0.5], [0.5, 0.5]);
  expect((await lastFold(page))!.angle).toBe(18000);
  expect((await page.evaluate(() => window.tsuru.state())).maxSpringError).toBeLessThanOrEqual(1e-6);
  for (const y of [0, 1]) {
    const corner = await whereIs(page, [1, y]);
    expect(Math.abs(corner[0] - 0.5)).toBeLessThan(1e-6);
    expect(Math.abs(corner[1] - y)).toBeLessThan(1e-6);
  }
});

test('a twitch of a few pixels on a face records nothing', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  const before = await page.evaluate(() => window.tsuru.positions());
  const a = await screenOf(page, [0.5, 0.9]);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(a[0] + 2, a[1] + 3, { steps: 3 });
  await page.mouse.up();
  await settle(page);
  expect((await page.evaluate(() => window.tsuru.ops())).map((op) => op.kind)).toEqual(['crease']);
  expect(await page.evaluate(() => window.tsuru.positions())).toEqual(before);
});

test('from a view the user orbited, the same straight drag still lands the fold flat', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  // Orbit with the right button, as a person turns the paper to look at it.
  const centre = await screenOf(page, [0.5, 0.5]);
  const cornerBefore = await screenOf(page, [1, 1]);
  await page.mouse.move(centre[0], centre[1]);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(centre[0] + 90, centre[1] - 70, { steps: 6 });
  await page.mouse.up({ button: 'right' });
  const cornerAfter = await screenOf(page, [1, 1]);
  expect(Math.hypot(cornerAfter[0] - cornerBefore[0], cornerAfter[1] - cornerBefore[1])).toBeGreaterThan(20);
  await foldOnto(page, [0.5, 0.95], [0.5, 0.05]);
  // Still seen from above the paper: towards the viewer, a valley fold.
  expect((await lastFold(page))!.angle).toBe(18000);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.5, 6);
});
