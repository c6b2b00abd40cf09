// Which line a fold turns about and which layers turn, as a person folds:
// the drag from the pressed point to where it must land says which line,
// pressing a layer takes it and what lies on it, Ctrl takes every layer;
// and turning the model over, as diagrams do. Real mouse events at the
// positions `screenOf` gives, from the view the page opens with.

import { expect, test, type Page } from '@playwright/test';
import { openTsuru, screenPixels } from '../support/app';
import { affineFit, drawLine, footprintArea, foldOnto, isFlat, layersAt, screenOf, settle, whereIs } from '../support/folding';

type Point2 = readonly [number, number];

test.describe.configure({ timeout: 120_000 });

const distance = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, (p[2] ?? 0) - (q[2] ?? 0));

/** The four base creases: both diagonals and both midlines, each drawn as one line through every layer. */
async function baseCreases(page: Page): Promise<void> {
  await drawLine(page, [0, 0], [1, 1]);
  await page.keyboard.press('c');
  await drawLine(page, [1, 0], [0, 1]);
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 0], [0.5, 1]);
  await page.keyboard.press('c');
  await drawLine(page, [0, 0.5], [1, 0.5]);
  expect((await page.evaluate(() => window.tsuru.state())).faces).toBe(8);
}

test('with the four base creases, a corner dragged to the opposite corner folds along the diagonal', async ({ page }) => {
  const log = await openTsuru(page);
  await baseCreases(page);
  // Pressed near the corner (1, 0), in the small triangle bounded by the other diagonal and a midline.
  expect(Math.abs((await foldOnto(page, [0.92, 0.12], [0.12, 0.92]))!)).toBe(180);
  const op = (await page.evaluate(() => window.tsuru.ops())).at(-1)!;
  expect(op).toMatchObject({ kind: 'hingeFold', angle: 18000, layers: 'lifted' });
  expect(distance(await whereIs(page, [1, 0]), [0, 1, 0])).toBeLessThan(1e-6);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.5, 6);
  expect(layersAt(file, [0.3, 0.6])).toBe(2);
  expect(log.errors).toEqual([]);
});

test('the same corner dragged up folds the lower half up along the midline instead', async ({ page }) => {
  await openTsuru(page);
  await baseCreases(page);
  expect(Math.abs((await foldOnto(page, [0.92, 0.12], [0.92, 0.88]))!)).toBe(180);
  expect(distance(await whereIs(page, [1, 0]), [1, 1, 0])).toBeLessThan(1e-6);
  expect(distance(await whereIs(page, [0, 0]), [0, 1, 0])).toBeLessThan(1e-6);
});

/** The sheet folded in half (top onto bottom), then creased through both layers near the lower right corner. */
async function bookFoldWithCornerCrease(page: Page): Promise<void> {
  await drawLine(page, [0, 0.5], [1, 0.5]);
  expect(Math.abs((await foldOnto(page, [0.5, 0.95], [0.5, 0.05]))!)).toBe(180);
  await page.keyboard.press('c');
  // The top layer's corner (1, 1) lies on the bottom layer's (1, 0): a line from (0.75, 0) to (1, 0.25) as
  // seen, snapped to a quarter of the lower edge and the middle of the right one.
  await drawLine(page, [0.75, 1], [1, 0.75], [2, 2]);
  expect((await page.evaluate(() => window.tsuru.state())).faces).toBe(4);
}

test('a corner of a book-folded sheet: pressed on the top layer, the top layer turns alone', async ({ page }) => {
  await openTsuru(page);
  await bookFoldWithCornerCrease(page);
  // Pressed on the top layer's corner, dragged straight in onto the sheet.
  expect(Math.abs((await foldOnto(page, [0.97, 0.97], [0.78, 0.78]))!)).toBe(180);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'hingeFold', layers: 'lifted' });
  // (Where the corner lands depends on the line drawn by hand; which layers turn is the point here.)
  expect(distance(await whereIs(page, [1, 1]), [0.75, 0.25, 0])).toBeLessThan(1e-3);
  expect(distance(await whereIs(page, [1, 0]), [1, 0, 0])).toBeLessThan(1e-6); // the layer below stays
});

test('with Ctrl held at the press, every layer at the corner turns', async ({ page }) => {
  await openTsuru(page);
  await bookFoldWithCornerCrease(page);
  const corner = await screenOf(page, [0.97, 0.97]);
  const onto = await screenOf(page, [0.78, 0.78]);
  await page.mouse.move(corner[0], corner[1]);
  await page.keyboard.down('Control');
  await page.mouse.down();
  await page.keyboard.up('Control');
  await page.mouse.move(onto[0], onto[1], { steps: 12 });
  await page.mouse.up();
  await settle(page);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'hingeFold', layers: 'all' });
  expect(distance(await whereIs(page, [1, 1]), [0.75, 0.25, 0])).toBeLessThan(1e-3);
  expect(distance(await whereIs(page, [1, 0]), await whereIs(page, [1, 1]))).toBeLessThan(1e-6);
  await expect(page.locator('#steps')).toContainText('all layers');
});

test('turn over: the model turns as diagrams do, is a step, and a fold towards the viewer is then still a valley fold', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await page.locator('#turn-over').click();
  await settle(page);
  // The corner (0, 0) is now on the right, the paper's back towards the viewer.
  expect(distance(await whereIs(page, [0, 0]), [1, 0, 0])).toBeLessThan(1e-6);
  const faces = await page.evaluate(() => window.tsuru.faces());
  for (const face of faces) expect(face.normal[2]).toBeCloseTo(-1, 6);
  await expect(page.locator('#steps')).toContainText('Turn over');
  // From this side too, a drag straight down folds the top half towards the viewer.
  expect(Math.abs((await foldOnto(page, [0.5, 0.95], [0.5, 0.05]))!)).toBe(180);
  expect((await page.evaluate(() => window.tsuru.ops())).map((op) => op.kind)).toEqual(['crease', 'turnOver', 'hingeFold']);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ angle: 18000 });
  await expect(page.locator('#steps')).toContainText('Valley fold');
  // The O key turns it back; undo three times is the square again.
  await page.keyboard.press('o');
  await settle(page);
  expect(distance(await whereIs(page, [0, 0]), [0, 0, 0])).toBeLessThan(1e-6);
  for (let k = 0; k < 4; k++) {
    await page.keyboard.press('Control+z');
    await settle(page);
  }
  expect(await page.evaluate(() => window.tsuru.state())).toMatchObject({ faces: 1, operations: 0 });
});

test('precreases from the toolbar: valley and mountain creases stay flat and show and export their sense', async ({ page }) => {
  const log = await openTsuru(page);
  await page.locator('#crease-sense').selectOption('valley');
  await drawLine(page, [0, 0], [1, 1]);
  await page.keyboard.press('c');
  await page.locator('#crease-sense').selectOption('mountain');
  await drawLine(page, [1, 0], [0, 1]);
  const ops = await page.evaluate(() => window.tsuru.ops());
  expect(ops).toEqual([
    { kind: 'precrease', segments: [0, 0, 1, 1], sense: 'valley' },
    { kind: 'precrease', segments: expect.any(Array), sense: 'mountain' },
  ]);
  await expect(page.locator('#steps')).toContainText('Valley crease');
  await expect(page.locator('#steps')).toContainText('Mountain crease');
  // The paper is still flat; the crease pattern shows two valley and two mountain half-diagonals.
  expect((await page.evaluate(() => window.tsuru.positions())).filter((_, i) => i % 3 === 2).every((z) => z === 0)).toBe(true);
  await expect(page.locator('#crease-pattern line.cp-valley-precrease')).toHaveCount(2);
  await expect(page.locator('#crease-pattern line.cp-mountain-precrease')).toHaveCount(2);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  const creases = file.edges_assignment!.map((a, e) => [a, file.edges_foldAngle![e]] as const).filter(([a]) => a !== 'B');
  expect(creases.map(([a]) => a).sort()).toEqual(['M', 'M', 'V', 'V']);
  expect(creases.every(([, angle]) => angle === 0)).toBe(true);
  expect(log.errors).toEqual([]);
});

test('for touch, the toolbar turns folds behind and takes all layers without modifier keys', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await page.locator('#fold-behind').click();
  await expect(page.locator('#fold-behind')).toHaveAttribute('aria-pressed', 'true');
  expect(Math.abs((await foldOnto(page, [0.5, 0.95], [0.5, 0.05]))!)).toBe(180);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'hingeFold', angle: -18000 });
  await page.locator('#fold-behind').click();
  await page.keyboard.press('c');
  await drawLine(page, [0.75, 0], [1, 0.25], [2, 2]);
  await page.locator('#fold-layers').selectOption('all');
  expect(Math.abs((await foldOnto(page, [0.97, 0.03], [0.78, 0.22]))!)).toBe(180);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'hingeFold', layers: 'all', angle: 18000 });
  expect(distance(await whereIs(page, [1, 0]), await whereIs(page, [1, 1]))).toBeLessThan(1e-6);
});

/** A point of two layers (the square folded along its diagonal) with a line across it at (1, 1), through both layers: from the spine's quarter point to the top edge's. */
async function pointWithLine(page: Page): Promise<void> {
  await drawLine(page, [0, 0], [1, 1]);
  expect(Math.abs((await foldOnto(page, [0.85, 0.15], [0.15, 0.85]))!)).toBe(180);
  await page.keyboard.press('c');
  await drawLine(page, [0.75, 0.75], [0.5, 1], [2, 2]);
  expect((await page.evaluate(() => window.tsuru.state())).faces).toBe(4);
}

test('an inside reverse fold of a point, by one drag from the toolbar, lands its tip between the layers', async ({ page }) => {
  const log = await openTsuru(page);
  await pointWithLine(page);
  await page.locator('#fold-kind').selectOption('insideReverse');
  // Pressed at the tip, dragged straight to where it goes: its mirror image across the line.
  expect(Math.abs((await foldOnto(page, [0.97, 0.95], [0.53, 0.55]))!)).toBe(180);
  const op = (await page.evaluate(() => window.tsuru.ops())).at(-1)!;
  expect(op).toMatchObject({ kind: 'reverseFold', side: 'inside' });
  await expect(page.locator('#steps')).toContainText('Inside reverse fold');
  // The tip's corner lands on its mirror image across the line (drawn by hand, so to a pixel's width).
  expect(distance(await whereIs(page, [1, 1]), [0.5, 0.5, 0])).toBeLessThan(1e-3);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(log.errors).toEqual([]);
});

test('an outside reverse fold of a point, by one drag, wraps its tip round the layers', async ({ page }) => {
  const log = await openTsuru(page);
  await pointWithLine(page);
  await page.locator('#fold-kind').selectOption('outsideReverse');
  // The same drag as for the inside reverse fold: the tip to its mirror image across the line.
  expect(Math.abs((await foldOnto(page, [0.97, 0.95], [0.53, 0.55]))!)).toBe(180);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'reverseFold', side: 'outside' });
  await expect(page.locator('#steps')).toContainText('Outside reverse fold');
  expect(distance(await whereIs(page, [1, 1]), [0.5, 0.5, 0])).toBeLessThan(1e-3);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  // Four layers where the tip lies over the point, as for the inside fold; the order is the layer solver's.
  expect(layersAt(file, [0.6, 0.62])).toBe(4);
  expect(log.errors).toEqual([]);
});

test('the crane\'s first steps by mouse: precreases, turning over, and the preliminary base in one drag', async ({ page }) => {
  const log = await openTsuru(page);
  // 1. Valley-fold both diagonals and unfold (the white side up).
  await page.locator('#crease-sense').selectOption('valley');
  await drawLine(page, [0, 0], [1, 1]);
  // A precrease is folded and unfolded: the Crease tool stays on for the next line of the series.
  expect(await page.evaluate(() => window.tsuru.tool().active)).toBe('crease');
  await drawLine(page, [1, 0], [0, 1]);
  // 2. Turn over; valley-fold in half both ways and unfold (mountains from the white side).
  await page.locator('#turn-over').click();
  await settle(page);
  await drawLine(page, [0.5, 0], [0.5, 1]);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await page.locator('#turn-over').click();
  await settle(page);
  expect((await page.evaluate(() => window.tsuru.state())).faces).toBe(8);
  expect(await page.evaluate(() => window.tsuru.tool().active)).toBe('crease');
  // 3. Collapse: the corner (1, 1) taken straight down onto the corner (0, 0), with the Fold tool.
  await page.locator('#fold-kind').selectOption('collapse');
  await page.keyboard.press('f');
  await foldOnto(page, [0.95, 0.9], [0.1, 0.05]);
  const op = (await page.evaluate(() => window.tsuru.ops())).at(-1)!;
  expect(op.kind).toBe('collapse');
  await expect(page.locator('#steps')).toContainText('Collapse');
  for (const corner of [[0, 0], [1, 0], [1, 1], [0, 1]] as const) {
    expect(distance(await whereIs(page, corner), [0, 0, 0])).toBeLessThan(1e-6);
  }
  expect(distance(await whereIs(page, [0.5, 0.5]), [0.5, 0.5, 0])).toBeLessThan(1e-6);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.25, 6);
  expect(log.errors).toEqual([]);
});

test('hovering with the Fold tool tints what a press there would fold, and only that', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  const moving = await screenOf(page, [0.5, 0.75]);
  const still = await screenOf(page, [0.5, 0.25]);
  const colours = async () => {
    const pixels = await screenPixels(page);
    return [pixels.at(moving[0], moving[1]), pixels.at(still[0], still[1])];
  };
  const change = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!);
  const [movingBefore, stillBefore] = await colours();
  const hover = await screenOf(page, [0.5, 0.9]);
  await page.mouse.move(hover[0], hover[1]);
  // The half a press there would turn is tinted; the other half is as it was.
  await expect.poll(async () => change((await colours())[0]!, movingBefore!)).toBeGreaterThan(30);
  expect(change((await colours())[1]!, stillBefore!)).toBeLessThan(3);
  // Off the paper, the tint goes.
  await page.mouse.move(5, 5);
  await expect.poll(async () => change((await colours())[0]!, movingBefore!)).toBeLessThan(3);
});

/**
 * Where a point of the table (z = 0) is on screen: seen straight from above,
 * the plane maps to the screen affinely, fitted to three sheet points that
 * lie where they were made (`still`, each at its crease-pattern place).
 */
async function screenOfTable(page: Page, still: readonly Point2[], point: Point2): Promise<[number, number]> {
  return affineFit(still, await Promise.all(still.map((s) => screenOf(page, s))))(point);
}

test('precreasing as with paper: folded and unfolded, the creases remember, and the sheet collapses into the preliminary base', async ({ page }) => {
  await openTsuru(page);
  /** Creases `line`, folds `press` onto `onto`, then drags it back to where it was on the table. */
  async function foldAndUnfold(line: [Point2, Point2], press: Point2, onto: Point2, still: Point2[]) {
    await page.keyboard.press('c');
    await drawLine(page, line[0], line[1]);
    const back = await screenOf(page, press);
    expect(Math.abs((await foldOnto(page, press, onto))!)).toBe(180);
    const from = await screenOf(page, press);
    const to = await screenOfTable(page, still, press);
    expect(Math.hypot(to[0] - back[0], to[1] - back[1])).toBeLessThan(1.5); // the table point is where the press was
    await page.mouse.move(from[0], from[1]);
    await page.mouse.down();
    await page.mouse.move(to[0], to[1], { steps: 12 });
    await page.mouse.up();
    await settle(page);
  }
  // The diagonals, valley from the white side.
  await foldAndUnfold([[0, 0], [1, 1]], [0.95, 0.05], [0.05, 0.95], [[0.05, 0.9], [0.1, 0.95], [0.02, 0.5]]);
  await foldAndUnfold([[1, 0], [0, 1]], [0.95, 0.95], [0.05, 0.05], [[0.05, 0.1], [0.1, 0.05], [0.3, 0.05]]);
  // Turned over, the midlines valley from the coloured side: mountains from the white side.
  await page.locator('#turn-over').click();
  await settle(page);
  await foldAndUnfold([[0.5, 0], [0.5, 1]], [0.05, 0.5], [0.95, 0.5], [[0.9, 0.2], [0.95, 0.8], [0.7, 0.5]]);
  await foldAndUnfold([[0, 0.5], [1, 0.5]], [0.4, 0.95], [0.4, 0.05], [[0.2, 0.1], [0.8, 0.05], [0.6, 0.3]]);
  await page.locator('#turn-over').click();
  await settle(page);
  // Every crease is flat again, and remembers its fold: valley diagonals, mountain midlines (halves each).
  await expect(page.locator('#crease-pattern line.cp-valley-precrease')).toHaveCount(4);
  await expect(page.locator('#crease-pattern line.cp-mountain-precrease')).toHaveCount(4);
  // One drag: the preliminary base.
  await page.locator('#fold-kind').selectOption('collapse');
  await foldOnto(page, [0.95, 0.9], [0.1, 0.05]);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)!.kind).toBe('collapse');
  for (const corner of [[0, 0], [1, 0], [1, 1], [0, 1]] as const) {
    expect(distance(await whereIs(page, corner), [0, 0, 0])).toBeLessThan(1e-6);
  }
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.25, 6);
});
