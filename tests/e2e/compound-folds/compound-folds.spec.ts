// Compound folds by mouse. The petal fold, as the crane's diagram draws it: on the
// preliminary base, the kite creases (the bottom corner's angle bisected, as
// the Crease tool snaps) and the top triangle's line, then "Petal fold" and
// one straight drag of the front flap's bottom corner up to where it lands.
// The open sink: a line across the base's closed point, then "Open sink" and
// one drag of the point down across it. The squash fold: the square folded
// in half twice, "Squash fold", one drag of the top flap across its hinge
// (its lines made first), turned over and again from an orbited view: the
// preliminary base. The rabbit ear: the square folded in half, "Rabbit-ear
// fold", one drag of a leg towards the diagonal.

import { expect, test, type Page } from '@playwright/test';
import { openTsuru } from '../support/app';
import { affineFit, drawLine, footprintArea, foldOnto, isFlat, screenOf, settle, whereIs } from '../support/folding';

type Point2 = readonly [number, number];

test.describe.configure({ timeout: 180_000 });

const K = Math.tan(Math.PI / 8) / 2;
const distance = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, (p[2] ?? 0) - (q[2] ?? 0));

/** The crane's steps 1–3: valley diagonals, mountain midlines (from the white side), collapsed by one drag. */
async function preliminaryBase(page: Page): Promise<void> {
  // Precreases: the Crease tool stays for the series.
  await page.locator('#crease-sense').selectOption('valley');
  await drawLine(page, [0, 0], [1, 1]);
  await drawLine(page, [1, 0], [0, 1]);
  await page.locator('#crease-sense').selectOption('mountain');
  await drawLine(page, [0.5, 0], [0.5, 1]);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await page.locator('#crease-sense').selectOption('plain');
  await page.locator('#fold-kind').selectOption('collapse');
  await page.keyboard.press('f');
  await foldOnto(page, [0.95, 0.9], [0.1, 0.05]);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)!.kind).toBe('collapse');
  await page.locator('#fold-kind').selectOption('fold');
}

/** The vertices of the preliminary base that the table's screen fit may use. */
const baseVertices: Point2[] = [[0, 0], [0.5, 0.5], [0.5, 0], [0, 0.5], [1, 0.5], [0.5, 1]];

/** Where a point of the table (z = 0) is on screen, fitted to three of the `candidates` vertices as far from a line as can be. */
async function screenOfTable(page: Page, point: Point2, candidates: Point2[] = baseVertices): Promise<[number, number]> {
  const places = await Promise.all(candidates.map((v) => whereIs(page, v)));
  const area = ([i, j, k]: number[]) => {
    const [a, b, c] = [places[i!]!, places[j!]!, places[k!]!];
    return Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  };
  const triples = candidates.flatMap((_, i) => candidates.flatMap((_, j) => candidates.map((_, k) => [i, j, k]))).filter(([i, j, k]) => i! < j! && j! < k!);
  const best = triples.reduce((x, y) => (area(y) > area(x) ? y : x));
  const screen = await Promise.all(best.map((i) => screenOf(page, candidates[i]!)));
  return affineFit(best.map((i) => places[i]!), screen)(point);
}

/** A fold line drawn with the Crease tool between two table points, each end a few pixels off so that snapping brings it back. */
async function drawTableLine(page: Page, from: Point2, to: Point2): Promise<void> {
  await page.keyboard.press('c');
  const a = await screenOfTable(page, from);
  const b = await screenOfTable(page, to);
  await page.mouse.move(a[0] + 4, a[1] - 3);
  await page.mouse.down();
  await page.mouse.move((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, { steps: 4 });
  await page.mouse.move(b[0] + 3, b[1] + 4, { steps: 4 });
  await page.mouse.up();
  await settle(page);
}

/** With the Fold tool making a compound fold: a press at the table point `press`, a straight drag to `onto`, previewed, let go. */
async function compoundDrag(page: Page, press: Point2, onto: Point2, candidates: Point2[] = baseVertices): Promise<void> {
  const from = await screenOfTable(page, press, candidates);
  const to = await screenOfTable(page, onto, candidates);
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps: 16 });
  await expect.poll(() => page.evaluate(() => window.tsuru.tool().state)).toBe('fold.compounding');
  await page.mouse.up();
  await settle(page);
}

/**
 * Where a table point goes when the petal-folded base turns over: half a turn
 * about the vertical line through the middle of the model (from x = 0 to the
 * petal's tip at x = ½ + K).
 */
const mirrored = ([x, y]: Point2): [number, number] => [0.5 + K - x, y];

test('petal folds by one drag each: the front flap lifts and its sides fold in, flat; turned over, the back one: the bird base', async ({ page }) => {
  const log = await openTsuru(page);
  await preliminaryBase(page);
  // The kite creases: from the bottom corner, each snapped to the bisector of the angle between the
  // base's side and its centre line, ending on the side; then the line across their ends.
  await drawTableLine(page, [0, 0], [K, 0.5]);
  await drawTableLine(page, [0, 0], [0.5, K]);
  await drawTableLine(page, [K, 0.5], [0.5, K]);
  // Each line cut every layer under it: four, four and eight.
  expect((await page.evaluate(() => window.tsuru.state())).faces).toBe(24);
  const kite = (await page.evaluate(() => window.tsuru.ops())).at(-3)!;
  expect(kite.kind).toBe('crease');
  // Snapped to the bisector: the crease ends on the side at K from the corner of the base.
  const ends = kite.kind === 'crease' ? kite.segments : [];
  expect(Math.min(...[0, 1].map((k) => Math.hypot(ends[2 + 4 * k]! - K, ends[3 + 4 * k]! - 0.5)), 1)).toBeLessThan(1e-4);

  await page.locator('#fold-kind').selectOption('petal');
  // The front flap's bottom corner pressed, dragged straight up to where it lands: its mirror across the line.
  const press: Point2 = [0.1, 0.12];
  const line = 0.5 + K;
  const shift = line - press[0] - press[1];
  const landing: Point2 = [press[0] + shift, press[1] + shift];
  await compoundDrag(page, press, landing);
  const op = (await page.evaluate(() => window.tsuru.ops())).at(-1)!;
  expect(op).toMatchObject({ kind: 'compoundFold', fold: 'petal' });
  await expect(page.locator('#steps')).toContainText('Petal fold');
  // One corner of the sheet (the front flap's) has gone up to the top of the long diamond; the others stay.
  const corners = await Promise.all(([[0, 0], [1, 0], [1, 1], [0, 1]] as const).map((c) => whereIs(page, c)));
  expect(corners.filter((c) => distance(c, [line, line, 0]) < 1e-4)).toHaveLength(1);
  expect(corners.filter((c) => distance(c, [0, 0, 0]) < 1e-6)).toHaveLength(3);
  // The base's side corners of the front flap meet in the middle of the line.
  const sides = await Promise.all(([[0.5, 0], [1, 0.5], [0.5, 1], [0, 0.5]] as const).map((c) => whereIs(page, c)));
  expect(sides.filter((c) => distance(c, [line / 2, line / 2, 0]) < 1e-4)).toHaveLength(2);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-5)).toBe(true);
  // The long diamond: the base (a quarter of the sheet) and two triangles up to the flap's tip.
  expect(footprintArea(file)).toBeCloseTo(0.25 + 2 * 0.5 * 0.5 * K, 4);
  // Turned over, the same drag on the other side: the bird base.
  await page.locator('#turn-over').click();
  await settle(page);
  await compoundDrag(page, mirrored(press), mirrored(landing));
  expect((await page.evaluate(() => window.tsuru.ops())).map((o) => o.kind).slice(-3)).toEqual(['compoundFold', 'turnOver', 'compoundFold']);
  const birdCorners = await Promise.all(([[0, 0], [1, 0], [1, 1], [0, 1]] as const).map((c) => whereIs(page, c)));
  const top = mirrored([line, line]);
  expect(birdCorners.filter((c) => distance(c, [top[0], top[1], 0]) < 1e-4)).toHaveLength(2);
  expect(birdCorners.filter((c) => distance(c, [...mirrored([0, 0]), 0]) < 1e-4)).toHaveLength(2);
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
  await page.keyboard.press('Control+z');
  await settle(page);
  await page.keyboard.press('Control+z');
  await settle(page);
  // Undo: the base again.
  await page.keyboard.press('Control+z');
  await settle(page);
  expect(distance(await whereIs(page, [1, 1]), [0, 0, 0]) + distance(await whereIs(page, [0, 0]), [0, 0, 0])).toBeLessThan(1e-6);
  expect(log.errors).toEqual([]);
});

test('an open sink of the square base\'s closed point by one drag: the point turns inside out between the layers, flat', async ({ page }) => {
  const log = await openTsuru(page);
  await preliminaryBase(page);
  // A line across the closed point (the sheet's centre, at the top of the base), through every layer:
  // between the middles of the base's upper sides, where the line's ends snap.
  const at = 0.75;
  await drawTableLine(page, [at - 0.5, 0.5], [0.5, at - 0.5]);
  await page.locator('#fold-kind').selectOption('openSink');
  // The point pressed near its tip and pushed straight down across the line to where its tip goes.
  await compoundDrag(page, [0.45, 0.41], [at - 0.41, at - 0.45]);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'compoundFold', fold: 'openSink' });
  await expect(page.locator('#steps')).toContainText('Open sink');
  // The centre of the sheet is now inside, at its mirror across the line; the corners stay; flat.
  expect(distance(await whereIs(page, [0.5, 0.5]), [at - 0.5, at - 0.5, 0])).toBeLessThan(1e-4);
  for (const corner of [[0, 0], [1, 0], [1, 1], [0, 1]] as const) expect(distance(await whereIs(page, corner), [0, 0, 0])).toBeLessThan(1e-6);
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
  // Sunk, not folded over: the base's outline is all there is to see (a square of side ½, cut at the line).
  expect(footprintArea(await page.evaluate(() => window.tsuru.exportFold()))).toBeCloseTo(0.25 - 0.5 * (1 - at) ** 2, 4);
  await page.keyboard.press('Control+z');
  await settle(page);
  expect(distance(await whereIs(page, [0.5, 0.5]), [0.5, 0.5, 0])).toBeLessThan(1e-6);
  expect(log.errors).toEqual([]);
});

test('squash folds by one drag each from the folded triangle, the second from an orbited view: the preliminary base', async ({ page }) => {
  const log = await openTsuru(page);
  // The square folded in half along a diagonal (the corner (1, 1) onto (0, 0)), then in half again
  // (the corner (1, 0) onto (0, 1)), as a person folds them: a triangle of four layers where x < y, x + y < 1.
  await drawLine(page, [1, 0], [0, 1]);
  await page.keyboard.press('f');
  await foldOnto(page, [0.9, 0.9], [0.1, 0.1]);
  await page.keyboard.press('c');
  await drawLine(page, [0, 0], [0.5, 0.5]);
  await page.keyboard.press('f');
  await foldOnto(page, [0.7, 0.1], [0.1, 0.7]);
  expect(distance(await whereIs(page, [1, 0]), [0, 1, 0])).toBeLessThan(1e-6);
  expect(footprintArea(await page.evaluate(() => window.tsuru.exportFold()))).toBeCloseTo(0.25, 4);
  const folded = (await page.evaluate(() => window.tsuru.ops())).length;

  await page.locator('#fold-kind').selectOption('squash');
  // The top flap pressed near its hinge (the diagonal y = x) and dragged straight across it to where that
  // point of the flap lands: its mirror across the hinge.
  const triangle: Point2[] = [[0, 0], [1, 0], [0.5, 0.5]];
  await compoundDrag(page, [0.1, 0.3], [0.3, 0.1], triangle);
  const ops = (await page.evaluate(() => window.tsuru.ops())).slice(folded);
  // Two steps: the squash lines in the flap's two layers, then the squash fold.
  expect(ops.map((op) => op.kind)).toEqual(['crease', 'compoundFold']);
  expect(ops[0]!.kind === 'crease' && ops[0]!.segments.length / 4).toBe(2);
  expect(ops[1]).toMatchObject({ fold: 'squash' });
  await expect(page.locator('#steps')).toContainText('Squash fold');
  // Half a preliminary base: the flap opened into a square beside the triangle's other half, its spine on the hinge.
  expect(distance(await whereIs(page, [1, 0]), [0, 0, 0])).toBeLessThan(1e-5);
  expect(distance(await whereIs(page, [0.5, 0]), [0.5, 0, 0])).toBeLessThan(1e-5);
  expect(distance(await whereIs(page, [1, 0.5]), [0, 0.5, 0])).toBeLessThan(1e-5);
  let file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-5)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.375, 4);

  // Turned over, and the view orbited with the right button as a person turns the paper to look at it.
  await page.locator('#turn-over').click();
  await settle(page);
  const centre = await screenOf(page, [0.5, 0.5]);
  await page.mouse.move(centre[0], centre[1]);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(centre[0] + 80, centre[1] - 60, { steps: 6 });
  await page.mouse.up({ button: 'right' });
  // Turned over about x = ¼: the other flap on top, its hinge on x + y = ½; the same drag across it.
  const turned: Point2[] = [[0, 0], [0.5, 0.5], [0.5, 0], [0, 1]];
  await compoundDrag(page, [0.4, 0.3], [0.2, 0.1], turned);
  expect((await page.evaluate(() => window.tsuru.ops())).slice(folded + 2).map((op) => op.kind)).toEqual(['turnOver', 'crease', 'compoundFold']);
  // The preliminary base: the four corners together, the centre and the edges' middles round a square of side ½.
  const corner = await whereIs(page, [0, 0]);
  for (const c of [[1, 0], [1, 1], [0, 1]] as const) expect(distance(await whereIs(page, c), corner)).toBeLessThan(1e-5);
  expect(distance(await whereIs(page, [0.5, 0.5]), corner)).toBeCloseTo(Math.SQRT1_2, 5);
  for (const side of [[0.5, 0], [1, 0.5], [0.5, 1], [0, 0.5]] as const) expect(distance(await whereIs(page, side), corner)).toBeCloseTo(0.5, 5);
  file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-5)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.25, 4);
  // Undone, the second squash goes (its lines stay a step of their own).
  await page.keyboard.press('Control+z');
  await settle(page);
  expect(footprintArea(await page.evaluate(() => window.tsuru.exportFold()))).toBeCloseTo(0.375, 4);
  expect(log.errors).toEqual([]);
});

test('a rabbit ear of the half square by one drag: its legs onto the diagonal, the ear laid flat', async ({ page }) => {
  const log = await openTsuru(page);
  // The square folded in half along the diagonal from (1, 0) to (0, 1): the corner (1, 1) onto the origin.
  await drawLine(page, [1, 0], [0, 1]);
  await page.keyboard.press('f');
  await foldOnto(page, [0.9, 0.9], [0.1, 0.1]);
  const folded = (await page.evaluate(() => window.tsuru.ops())).length;
  await page.locator('#fold-kind').selectOption('rabbitEar');
  // Pressed beside the leg along y = 0, dragged straight to where that point lands: its mirror across the
  // line halving the angle at (1, 0), from there to the incentre (R, R).
  const R = (2 - Math.SQRT2) / 2;
  const press: Point2 = [0.5, 0.05];
  const along = [R - 1, R].map((x) => x / Math.hypot(R - 1, R)) as [number, number];
  const t = (press[0] - 1) * along[0] + press[1] * along[1];
  const onto: Point2 = [2 * (1 + t * along[0]) - press[0], 2 * (t * along[1]) - press[1]];
  await compoundDrag(page, press, onto, [[0, 0], [1, 0], [0, 1]]);
  const ops = (await page.evaluate(() => window.tsuru.ops())).slice(folded);
  // Two steps: its lines through both layers (the spine and the two halving lines, four faces each), the fold.
  expect(ops.map((op) => op.kind)).toEqual(['crease', 'compoundFold']);
  expect(ops[0]!.kind === 'crease' && ops[0]!.segments.length / 4).toBe(6);
  expect(ops[1]).toMatchObject({ fold: 'rabbitEar' });
  await expect(page.locator('#steps')).toContainText('Rabbit-ear fold');
  // The right angle's corners (both layers) at the ear's tip, on the diagonal at 1 from (1, 0); the corner
  // (0, 1) folded onto (1, 0); flat, the outline the triangle (1, 0), the tip, the incentre.
  const tip = [1 - Math.SQRT1_2, Math.SQRT1_2, 0];
  expect(distance(await whereIs(page, [0, 0]), tip)).toBeLessThan(1e-5);
  expect(distance(await whereIs(page, [1, 1]), tip)).toBeLessThan(1e-5);
  expect(distance(await whereIs(page, [0, 1]), [1, 0, 0])).toBeLessThan(1e-5);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-5)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(R / 2, 4);
  // Undone: the half square again, its lines kept (a step of their own).
  await page.keyboard.press('Control+z');
  await settle(page);
  expect(distance(await whereIs(page, [0, 1]), [0, 1, 0])).toBeLessThan(1e-6);
  expect(footprintArea(await page.evaluate(() => window.tsuru.exportFold()))).toBeCloseTo(0.5, 4);
  expect((await page.evaluate(() => window.tsuru.ops())).slice(folded).map((op) => op.kind)).toEqual(['crease']);
  expect(log.errors).toEqual([]);
});
