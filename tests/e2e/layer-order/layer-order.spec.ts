// Stacked faces lie in one plane, yet render in their layer order with no
// z-fighting: fold the sheet in half and look at the folded half from above.
// A valley fold brings the right half over the top, showing its white back;
// a mountain fold tucks it behind, leaving the coloured front of the left half.
// Also while the fold is held flat by mouse before the release: past a
// quarter turn the flap is drawn at the layers it lands on, never in one
// plane with the layer beneath.

import { expect, test, type Page } from '@playwright/test';
import { backColorHex, hexToRgb } from '../../../web/paper-colors';
import { hueDistance, openTsuru, screenPixels, toHsl } from '../support/app';
import { drawLine, screenOf, settle } from '../support/folding';

/** Splits along x = 0.5 and turns the right half by `angle` about the new crease. */
async function foldInHalf(page: Page, angle: number): Promise<void> {
  await page.evaluate(async (angle) => {
    const t = window.tsuru;
    await t.debug.apply({ kind: 'splitOrthographic', pointA: [0.5, -0.5, 1], pointB: [0.5, 1.5, 1], viewDirection: [0, 0, -1] });
    await t.ready();
    const file = await t.exportFold();
    const crease = file.edges_assignment!.indexOf('F');
    const right = t.debug.faceAt([0.75, 0.5])!;
    // The crease runs from its first vertex to its second; orient the angle so it means the same whichever way round.
    const [a, b] = file.edges_vertices![crease]!;
    const upwards = file.vertices_coords![b]![1]! > file.vertices_coords![a]![1]!;
    await t.debug.apply({ kind: 'rotate', face: right, edge: crease, angleRadians: upwards ? angle : -angle });
    await t.ready();
  }, angle);
}

/** The colours at a grid of crease-pattern points of the right half, where they are now. */
async function rightHalfColours(page: Page) {
  const points = await page.evaluate(() => {
    const out: [number, number][] = [];
    for (const x of [0.6, 0.7, 0.8, 0.9]) for (const y of [0.2, 0.4, 0.6, 0.8]) out.push(window.tsuru.screenOf([x, y])!);
    return out;
  });
  const pixels = await screenPixels(page);
  return points.map(([x, y]) => pixels.at(x, y));
}

test('a valley fold shows the white back of the folded half on top, everywhere', async ({ page }) => {
  await openTsuru(page);
  // Rotating +π about +y turns the right half under (mountain); −π brings it over (valley).
  await foldInHalf(page, -Math.PI);
  const state = await page.evaluate(() => window.tsuru.state());
  expect(state.faces).toBe(2);
  expect(state.operations).toBe(2);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(file.edges_assignment).toContain('V');

  // White paper: hardly any chroma, and about as light as the back colour (lighting varies a little).
  const back = toHsl(hexToRgb(backColorHex));
  for (const rgb of await rightHalfColours(page)) {
    const chroma = (Math.max(...rgb) - Math.min(...rgb)) / 255;
    expect(chroma).toBeLessThan(0.1);
    expect(Math.abs(toHsl(rgb).l - back.l)).toBeLessThan(0.2);
  }
});

test('a mountain fold hides the folded half under the coloured front, everywhere', async ({ page }) => {
  await openTsuru(page);
  await foldInHalf(page, Math.PI);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(file.edges_assignment).toContain('M');

  const front = toHsl(hexToRgb(await page.evaluate(() => window.tsuru.debug.frontColor())));
  for (const rgb of await rightHalfColours(page)) {
    const colour = toHsl(rgb);
    expect(hueDistance(colour.h, front.h)).toBeLessThan(12);
    expect(colour.s).toBeGreaterThan(front.s * 0.6);
  }
});

/**
 * Folds the sheet in half by mouse (the crease x = ½ drawn, the Fold tool, the right edge's middle dragged
 * straight over to the left edge's), `behind` with Shift, and holds the drag where the fold has snapped
 * flat, before the release: the colours then at a grid of points of the left half (away from the disc, in
 * the plane y = ½ of the press).
 */
async function heldFlat(page: Page, behind: boolean): Promise<[number, number, number][]> {
  await openTsuru(page);
  await drawLine(page, [0.5, 0], [0.5, 1]);
  await page.keyboard.press('f');
  const [a, b] = [await screenOf(page, [0.95, 0.5]), await screenOf(page, [0.05, 0.5])];
  await page.mouse.move(a[0], a[1]);
  if (behind) await page.keyboard.down('Shift');
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps: 16 });
  await expect.poll(() => page.evaluate(() => Math.abs(window.tsuru.tool().disc?.snappedTo ?? 0))).toBe(180);
  await settle(page);
  const points: [number, number][] = [];
  for (const x of [0.1, 0.2, 0.3, 0.4]) for (const y of [0.12, 0.25, 0.38, 0.62, 0.75, 0.88]) points.push(await screenOf(page, [x, y]));
  const pixels = await screenPixels(page);
  const colours = points.map(([x, y]) => pixels.at(x, y));
  await page.mouse.up();
  if (behind) await page.keyboard.up('Shift');
  return colours;
}

test('held flat before the release, a flap folded over shows its white back everywhere over the layer beneath: no stripes', async ({ page }) => {
  const back = toHsl(hexToRgb(backColorHex));
  for (const rgb of await heldFlat(page, false)) {
    const chroma = (Math.max(...rgb) - Math.min(...rgb)) / 255;
    expect(chroma, `${rgb}`).toBeLessThan(0.1);
    expect(Math.abs(toHsl(rgb).l - back.l)).toBeLessThan(0.2);
  }
});

test('held flat before the release, a flap folded behind stays hidden under the coloured front everywhere: no stripes', async ({ page }) => {
  const colours = await heldFlat(page, true);
  const front = toHsl(hexToRgb(await page.evaluate(() => window.tsuru.debug.frontColor())));
  for (const rgb of colours) {
    const colour = toHsl(rgb);
    expect(hueDistance(colour.h, front.h), `${rgb}`).toBeLessThan(12);
    expect(colour.s).toBeGreaterThan(front.s * 0.6);
  }
});
