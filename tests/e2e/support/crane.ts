// The traditional crane (折鶴) folded by mouse, one function per step of its
// standard diagram (../../../docs or /work/shared/docs/crane.md): each makes
// the gestures a person makes (real mouse events at `screenOf` positions,
// toolbar choices, keys), asserts the geometry as it goes, and counts its
// gestures, so that the crane scenario, a bench and the gallery generator
// can replay it.

import { expect, type Page } from '@playwright/test';
import { drawLine, footprintArea, foldOnto, isFlat, screenOf, settle, whereIs } from './folding';
import type { FoldFile } from '../../../web/fold-export';

type Point2 = readonly [number, number];

const distance = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, (p[2] ?? 0) - (q[2] ?? 0));

/** Gestures made so far by the functions of this module, per step: every press–drag–release, toolbar choice and key. */
export const gestures = new Map<string, number>();
let step = 'unnamed';
const count = (n = 1) => gestures.set(step, (gestures.get(step) ?? 0) + n);
function begin(name: string): void {
  step = name;
  gestures.set(step, 0);
}

/** Crane steps 1–3: the diagonals valley-creased, turned over, the midlines valley-creased, turned back, and collapsed into the preliminary base by one drag. */
export async function precreaseAndCollapse(page: Page): Promise<void> {
  begin('1-3 precrease and collapse');
  await page.locator('#crease-sense').selectOption('valley');
  count();
  await drawLine(page, [0, 0], [1, 1]);
  count();
  await page.keyboard.press('c');
  await drawLine(page, [1, 0], [0, 1]);
  count(2);
  await page.locator('#turn-over').click();
  await settle(page);
  count();
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 0], [0.5, 1]);
  await page.keyboard.press('c');
  await drawLine(page, [0, 0.5], [1, 0.5]);
  count(4);
  await page.locator('#turn-over').click();
  await settle(page);
  count();
  expect((await page.evaluate(() => window.tsuru.state())).faces).toBe(8);
  await page.locator('#fold-kind').selectOption('collapse');
  await foldOnto(page, [0.95, 0.9], [0.1, 0.05]);
  count(2);
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)!.kind).toBe('collapse');
  for (const corner of [[0, 0], [1, 0], [1, 1], [0, 1]] as const) {
    expect(distance(await whereIs(page, corner), [0, 0, 0])).toBeLessThan(1e-6);
  }
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.25, 6);
}

/**
 * The view of the table (world xy, the model lying flat at z = 0) on screen:
 * seen from above, the plane maps to the screen affinely, fitted to three
 * crease-pattern vertices (`still`), each where it lies now. Holds while the
 * camera and the paper's still part stay as they are.
 */
export async function tableView(page: Page, still: readonly Point2[]): Promise<(world: readonly number[]) => [number, number]> {
  const [p, q, r] = (await Promise.all(still.map((s) => screenOf(page, s)))) as [[number, number], [number, number], [number, number]];
  const [a, b, c] = (await Promise.all(still.map((s) => whereIsNear(page, s)))) as [number, number, number][];
  const [ux, uy, vx, vy] = [b[0]! - a[0]!, b[1]! - a[1]!, c[0]! - a[0]!, c[1]! - a[1]!];
  const det = ux * vy - uy * vx;
  expect(Math.abs(det), 'three still points not on one line').toBeGreaterThan(1e-3);
  return (world) => {
    // world = a + s (b − a) + t (c − a), then s and t mapped to the screen.
    const [dx, dy] = [world[0]! - a[0]!, world[1]! - a[1]!];
    const s = (dx * vy - dy * vx) / det;
    const t = (ux * dy - uy * dx) / det;
    return [p[0] + s * (q[0] - p[0]) + t * (r[0] - p[0]), p[1] + s * (q[1] - p[1]) + t * (r[1] - p[1])];
  };
}

/** The guide labels shown now ("corner", "1/2 angle", …), the line's start first. */
async function guideLabels(page: Page): Promise<string[]> {
  return page.locator('text.guide-label:not(.hidden)').allTextContents();
}

/**
 * Draws a fold line with the Crease tool from the screen point `from` to
 * `to`, as a hand does (pressed there, dragged, released), after checking
 * that the snapping shows the guides `labels` (start, end; a pattern where
 * either of two snaps lands on the same point) just before the release. One
 * gesture.
 */
export async function creaseSnapped(page: Page, from: readonly [number, number], to: readonly [number, number], labels: readonly (string | RegExp)[]): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move((from[0] + to[0]) / 2, (from[1] + to[1]) / 2, { steps: 4 });
  await page.mouse.move(to[0], to[1], { steps: 4 });
  await expect.poll(() => guideLabels(page)).toEqual(labels.map((l) => (typeof l === 'string' ? l : expect.stringMatching(l))));
  await page.mouse.up();
  await settle(page);
}

/** Presses the screen point `from` with the Fold tool, drags straight to `to`, lets go; the angle it snapped to (±180 flat). One gesture. */
export async function dragFold(page: Page, from: readonly [number, number], to: readonly [number, number]): Promise<number | null> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps: 12 });
  try {
    await expect.poll(() => page.evaluate(() => window.tsuru.tool().state), { timeout: 20_000 }).toMatch(/^fold\.(rotating|compounding)$/);
  } catch (e) {
    console.log('DEBUG', JSON.stringify(await page.evaluate(() => window.tsuru.tool())), JSON.stringify(await page.evaluate(() => window.tsuru.state())));
    console.log('DEBUG link', await page.evaluate(() => window.tsuru.shareLink()));
    console.log('DEBUG', JSON.stringify({ from, to }));
    throw e;
  }
  const snapped = await page.evaluate(() => window.tsuru.tool().disc?.snappedTo ?? null);
  await page.mouse.up();
  await settle(page);
  return snapped;
}

/** The mirror image of a world point across the line through `a` and `b` (xy). */
export function mirror(p: Point2, a: Point2, b: Point2): [number, number] {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const length = Math.hypot(dx, dy);
  const [ux, uy] = [dx / length, dy / length];
  const along = (p[0] - a[0]) * ux + (p[1] - a[1]) * uy;
  const foot = [a[0] + along * ux, a[1] + along * uy];
  return [2 * foot[0]! - p[0], 2 * foot[1]! - p[1]];
}

const TAN_22_5 = Math.tan(Math.PI / 8);
const lerp = (p: readonly number[], q: readonly number[], t: number): [number, number] => [p[0]! + (q[0]! - p[0]!) * t, p[1]! + (q[1]! - p[1]!) * t];
const xy = (p: readonly number[]): [number, number] => [p[0]!, p[1]!];

/** How far a world point lies from the line through `a` and `b` (xy), and off the table (z). */
function offLine(p: readonly number[], a: readonly number[], b: readonly number[]): number {
  const [dx, dy] = [b[0]! - a[0]!, b[1]! - a[1]!];
  return Math.hypot(((p[0]! - a[0]!) * dy - (p[1]! - a[1]!) * dx) / Math.hypot(dx, dy), p[2] ?? 0);
}

/**
 * A preliminary base as it lies: the open corner (where the four corners of
 * the sheet are), the closed point (the sheet's centre), the front quarter
 * (the corner of the sheet whose quarter lies on top), and its two side
 * corners (the midpoints of the sheet's edges beside that corner), each
 * with its crease-pattern point and world position.
 */
interface PreliminaryBase {
  open: [number, number, number];
  top: [number, number, number];
  corner: Point2;
  sides: [{ cp: Point2; world: [number, number, number] }, { cp: Point2; world: [number, number, number] }];
  /** Three crease-pattern vertices to fit the view of the table to (see tableView), while the base is as made. */
  still: Point2[];
}

async function preliminaryBase(page: Page): Promise<PreliminaryBase> {
  const open = await whereIs(page, [0, 0]);
  const top = await whereIs(page, [0.5, 0.5]);
  for (const corner of [[1, 0], [1, 1], [0, 1]] as const) expect(distance(await whereIs(page, corner), open)).toBeLessThan(1e-6);
  // What is seen at the middle of the base: a point of the front quarter.
  const [mx, my] = lerp(open, top, 0.5);
  const midpoints = [[0.5, 0], [1, 0.5], [0.5, 1], [0, 0.5]] as const;
  const still = [[0, 0], [0.5, 0.5], midpoints[0]] as Point2[];
  const seen = (await tableView(page, still))([mx, my]);
  const hit = await page.evaluate(([x, y]) => window.tsuru.pickAt(x, y), seen);
  expect(hit).not.toBeNull();
  const corner: Point2 = [Math.round(hit!.creasePattern[0]), Math.round(hit!.creasePattern[1])];
  const sideCps: Point2[] = [[corner[0], 0.5], [0.5, corner[1]]];
  const sides = (await Promise.all(sideCps.map(async (cp) => ({ cp, world: await whereIs(page, cp) })))) as PreliminaryBase['sides'];
  return { open, top, corner, sides, still };
}

/**
 * Crane step 4 on the front flaps of a preliminary base: the lower edges of
 * the top layer folded to the centre line (kite folds), the top triangle
 * folded down over them, and the three unfolded; each line drawn with the
 * Crease tool snapping as the diagram says (the angle's bisector at the open
 * corner, then corner to corner), each fold a drag of the flap straight onto
 * where it lands, each unfold a drag back. The creases remember their sense.
 */
export async function kiteFoldsAndUnfold(page: Page, side: 'front'): Promise<void> {
  expect(side).toBe('front');
  begin('4 kite folds and unfold');
  const base = await preliminaryBase(page);
  const { open, top, still } = base;
  // Plain creases from here on: a fold and its unfolding give each its sense, in the layers it folds.
  await page.locator('#crease-sense').selectOption('plain');
  await page.locator('#fold-kind').selectOption('fold');
  count(2);
  const view = await tableView(page, still);
  const screen = async (world: readonly number[]) => view(world);
  // The two kite lines: from the open corner to the sides, the bisectors of the angles between the edges and the centre line.
  const kiteEnds = base.sides.map((s) => lerp(s.world, top, TAN_22_5));
  const folded: { press: [number, number]; landing: [number, number]; line: [[number, number], [number, number]] }[] = [];
  for (const [i, s] of base.sides.entries()) {
    const end = kiteEnds[i]!;
    await page.keyboard.press('c');
    await creaseSnapped(page, await screenOf(page, base.corner), await screen(end), ['corner', '1/2 angle']);
    count(2);
    // The flap taken near its side corner, dragged straight to where that point lands.
    const press = lerp(lerp(open, s.world, 0.9), top, 0.05);
    const landing = mirror(press, xy(open), end);
    expect(Math.abs((await dragFold(page, await screen(press), await screen(landing)))!)).toBe(180);
    count();
    expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'hingeFold', angle: 18000 });
    // The raw edge (open corner to side corner, in both layers of the flap) lies on the centre line.
    expect(offLine(await whereIs(page, s.cp), open, top)).toBeLessThan(1e-5);
    expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-6)).toBe(true);
    folded.push({ press, landing, line: [xy(open), end] });
  }
  // The top triangle down over them: the line between the kite lines' ends.
  await page.keyboard.press('c');
  await creaseSnapped(page, await screen(kiteEnds[0]!), await screen(kiteEnds[1]!), ['corner', 'corner']);
  count(2);
  const press = lerp(top, open, 0.06);
  const landing = mirror(press, kiteEnds[0]!, kiteEnds[1]!);
  expect(Math.abs((await dragFold(page, await screen(press), await screen(landing)))!)).toBe(180);
  count();
  expect(distance(await whereIs(page, [0.5, 0.5]), [...mirror(xy(top), kiteEnds[0]!, kiteEnds[1]!), 0])).toBeLessThan(1e-5);
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-6)).toBe(true);
  folded.push({ press, landing, line: [kiteEnds[0]!, kiteEnds[1]!] });
  // Unfolded, last first: each flap taken where it lies now and dragged back to where it was.
  for (const fold of folded.reverse()) {
    expect(Math.abs((await dragFold(page, await screen(fold.landing), await screen(fold.press)))!)).toBe(180);
    count();
    expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-6)).toBe(true);
  }
  // The preliminary base again, every point where it was.
  expect(distance(await whereIs(page, [0.5, 0.5]), top)).toBeLessThan(1e-6);
  for (const s of base.sides) expect(distance(await whereIs(page, s.cp), s.world)).toBeLessThan(1e-6);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(0.25, 6);
  // The three creases of the front layer remember the valley folds they were: flat, and valley.
  const cpKiteEnds = base.sides.map((s) => lerp(s.cp, [0.5, 0.5], TAN_22_5));
  for (const [a, b] of [[base.corner, cpKiteEnds[0]!], [base.corner, cpKiteEnds[1]!], [cpKiteEnds[0]!, cpKiteEnds[1]!]] as const) {
    const creases = creasesAlong(file, a, b);
    expect(creases.length, `creases from ${a.join(', ')} to ${b.join(', ')}`).toBeGreaterThan(0);
    for (const crease of creases) expect(crease).toEqual({ assignment: 'V', angle: expect.closeTo(0, 6) });
  }
}

/** The exported crease-pattern edges lying on the crease-pattern segment a–b: their assignment and fold angle. */
export function creasesAlong(file: FoldFile, a: Point2, b: Point2): { assignment: string; angle: number }[] {
  const coords = file.vertices_coords!;
  const on = (p: readonly number[]) => {
    const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
    const t = ((p[0]! - a[0]) * dx + (p[1]! - a[1]) * dy) / (dx * dx + dy * dy);
    return t > -1e-6 && t < 1 + 1e-6 && Math.abs((p[0]! - a[0]) * dy - (p[1]! - a[1]) * dx) / Math.hypot(dx, dy) < 1e-5;
  };
  return file.edges_vertices!
    .map((edge, e) => ({ edge, e }))
    .filter(({ edge }) => on(coords[edge[0]!]!) && on(coords[edge[1]!]!))
    .map(({ e }) => ({ assignment: file.edges_assignment![e]!, angle: file.edges_foldAngle![e]! }));
}

/** Where the vertex nearest the crease-pattern point (within 1e-5: a point of a line drawn by hand, on the 2⁻²⁰ grid) lies now. */
export async function whereIsNear(page: Page, point: Point2): Promise<[number, number, number]> {
  const file = await page.evaluate(() => window.tsuru.exportFold());
  const d = file.vertices_coords!.map((c) => Math.hypot(c[0]! - point[0], c[1]! - point[1]));
  const v = d.indexOf(Math.min(...d));
  expect(d[v], `a vertex near ${point.join(', ')}`).toBeLessThan(1e-5);
  return file.file_frames[0]!.vertices_coords![v] as [number, number, number];
}

/** Where the ray from `origin` along the bisector of the angle between the directions to `a` and `b` meets the segment p–q (xy). */
function bisectorMeets(origin: readonly number[], a: readonly number[], b: readonly number[], p: readonly number[], q: readonly number[]): [number, number] {
  const unit = (v: readonly number[]) => {
    const l = Math.hypot(v[0]! - origin[0]!, v[1]! - origin[1]!);
    return [(v[0]! - origin[0]!) / l, (v[1]! - origin[1]!) / l];
  };
  const [ua, ub] = [unit(a), unit(b)];
  const d = [ua[0]! + ub[0]!, ua[1]! + ub[1]!];
  const e = [q[0]! - p[0]!, q[1]! - p[1]!];
  const w = [p[0]! - origin[0]!, p[1]! - origin[1]!];
  // origin + r d = p + s e
  const det = d[0]! * -e[1]! - d[1]! * -e[0]!;
  const r = (w[0]! * -e[1]! - w[1]! * -e[0]!) / det;
  return [origin[0]! + r * d[0]!, origin[1]! + r * d[1]!];
}

/** The world positions of every vertex of the folded form, from an export. */
async function foldedVertices(page: Page): Promise<number[][]> {
  const file = await page.evaluate(() => window.tsuru.exportFold());
  return file.file_frames[0]!.vertices_coords!;
}

/**
 * Crane step 7 on one side of the bird base opened from a link: the lower
 * edges of the top layer (both sides of the lower half) folded to the
 * centre line, each line drawn from the bottom point along the bisector the
 * Crease tool offers there, across every layer to the diamond's upper edge, and the
 * flap dragged straight onto where it lands; behind, after turning the model
 * over, the same folds on the lines already there. `bottom`, `top`: crease-pattern
 * points at the lower and upper points of the diamond; `sides`: at its side
 * corners.
 */
export async function narrowLegs(page: Page, bird: { bottom: Point2; top: Point2; sides: [Point2, Point2] }, side: 'front' | 'back'): Promise<void> {
  begin(`7 narrow the legs (${side})`);
  if (side === 'back') await turnOver(page);
  const still = [bird.bottom, bird.top, bird.sides[0]];
  const view = await tableView(page, still);
  const [open, top] = [await whereIs(page, bird.bottom), await whereIs(page, bird.top)];
  // The side corners: on either side of the centre line, the point of the model furthest from it (the front's
  // narrowed, the back layers' are where they were; the sides' own vertices may have moved onto the line).
  const vertices = await foldedVertices(page);
  const across = (p: readonly number[]) => ((p[0]! - open[0]) * (top[1] - open[1]) - (p[1]! - open[1]) * (top[0] - open[0])) / distance(open, top);
  const corners = [1, -1].map((sign) => vertices.reduce((best, p) => (sign * across(p) > sign * across(best) ? p : best)));
  for (const [i, corner] of corners.entries()) {
    // The line goes on across the hidden layers to the diamond's upper edge: stopped at the line between the
    // side corners, it would leave the flap joined round its end (to the petal's inner layers beyond it).
    const end = bisectorMeets(open, corner, top, corner, top);
    if (side === 'front') {
      // The line may end where an earlier one through the hidden layers left a vertex: a corner there, or the bisector.
      await page.keyboard.press('c');
      await creaseSnapped(page, await screenOf(page, bird.bottom), view(end), ['corner', /^(1\/2 angle|corner)$/]);
      count(2);
    } else if ((await page.evaluate(() => window.tsuru.tool().active)) !== 'fold') {
      // Behind, the lines are there already: the front's went through every layer.
      await page.keyboard.press('f');
      count();
    }
    const middle = lerp(corners[0]!, corners[1]!, 0.5);
    const press = lerp(lerp(open, corner, 0.85), middle, 0.04);
    const landing = mirror(press, xy(open), end);
    const before = await foldedVertices(page);
    expect(Math.abs((await dragFold(page, view(press), view(landing)))!), `narrowing fold ${i + 1} (${side}) lands flat`).toBe(180);
    count();
    const after = await foldedVertices(page);
    // The lower edge lies on the centre line: every vertex that was at the side corner and moved.
    const moved = before.map((p, v) => ({ p, q: after[v]! })).filter(({ p, q }) => distance(p, corner) < 1e-6 && distance(p, q) > 1e-3);
    expect(moved.length, 'the side corner of the flap moved').toBeGreaterThan(0);
    for (const { q } of moved) expect(offLine(q, open, top)).toBeLessThan(1e-5);
    expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-6)).toBe(true);
  }
}

/** The points of a bird base, as crease-pattern points: the legs' tip, the petals' tip, the side corners. */
export interface BirdBase {
  bottom: Point2;
  top: Point2;
  sides: [Point2, Point2];
}

/** Turns the model over with the toolbar's button, as diagrams do. One gesture. */
export async function turnOver(page: Page): Promise<void> {
  await page.locator('#turn-over').click();
  await settle(page);
  count();
}

/** Crane steps 7–10 from a bird base lying legs down: the legs narrowed front and back, the neck and tail, the head, the wings. */
export async function birdToCrane(page: Page, bird: BirdBase): Promise<void> {
  await narrowLegs(page, bird, 'front');
  await narrowLegs(page, bird, 'back');
}
