// A flap turned by hand does not pass through paper that stays: with the
// sheet's right quarter stood up square, the left half folded over stops
// where it comes to rest on the quarter's top edge (135°), says so, and is
// recorded there. A corner of the book fold's top layer folded behind alone
// meets the layer lying under it at once: refused, naming the two layers,
// and the paper stays.

import { expect, test } from '@playwright/test';
import { openTsuru } from '../support/app';
import { drawLine, foldOnto, foldUntil, screenOf, settle, whereIs } from '../support/folding';

test('the left half folded over stops on the standing quarter, says so, and is recorded where it stopped', async ({ page }) => {
  const log = await openTsuru(page);
  await drawLine(page, [0.75, 0], [0.75, 1]);
  await page.keyboard.press('f');
  // The right quarter lifted until the disc reads 90°: it stands square to the sheet.
  await foldUntil(page, [0.95, 0.5], [0.75, 0.5], 90);
  expect(Math.abs((await whereIs(page, [1, 1]))[2])).toBeCloseTo(0.25, 3);
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 0], [0.5, 1]);
  // The left half dragged straight over, on past where it would land flat (the pressed point, lifted towards
  // the eye, is seen further out than it is): it meets the quarter on the way.
  const [a, b] = [await screenOf(page, [0.05, 0.3]), await screenOf(page, [0.95, 0.3])];
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps: 24 });
  await page.mouse.move(b[0] + 0.6 * (b[0] - a[0]), b[1], { steps: 12 });
  await expect(page.locator('#notice')).toContainText('meets the paper in its way');
  await page.mouse.up();
  await settle(page);
  const fold = (await page.evaluate(() => window.tsuru.ops())).at(-1)!;
  expect(fold.kind).toBe('hingeFold');
  expect(fold.kind === 'hingeFold' && Math.abs(Math.abs(fold.angle) - 13500)).toBeLessThan(10);
  // Resting on the quarter's top edge: the half's far edge at 135°, over the quarter, never through it.
  const far = await whereIs(page, [0, 1]);
  expect(far[0]).toBeCloseTo(0.5 + 0.5 * Math.SQRT1_2, 3);
  expect(far[2]).toBeCloseTo(0.5 * Math.SQRT1_2, 3);
  expect(log.errors).toEqual([]);
});

test('a corner of the top layer folded behind alone, through the layer under it, is refused with its message and the paper stays', async ({ page }) => {
  const log = await openTsuru(page);
  // The book fold: the right half over onto the left (its corner (1, 0) onto (0, 0)).
  await drawLine(page, [0.5, 0], [0.5, 1]);
  await page.keyboard.press('f');
  await foldOnto(page, [0.95, 0.5], [0.05, 0.5]);
  // A line across the corner at the origin, through both layers.
  await page.keyboard.press('c');
  await drawLine(page, [0, 0.25], [0.25, 0]);
  const ops = (await page.evaluate(() => window.tsuru.ops())).length;
  const before = await page.evaluate(() => window.tsuru.positions());
  // The top layer's corner alone, folded behind: it would have to pass through the bottom layer, which goes on
  // across the line under it.
  await page.locator('#fold-layers').selectOption('flap');
  await page.keyboard.press('f');
  await foldOnto(page, [0.95, 0.05], [0.85, 0.15], { shift: true }).catch(() => null);
  await expect(page.locator('#notice')).toContainText('pass through each other');
  await settle(page);
  expect((await page.evaluate(() => window.tsuru.ops())).length).toBe(ops);
  expect(await page.evaluate(() => window.tsuru.positions())).toEqual(before);
  expect(log.errors).toEqual([]);
});
