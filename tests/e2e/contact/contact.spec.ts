// A flap turned by hand does not pass through paper that stays: with the
// sheet's right quarter stood up square, the left half folded over stops
// where it comes to rest on the quarter's top edge (135°), says so, and is
// recorded there.

import { expect, test } from '@playwright/test';
import { openTsuru } from '../support/app';
import { drawLine, foldUntil, screenOf, settle, whereIs } from '../support/folding';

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
