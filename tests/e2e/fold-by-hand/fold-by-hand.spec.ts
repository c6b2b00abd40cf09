// Folding by hand with real mouse events, checked through window.tsuru and
// the exported FOLD: the square folded in half along its diagonal, that
// triangle folded in half again through both layers, then undo back to the
// square and redo, bit for bit.

import { expect, test } from '@playwright/test';
import { openTsuru } from '../support/app';
import { drawLine, footprintArea, foldOnto, isFlat, layersAt, screenOf, settle } from '../support/folding';

test.describe.configure({ timeout: 180_000 });

test('fold the square in half twice by hand, then undo to the square and redo, bit for bit', async ({ page }) => {
  const log = await openTsuru(page);
  const square = await page.evaluate(() => window.tsuru.positions());

  // 1. The diagonal: both ends a few pixels off the corners, snapped onto them.
  await drawLine(page, [0, 0], [1, 1]);
  let state = await page.evaluate(() => window.tsuru.state());
  expect([state.faces, state.creases]).toEqual([2, 1]);
  // The log holds the crease as crease-pattern geometry: exactly the diagonal.
  expect(await page.evaluate(() => window.tsuru.ops())).toEqual([{ kind: 'crease', segments: [0, 0, 1, 1] }]);
  // The Fold tool is the likely next step, and the app switched to it.
  expect(await page.evaluate(() => window.tsuru.tool().active)).toBe('fold');
  await expect(page.locator('#tool-fold')).toHaveAttribute('aria-pressed', 'true');
  const diagonal = await page.evaluate(() => window.tsuru.positions());

  // Press the lower-right triangle near its free corner and turn it over the top, onto the other half.
  expect(Math.abs((await foldOnto(page, [0.85, 0.15], [0.15, 0.85]))!)).toBe(180);
  state = await page.evaluate(() => window.tsuru.state());
  expect(state.faces).toBe(2);
  expect(state.maxSpringError).toBeLessThanOrEqual(1e-4);
  let file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-4)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.5, 3);
  expect(layersAt(file, [0.2, 0.6])).toBe(2);
  expect(file.edges_assignment).toContain('V');
  // The folded triangle is on top: what the cursor meets over the footprint is the lower-right half of the sheet.
  const over = await screenOf(page, [0.6, 0.25]);
  const top = await page.evaluate(([x, y]) => window.tsuru.pickAt(x, y), over);
  expect(top).not.toBeNull();
  expect(top!.creasePattern[0]).toBeGreaterThan(top!.creasePattern[1]);
  const halved = await page.evaluate(() => window.tsuru.positions());

  // 2. Through both layers: from the right-angle corner to the snapped middle of the long edge.
  await page.keyboard.press('c');
  expect(await page.evaluate(() => window.tsuru.tool().active)).toBe('crease');
  // The corner (1, 0) now lies on top at (0, 1); the long edge is the diagonal, its middle (0.5, 0.5).
  await drawLine(page, [1, 0], [0.5, 0.5], [5, 3]);
  state = await page.evaluate(() => window.tsuru.state());
  expect(state.faces).toBe(4);
  const throughBoth = await page.evaluate(() => window.tsuru.positions());
  const creased = (await page.evaluate(() => window.tsuru.ops()))[2]!;
  expect(creased.kind).toBe('crease');
  // Every layer was cut along the same line: from a corner to the centre of the sheet.
  const segments = creased.kind === 'crease' ? creased.segments : [];
  expect(segments).toHaveLength(8);
  for (let i = 0; i < 8; i += 4) {
    const ends = [[segments[i]!, segments[i + 1]!], [segments[i + 2]!, segments[i + 3]!]].map((p) => p.join(','));
    expect(ends, JSON.stringify(segments)).toContain('0.5,0.5');
    expect(ends.includes('0,1') || ends.includes('1,0'), JSON.stringify(segments)).toBe(true);
  }

  // Fold the lower flap (both layers) over onto the upper one: the press is on the top layer, near the free corner (0, 0).
  expect(Math.abs((await foldOnto(page, [0.3, 0.12], [0.88, 0.7]))!)).toBe(180);
  state = await page.evaluate(() => window.tsuru.state());
  expect(state.faces).toBe(4);
  expect(state.maxSpringError).toBeLessThanOrEqual(1e-4);
  file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-4)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.25, 3);
  expect(layersAt(file, [0.45, 0.75])).toBe(4);
  const quartered = await page.evaluate(() => window.tsuru.positions());

  // 3. Undo to the square, with the buttons and the keys, and redo back: identical positions at every step.
  const positions = () => page.evaluate(() => window.tsuru.positions());
  await page.getByRole('button', { name: 'Undo' }).click();
  await settle(page);
  expect(await positions()).toEqual(throughBoth);
  await page.keyboard.press('Control+z');
  await settle(page);
  expect(await positions()).toEqual(halved);
  await page.keyboard.press('Control+z');
  await settle(page);
  expect(await positions()).toEqual(diagonal);
  await page.keyboard.press('Control+z');
  await settle(page);
  expect(await page.evaluate(() => window.tsuru.state())).toMatchObject({ faces: 1, operations: 0 });
  expect(await positions()).toEqual(square);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();

  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  expect(await positions()).toEqual(diagonal);
  await page.keyboard.press('Control+y');
  await settle(page);
  expect(await positions()).toEqual(halved);
  await page.getByRole('button', { name: 'Redo' }).click();
  await settle(page);
  expect(await positions()).toEqual(throughBoth);
  await page.getByRole('button', { name: 'Redo' }).click();
  await settle(page);
  expect(await positions()).toEqual(quartered);
  expect(await page.evaluate(() => window.tsuru.state().operations)).toBe(4);
  await expect(page.getByRole('button', { name: 'Redo' })).toBeDisabled();

  expect(log.errors).toEqual([]);
});
