// The traditional crane (折鶴) folded by mouse, one function per step of its
// standard diagram (../../../docs or /work/shared/docs/crane.md): each makes
// the gestures a person makes (real mouse events at `screenOf` positions,
// toolbar choices, keys), asserts the geometry as it goes, and counts its
// gestures, so that the crane scenario, a bench and the gallery generator
// can replay it.

import { expect, type Page } from '@playwright/test';
import { affineFit, foldedCoords, footprintArea, isFlat, screenOf, settle, whereIs } from './folding';
import type { FoldFile } from '../../../web/fold-export';

type Point2 = readonly [number, number];

const distance = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, (p[2] ?? 0) - (q[2] ?? 0));

/**
 * The hand: the mouse, or one finger on a touch screen (`useTouch`), through
 * Chromium's own touch input (CDP Input.dispatchTouchEvent, which the page
 * receives as pointer events of type "touch"), as tests/e2e/touch does.
 */
interface Hand {
  move(x: number, y: number, options?: { steps?: number }): Promise<void>;
  down(): Promise<void>;
  up(): Promise<void>;
}
let touchHand: { page: Page; hand: Hand } | null = null;

/** From now on the gestures of this module are made by touch on `page` (taps for the toolbar, one finger for drags). */
export async function useTouch(page: Page): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  let at = { x: 0, y: 0 };
  let touching = false;
  const send = (type: 'touchStart' | 'touchMove' | 'touchEnd') =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x: at.x, y: at.y, id: 1 }] });
  touchHand = {
    page,
    hand: {
      async move(x, y, options) {
        const steps = options?.steps ?? 1;
        const from = at;
        for (let k = 1; k <= steps; k++) {
          at = { x: from.x + ((x - from.x) * k) / steps, y: from.y + ((y - from.y) * k) / steps };
          if (touching) await send('touchMove');
        }
      },
      async down() {
        touching = true;
        await send('touchStart');
      },
      async up() {
        touching = false;
        await send('touchEnd');
      },
    },
  };
}

function hand(page: Page): Hand {
  return touchHand?.page === page ? touchHand.hand : page.mouse;
}

/** A toolbar button: clicked, or tapped on a touch screen. */
async function pressButton(page: Page, selector: string): Promise<void> {
  if (touchHand?.page === page) await page.locator(selector).tap();
  else await page.locator(selector).click();
}

/** The Crease or Fold tool: its key (C, F), or its toolbar button tapped on a touch screen. */
async function chooseTool(page: Page, tool: 'crease' | 'fold'): Promise<void> {
  if (touchHand?.page !== page) {
    await page.keyboard.press(tool[0]!);
    return;
  }
  await page.locator(`#tool-${tool}`).tap();
  expect(await page.evaluate(() => window.tsuru.tool().active), `the ${tool} tool chosen by a tap`).toBe(tool);
}

/** Gestures made so far by the functions of this module, per step: every press–drag–release, toolbar choice and key. */
export const gestures = new Map<string, number>();
let step = 'unnamed';
const count = (n = 1) => gestures.set(step, (gestures.get(step) ?? 0) + n);
function begin(name: string): void {
  step = name;
  gestures.set(step, 0);
}

/** A fold line with the Crease tool between two sheet points, each end a few pixels off so that snapping brings it back (folding.ts's drawLine, by the hand). */
async function lineBetween(page: Page, from: Point2, to: Point2, miss: [number, number] = [4, -3]): Promise<void> {
  const [a, b] = [await screenOf(page, from), await screenOf(page, to)];
  await hand(page).move(a[0] + miss[0], a[1] + miss[1]);
  await hand(page).down();
  await hand(page).move((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, { steps: 4 });
  await hand(page).move(b[0] - miss[1], b[1] + miss[0], { steps: 4 });
  await hand(page).up();
  await settle(page);
}

/** A menu of the toolbar (crease sense, fold kind, layers) set to `value`: one gesture when it changes. */
async function choose(page: Page, menu: '#crease-sense' | '#fold-kind' | '#fold-layers', value: string): Promise<void> {
  if ((await page.locator(menu).inputValue()) === value) return;
  await page.locator(menu).selectOption(value);
  count();
}

/**
 * Crane steps 1–3: the diagonals precreased valley and the midlines
 * mountain (the diagram's valley folds from the other side, without
 * turning the sheet over to make them), one line each, the Crease tool
 * staying for the series; then collapsed into the preliminary base by one
 * drag.
 */
export async function precreaseAndCollapse(page: Page): Promise<void> {
  begin('1-3 precrease and collapse');
  expect(await page.evaluate(() => window.tsuru.tool().active)).toBe('crease');
  await choose(page, '#crease-sense', 'valley');
  await lineBetween(page, [0, 0], [1, 1]);
  await lineBetween(page, [1, 0], [0, 1]);
  count(2);
  await choose(page, '#crease-sense', 'mountain');
  await lineBetween(page, [0.5, 0], [0.5, 1]);
  await lineBetween(page, [0, 0.5], [1, 0.5]);
  count(2);
  expect((await page.evaluate(() => window.tsuru.state())).faces).toBe(8);
  expect((await page.evaluate(() => window.tsuru.ops())).map((op) => op.kind)).toEqual(['precrease', 'precrease', 'precrease', 'precrease']);
  await choose(page, '#fold-kind', 'collapse');
  await useFoldTool(page);
  await dragFold(page, await screenOf(page, [0.95, 0.9]), await screenOf(page, [0.1, 0.05]));
  count();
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
  const screen = await Promise.all(still.map((s) => screenOf(page, s)));
  const world = await Promise.all(still.map((s) => whereIsNear(page, s)));
  return affineFit(world, screen);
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
  await hand(page).move(from[0], from[1]);
  await hand(page).down();
  await hand(page).move((from[0] + to[0]) / 2, (from[1] + to[1]) / 2, { steps: 4 });
  await hand(page).move(to[0], to[1], { steps: 4 });
  await expect.poll(() => guideLabels(page)).toEqual(labels.map((l) => (typeof l === 'string' ? l : expect.stringMatching(l))));
  await hand(page).up();
  await settle(page);
}

/** The Fold tool, by its key when it is not the active one (one gesture then). */
async function useFoldTool(page: Page): Promise<void> {
  if ((await page.evaluate(() => window.tsuru.tool().active)) === 'fold') return;
  await chooseTool(page, 'fold');
  count();
}

/** The messages the page has shown (its notice), oldest first: read from the page's text as a person reads it. */
async function notices(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const w = window as unknown as { craneNotices?: string[] };
    if (!w.craneNotices) {
      const seen: string[] = (w.craneNotices = []);
      for (const element of document.querySelectorAll('[data-tone], #notice, .notice')) {
        new MutationObserver(() => {
          if (element.textContent) seen.push(element.textContent);
        }).observe(element, { childList: true, characterData: true, subtree: true });
      }
    }
    return w.craneNotices;
  });
}

/** Presses the screen point `from` with the Fold tool, drags straight to `to`, lets go; the angle it snapped to (±180 flat). One gesture. */
export async function dragFold(page: Page, from: readonly [number, number], to: readonly [number, number]): Promise<number | null> {
  await notices(page);
  await hand(page).move(from[0], from[1]);
  await hand(page).down();
  await hand(page).move(to[0], to[1], { steps: 12 });
  // A refusal ("cannot lie flat here") shows in the notice and leaves the tool idle: say it.
  await expect
    .poll(async () => {
      const state = await page.evaluate(() => window.tsuru.tool().state);
      if (state === 'fold.idle') {
        // CRANE_DEBUG: the share link of the state the fold was refused in (to replay it in the engine's tests).
        if (process.env['CRANE_DEBUG']) {
          console.log('LINK', await page.evaluate(() => window.tsuru.shareLink()));
          console.log('NOTICES', JSON.stringify(await notices(page)), 'PICK', JSON.stringify(await page.evaluate(([x, y]) => window.tsuru.pickAt(x, y), from)));
        }
        return `idle: ${(await notices(page)).at(-1) ?? ''}`;
      }
      return state;
    }, { timeout: 60_000 })
    .toMatch(/^fold\.(rotating|compounding)$/);
  const snapped = await page.evaluate(() => window.tsuru.tool().disc?.snappedTo ?? null);
  await hand(page).up();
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
  // The open corner: where most of the sheet's corners are (all four, or three once the front is petal-folded).
  const corners = [[0, 0], [1, 0], [1, 1], [0, 1]] as const;
  const at = await Promise.all(corners.map((c) => whereIs(page, c)));
  const together = at.map((p) => at.filter((q) => distance(p, q) < 1e-6).length);
  const openCp = corners[together.indexOf(Math.max(...together))]!;
  const open = at[together.indexOf(Math.max(...together))]!;
  expect(Math.max(...together)).toBeGreaterThanOrEqual(3);
  const top = await whereIs(page, [0.5, 0.5]);
  // What is seen at the middle of the base: a point of the front quarter.
  const [mx, my] = lerp(open, top, 0.5);
  const midpoints = [[0.5, 0], [1, 0.5], [0.5, 1], [0, 0.5]] as const;
  // A midpoint of an edge still at a side corner of the base (furthest from the centre line).
  const off = await Promise.all(midpoints.map(async (m) => offLine(await whereIs(page, m), open, top)));
  const still = [openCp, [0.5, 0.5], midpoints[off.indexOf(Math.max(...off))]!] as Point2[];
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
export async function kiteFoldsAndUnfold(page: Page, side: 'front' | 'back'): Promise<void> {
  begin(`4 kite folds and unfold (${side})`);
  const base = await preliminaryBase(page);
  const footprint = footprintArea(await page.evaluate(() => window.tsuru.exportFold()));
  const { open, top, still } = base;
  // Plain creases from here on: a fold and its unfolding give each its sense, in the layers it folds.
  await choose(page, '#crease-sense', 'plain');
  await choose(page, '#fold-kind', 'fold');
  const view = await tableView(page, still);
  const screen = async (world: readonly number[]) => view(world);
  // The two kite lines: from the open corner to the sides, the bisectors of the angles between the edges and the centre line.
  const kiteEnds = kiteEndsOf(base);
  const folded: { press: [number, number]; landing: [number, number]; line: [[number, number], [number, number]] }[] = [];
  for (const [i, s] of base.sides.entries()) {
    const end = kiteEnds[i]!;
    if (side === 'front') {
      await chooseTool(page, 'crease');
      await creaseSnapped(page, await screenOf(page, base.corner), await screen(end), ['corner', '1/2 angle']);
      count(2);
    } else await useFoldTool(page); // behind, the front's lines went through every layer: plain creases there already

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
  if (side === 'front') {
    await chooseTool(page, 'crease');
    await creaseSnapped(page, await screen(kiteEnds[0]!), await screen(kiteEnds[1]!), ['corner', 'corner']);
    count(2);
  }
  // Off the centre line: a press on a crease could take the face on either side of it.
  const press = lerp(lerp(top, open, 0.08), kiteEnds[0]!, 0.15);
  const landing = mirror(press, kiteEnds[0]!, kiteEnds[1]!);
  expect(Math.abs((await dragFold(page, await screen(press), await screen(landing)))!)).toBe(180);
  count();
  expect(distance(await whereIs(page, [0.5, 0.5]), [...mirror(xy(top), kiteEnds[0]!, kiteEnds[1]!), 0])).toBeLessThan(1e-5);
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-6)).toBe(true);
  folded.push({ press, landing, line: [kiteEnds[0]!, kiteEnds[1]!] });
  // Unfolded, last first: each flap taken where it lies now and dragged back to where it was. Behind, the kite
  // flaps as "this flap only": lifted, they are refused as held by a layer in the way (see the branch's report).
  for (const [k, fold] of folded.reverse().entries()) {
    if (side === 'back' && k === 1) {
      await choose(page, '#fold-layers', 'flap');
    }
    expect(Math.abs((await dragFold(page, await screen(fold.landing), await screen(fold.press)))!)).toBe(180);
    count();
    expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-6)).toBe(true);
  }
  if (side === 'back') {
    await choose(page, '#fold-layers', 'lifted');
  }
  // The preliminary base again, every point where it was.
  // (Behind, over the petal-folded front, the springs leave 2e-6.)
  expect(distance(await whereIs(page, [0.5, 0.5]), top)).toBeLessThan(1e-5);
  for (const s of base.sides) expect(distance(await whereIs(page, s.cp), s.world)).toBeLessThan(1e-5);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  expect(footprintArea(file)).toBeCloseTo(footprint, 6);
  // The three creases of the front layer remember the valley folds they were: flat, and valley.
  for (const [a, b] of petalCreases(base)) {
    const creases = creasesAlong(file, a, b);
    expect(creases.length, `creases from ${a.join(', ')} to ${b.join(', ')}`).toBeGreaterThan(0);
    for (const crease of creases) expect(crease).toEqual({ assignment: 'V', angle: expect.closeTo(0, 6) });
  }
}

/** Where the kite lines of a preliminary base's front flap, as it lies, meet its upper edges (world): the ends of the petal fold's top line. */
function kiteEndsOf(base: PreliminaryBase): [[number, number], [number, number]] {
  const [a, b] = base.sides.map((s) => lerp(s.world, base.top, TAN_22_5));
  return [a!, b!];
}

/** The crease-pattern segments of the front flap's petal creases: the two kite lines from its corner, and the top line between their ends. */
function petalCreases(base: PreliminaryBase): [Point2, Point2][] {
  const [a, b] = base.sides.map((s) => lerp(s.cp, [0.5, 0.5], TAN_22_5));
  return [[base.corner, a!], [base.corner, b!], [a!, b!]];
}

/**
 * Crane steps 4–5 as one gesture: "Petal fold" from the Fold tool's kind
 * menu (left so for the next petal fold), then the front flap's bottom
 * corner pressed and dragged straight up past where the top line goes to
 * where it lands (its mirror image across that line). The flap has no
 * creases of its own, and the petal fold makes the kite lines and the top
 * line itself, where step 4's folds would have put them; behind, the
 * front's lines went through every layer and are there already.
 */
export async function petalFold(page: Page, side: 'front' | 'back'): Promise<void> {
  begin(`4-5 petal fold (${side})`);
  const base = await preliminaryBase(page);
  const view = await tableView(page, base.still);
  const { open, top } = base;
  const line = kiteEndsOf(base);
  const ops = (await page.evaluate(() => window.tsuru.ops())).length;
  await choose(page, '#fold-kind', 'petal');
  const press = lerp(open, top, 0.12);
  const landing = mirror(press, line[0], line[1]);
  await hand(page).move(...view(press));
  await hand(page).down();
  const to = view(landing);
  await hand(page).move(to[0], to[1], { steps: 16 });
  await notices(page);
  await expect
    .poll(async () => {
      const state = await page.evaluate(() => window.tsuru.tool().state);
      return state === 'fold.idle' ? `idle: ${(await notices(page)).at(-1) ?? ''}` : state;
    }, { timeout: 60_000 })
    .toBe('fold.compounding');
  await hand(page).up();
  await settle(page);
  count();
  const made = (await page.evaluate(() => window.tsuru.ops())).slice(ops);
  expect(made.at(-1)).toMatchObject({ kind: 'compoundFold', fold: 'petal' });
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
  // The flap's bottom corner (a corner of the sheet) lands at the diamond's tip: the open corner's mirror image across the line.
  const tip = mirror(xy(open), line[0], line[1]);
  const corners = await Promise.all(([[0, 0], [1, 0], [1, 1], [0, 1]] as const).map((c) => whereIs(page, c)));
  expect(corners.some((p) => distance(p, [...tip, 0]) < 1e-5), `a corner of the sheet at ${tip.join(', ')}`).toBe(true);
  // The creases step 4 would have made, made by the gesture (one fold line before the petal fold, or none
  // when an earlier line through every layer left them), now folded: from the flap's corner to the kite
  // lines' ends, and between those.
  expect(made.map((op) => op.kind)).toEqual(side === 'front' ? ['crease', 'compoundFold'] : ['compoundFold']);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  for (const [a, b] of petalCreases(base)) {
    const creases = creasesAlong(file, a, b);
    expect(creases.length, `creases from ${a.join(', ')} to ${b.join(', ')}`).toBeGreaterThan(0);
    for (const crease of creases) expect(Math.abs(crease.angle), `folded from ${a.join(', ')} to ${b.join(', ')}`).toBeGreaterThan(179);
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
  // Plain folds, about plain lines (each line then folded at once).
  await choose(page, '#fold-kind', 'fold');
  await choose(page, '#crease-sense', 'plain');
  if (side === 'back') await turnOver(page);
  const view = await tableView(page, await stillPoints(page, bird));
  const [open, top] = [await whereIs(page, bird.bottom), await whereIs(page, bird.top)];
  // The side corners: on either side of the centre line, the point of the model furthest from it (the front's
  // narrowed, the back layers' are where they were; the sides' own vertices may have moved onto the line).
  const vertices = await foldedVertices(page);
  const across = (p: readonly number[]) => ((p[0]! - open[0]) * (top[1] - open[1]) - (p[1]! - open[1]) * (top[0] - open[0])) / distance(open, top);
  const corners = [1, -1].map((sign) => vertices.reduce((best, p) => (sign * across(p) > sign * across(best) ? p : best)));
  // The line goes on across the hidden layers to the diamond's upper edge: stopped at the line between the
  // side corners, it would leave the flap joined round its end (to the petal's inner layers beyond it).
  const ends = corners.map((corner) => bisectorMeets(open, corner, top, corner, top));
  if (side === 'front') {
    // Both lines first, while the bird is as the bisectors see it (a folded flap changes the angles at the bottom).
    for (const end of ends) {
      // The line may end where an earlier one through the hidden layers left a vertex: a corner there, or the bisector.
      await chooseTool(page, 'crease');
      await creaseSnapped(page, await screenOf(page, bird.bottom), view(end), ['corner', /^(1\/2 angle|corner)$/]);
      count(2);
    }
  }
  for (const [i, corner] of corners.entries()) {
    const end = ends[i]!;
    await useFoldTool(page); // behind, the lines are there already: the front's went through every layer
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

/**
 * Three crease-pattern vertices of the bird to fit the view of the table to
 * (see tableView): its bottom and top points, and the vertex lying furthest
 * from the centre line now (the side corners at first; the narrowing folds
 * take theirs onto the line).
 */
async function stillPoints(page: Page, bird: BirdBase): Promise<Point2[]> {
  const [open, top] = [await whereIs(page, bird.bottom), await whereIs(page, bird.top)];
  const file = await page.evaluate(() => window.tsuru.exportFold());
  const off = foldedCoords(file).map((p) => offLine(p, open, top));
  const far = file.vertices_coords![off.indexOf(Math.max(...off))]!;
  return [bird.bottom, bird.top, [far[0]!, far[1]!]];
}

/** Turns the model over with the toolbar's button, as diagrams do. One gesture. */
export async function turnOver(page: Page, name?: string): Promise<void> {
  if (name) begin(name);
  await pressButton(page, '#turn-over');
  await settle(page);
  count();
}

/**
 * Crane steps 7–10 from a bird base lying legs down: the legs narrowed front
 * and back, the neck and tail, the head, the wings; `done` is told each
 * step's name once it is made.
 */
export async function birdToCrane(page: Page, bird: BirdBase, done: (step: CraneStep) => Promise<void> = async () => {}): Promise<[Point2, Point2][]> {
  await narrowLegs(page, bird, 'front');
  await done('narrow front');
  await narrowLegs(page, bird, 'back');
  await done('narrow back');
  // The legs' tips leave the bottom point from here on: where it lies now.
  const open = await whereIs(page, bird.bottom);
  await reverseFoldUp(page, bird, open, 1, 'tail');
  await done('tail');
  const neck = await reverseFoldUp(page, bird, open, -1, 'neck');
  await done('neck');
  await reverseFoldHead(page, bird, neck);
  await done('head');
  // Flat before the wings open.
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
  await wings(page, bird, open);
  await done('wings');
  return [];
}

/** The steps birdToCrane makes. */
export type CraneStep = 'narrow front' | 'narrow back' | 'tail' | 'neck' | 'head' | 'wings';

/** The world frame of the bird's body: the bottom point, the unit way up its centre line, and the unit way across (xy). */
function bodyFrame(open: readonly number[], top: readonly number[]): { o: [number, number]; u: [number, number]; v: [number, number]; at: (along: number, out: number) => [number, number] } {
  const length = Math.hypot(top[0]! - open[0]!, top[1]! - open[1]!);
  const u: [number, number] = [(top[0]! - open[0]!) / length, (top[1]! - open[1]!) / length];
  const v: [number, number] = [u[1], -u[0]];
  const o: [number, number] = [open[0]!, open[1]!];
  return { o, u, v, at: (along, out) => [o[0] + along * u[0] + out * v[0], o[1] + along * u[1] + out * v[1]] };
}

const REVERSE_ANGLE = (67.5 * Math.PI) / 180;

/**
 * Crane step 8 on one leg of the narrowed bird base: the line across the
 * leg drawn with the Crease tool from the centre line just below where it
 * meets the line between the side corners, along the quarter of the angle between the leg
 * and that line (through the leg's layers only, past its outer edge), then
 * "Inside reverse fold" and the leg's point dragged straight to where it
 * lands: its mirror image across the line, pointing up and out at 45°.
 * `which`: +1 the leg on one side of the centre line, −1 the other.
 * Returns the line (crease-pattern ends are not known here: world ends).
 */
export async function reverseFoldUp(page: Page, bird: BirdBase, open: readonly number[], which: 1 | -1, name: string): Promise<ReversedPoint> {
  begin(`8 inside-reverse-fold the ${name} up`);
  const view = await tableView(page, await stillPoints(page, bird));
  const top = await whereIs(page, bird.top);
  const body = bodyFrame(open, top);
  // On the centre line just below the line between the side corners (as the gallery's crane: off the vertex
  // there, where the body's layers meet).
  const start = body.at((Math.hypot(top[0] - open[0]!, top[1] - open[1]!) / 2) * 0.96, 0);
  // Down the centre line (−u), turned by the angle towards the leg's side.
  const d: [number, number] = [-Math.cos(REVERSE_ANGLE) * body.u[0] + which * Math.sin(REVERSE_ANGLE) * body.v[0], -Math.cos(REVERSE_ANGLE) * body.u[1] + which * Math.sin(REVERSE_ANGLE) * body.v[1]];
  const end: [number, number] = [start[0] + 0.1 * d[0], start[1] + 0.1 * d[1]];
  const drawn = await lineByEye(page, view, start, end, 'the leg');
  await choose(page, '#fold-kind', 'insideReverse');
  // On the leg's own side of the centre line, near its point (the other leg's point is there too).
  const press = body.at(0.15, which * 0.012);
  expect(Math.abs((await dragFold(page, view(press), view(mirror(press, start, end))))!), `the ${name} reverse-folded flat`).toBe(180);
  count();
  expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'reverseFold', side: 'inside' });
  // The point lands on its mirror image across the line drawn, up and out.
  const tip = mirror(xy(open), drawn[0], drawn[1]);
  const tips = (await foldedVertices(page)).filter((p) => distance(p, [...tip, 0]) < 1e-5);
  expect(tips.length, `the ${name}'s point where the line drawn puts it`).toBeGreaterThan(0);
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
  return { line: drawn, tip };
}

/** A point reverse-folded: the line it turned about (world, on the table) and where its tip lies now. */
export interface ReversedPoint {
  line: [[number, number], [number, number]];
  tip: [number, number];
}

/**
 * A line drawn by eye with the Crease tool, from the world point `start` to
 * `end` on the table (pressed, dragged, released; wherever the snapping puts
 * its ends), creasing `what`; two gestures. Returns the line as made (see
 * `lastLine`).
 */
async function lineByEye(page: Page, view: (world: readonly number[]) => [number, number], start: Point2, end: Point2, what: string): Promise<[[number, number], [number, number]]> {
  const creases = (await page.evaluate(() => window.tsuru.state())).creases;
  await chooseTool(page, 'crease');
  await hand(page).move(...view(start));
  await hand(page).down();
  const to = view(end);
  await hand(page).move(to[0], to[1], { steps: 8 });
  await hand(page).up();
  await settle(page);
  count(2);
  expect((await page.evaluate(() => window.tsuru.state())).creases, `the line creased ${what}`).toBeGreaterThan(creases);
  return lastLine(page, [start, end]);
}

/**
 * The line the Crease tool made last, where it lies on the table (through
 * the world ends of the first segment of the last operation, a crease): the
 * feet on it of the points it was `aimed` from and to. A line drawn by hand
 * runs where the snapping put it, a pixel or so from where it was aimed.
 */
async function lastLine(page: Page, aimed: readonly [Point2, Point2]): Promise<[[number, number], [number, number]]> {
  const op = (await page.evaluate(() => window.tsuru.ops())).at(-1)!;
  if (process.env['CRANE_DEBUG'] && op.kind !== 'crease') console.log('NO LINE', JSON.stringify(await notices(page)), 'LINK', await page.evaluate(() => window.tsuru.shareLink()));
  if (op.kind !== 'crease') throw new Error(`the last operation is a ${op.kind}, not the line`);
  const s = op.segments;
  const [a, b] = [xy(await whereIsNear(page, [s[0]!, s[1]!])), xy(await whereIsNear(page, [s[2]!, s[3]!]))];
  const foot = (p: Point2) => lerp(p, mirror(p, a, b), 0.5);
  return [foot(aimed[0]), foot(aimed[1])];
}

/**
 * Crane step 9: the head, an inside reverse fold of the neck's tip: the
 * line across the neck a sixth of its length below the tip, perpendicular
 * to the neck turned by 22.5°, drawn through the neck's layers, and the tip
 * dragged down to its mirror image.
 */
export async function reverseFoldHead(page: Page, bird: BirdBase, neck: ReversedPoint): Promise<[[number, number], [number, number]]> {
  begin('9 inside-reverse-fold the head');
  const view = await tableView(page, await stillPoints(page, bird));
  const tip = neck.tip;
  const base = lerp(neck.line[0], neck.line[1], 0.5);
  const along = [tip[0] - base[0], tip[1] - base[1]];
  const length = Math.hypot(along[0]!, along[1]!);
  const u = [along[0]! / length, along[1]! / length];
  const turn = Math.PI / 2 + Math.PI / 8;
  const d = [u[0]! * Math.cos(turn) - u[1]! * Math.sin(turn), u[0]! * Math.sin(turn) + u[1]! * Math.cos(turn)];
  const centre = lerp(tip, base, 1 / 6);
  const start: [number, number] = [centre[0] - 0.08 * d[0]!, centre[1] - 0.08 * d[1]!];
  const end: [number, number] = [centre[0] + 0.08 * d[0]!, centre[1] + 0.08 * d[1]!];
  const drawn = await lineByEye(page, view, start, end, 'the neck');
  await choose(page, '#fold-kind', 'insideReverse');
  const press = lerp(tip, base, 0.05);
  expect(Math.abs((await dragFold(page, view(press), view(mirror(press, start, end))))!), 'the head reverse-folded flat').toBe(180);
  count();
  // The tip lands on its mirror image across the line drawn.
  const heads = (await foldedVertices(page)).filter((p) => distance(p, [...mirror(tip, drawn[0], drawn[1]), 0]) < 1e-5);
  expect(heads.length, 'the head\'s tip where the line drawn puts it').toBeGreaterThan(0);
  expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
  return drawn;
}

/**
 * Crane step 10: the wings (the petal flaps) folded down at the body and
 * opened to 90° (a hinge fold let go when the disc reads 90°), the front
 * wing, then, turned over, the back wing. The line is drawn across the body
 * through every layer just above where the neck and tail end inside it
 * (lower, they and the body's top join the wings: both turn together).
 */
export async function wings(page: Page, bird: BirdBase, open: readonly number[]): Promise<[[number, number], [number, number]]> {
  begin('10 wings');
  await choose(page, '#fold-kind', 'fold');
  const view = await tableView(page, await stillPoints(page, bird));
  const top = await whereIs(page, bird.top);
  const body = bodyFrame(open, top);
  const half = Math.hypot(top[0] - open[0]!, top[1] - open[1]!) / 2;
  // The wings' tips: the two corners of the sheet at the top point.
  const corners = [[0, 0], [1, 0], [1, 1], [0, 1]] as const;
  const tips = (await Promise.all(corners.map(async (c) => ({ c, at: await whereIs(page, c) })))).filter(({ at }) => distance(at, top) < 1e-4);
  expect(tips, 'both wings\' tips at the top point').toHaveLength(2);
  // No point of the paper marks the line: across the whole body. On a phone, out further: the snapping radius
  // (10 px) is more of the paper on a small screen, and an end near the neck's edge snapped onto it, tilting
  // the line down to where both wings turn together.
  const reach = touchHand?.page === page ? 0.3 : 0.2;
  const [start, end] = [body.at(half * 1.2, -reach), body.at(half * 1.2, reach)];
  await lineByEye(page, view, start, end, 'the wings');
  // The front wing taken near its tip, dragged straight down the body, across the line.
  await openWing(page, view(body.at(half * 1.8, 0)), view(body.at(half * 0.6, 0)));
  const moved = await Promise.all(tips.map(async ({ c, at }) => distance(await whereIs(page, c), at)));
  expect(moved.filter((d) => d > 0.1), 'one wing opened').toHaveLength(1);
  // The other stays, to the springs' settling of the body between the wings.
  const back = tips[moved.findIndex((d) => d < 5e-3)];
  expect(back, 'the back wing stayed').toBeDefined();
  const front = tips.find((t) => t !== back)!;
  // Behind: turned over, the back wing on top (the line is through it already): its tip taken near the corner,
  // dragged down the body (towards the sheet's centre and on), across the line.
  await turnOver(page);
  const [from, towards] = [await screenOf(page, lerp(back!.c, [0.5, 0.5], 0.1)), await screenOf(page, [0.5, 0.5])];
  const [backTip, frontTip] = [await whereIs(page, back!.c), await whereIs(page, front.c)];
  await openWing(page, from, lerp(from, towards, 2.5));
  expect(distance(await whereIs(page, back!.c), backTip), 'the back wing opened').toBeGreaterThan(0.1);
  // The front wing as it was, to the springs' settling (a third of a degree at the tip).
  expect(distance(await whereIs(page, front.c), frontTip), 'the front wing as it was').toBeLessThan(5e-3);
  // Opened each its own way: the tips on either side of the body, as far out of it.
  const plane = (await whereIs(page, bird.bottom))[2]!;
  const [a, b] = [(await whereIs(page, back!.c))[2]! - plane, (await whereIs(page, front.c))[2]! - plane];
  expect(Math.sign(a) * Math.sign(b), 'the wings on either side of the body').toBe(-1);
  expect(Math.abs(Math.abs(a) - Math.abs(b)), 'as far out').toBeLessThan(1e-2);
  return [start, end];
}

/**
 * A wing taken at the screen point `a` and dragged straight towards `b`
 * (across its hinge), a hand feeling for the angle: let go when the disc
 * reads 90°. One gesture.
 */
async function openWing(page: Page, a: readonly [number, number], b: readonly [number, number]): Promise<void> {
  const reading = () => page.evaluate(() => (window.tsuru.tool().state === 'fold.rotating' ? (window.tsuru.tool().disc?.label ?? '') : ''));
  const ops = (await page.evaluate(() => window.tsuru.ops())).length;
  await hand(page).move(a[0], a[1]);
  await hand(page).down();
  const steps = Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / 2);
  for (let k = 1; k <= steps && !/ 90°$/.test(await reading()); k++) {
    await hand(page).move(a[0] + ((b[0] - a[0]) * k) / steps, a[1] + ((b[1] - a[1]) * k) / steps);
  }
  expect(await reading(), 'the disc reads 90°').toMatch(/^Valley 90°$/);
  await hand(page).up();
  await settle(page);
  count();
  const made = (await page.evaluate(() => window.tsuru.ops())).slice(ops);
  expect(made).toHaveLength(1);
  const fold = made[0] as { kind: string; angle: number };
  expect(fold.kind).toBe('hingeFold');
  expect(Math.abs(fold.angle) / 100, 'the wing opened to about 90°').toBeGreaterThan(80);
  expect(Math.abs(fold.angle) / 100, 'the wing opened to about 90°').toBeLessThan(100);
}

/** The bird base as it lies: its legs' corners (the pair of sheet corners furthest from the centre) at the bottom, the petals' at the top. */
export async function birdOf(page: Page): Promise<BirdBase> {
  const corners = [[0, 0], [1, 0], [1, 1], [0, 1]] as const;
  const centre = await whereIs(page, [0.5, 0.5]);
  const far = await Promise.all(corners.map(async (c) => distance(await whereIs(page, c), centre)));
  const bottom = corners[far.indexOf(Math.max(...far))]!;
  const top = corners[far.indexOf(Math.min(...far))]!;
  const k = (Math.SQRT2 - 1) / 2;
  return { bottom, top, sides: [[1 - k, 0.5], [k, 0.5]] };
}

/** Every crease-pattern segment from a to b is covered by creases (folded or flat, not boundary) of the export. */
function creasedAlong(file: FoldFile, a: Point2, b: Point2): boolean {
  const coords = file.vertices_coords!;
  const length = Math.hypot(b[0] - a[0], b[1] - a[1]);
  const covered = file.edges_vertices!
    .map((edge, e) => ({ edge, e }))
    .filter(({ e }) => file.edges_assignment![e] !== 'B')
    .filter(({ edge }) => creasesAlong({ ...file, edges_vertices: [edge], edges_assignment: ['X'], edges_foldAngle: [0] } as unknown as FoldFile, a, b).length === 1)
    .reduce((sum, { edge }) => sum + Math.hypot(coords[edge[1]!]![0]! - coords[edge[0]!]![0]!, coords[edge[1]!]![1]! - coords[edge[0]!]![1]!), 0);
  return Math.abs(covered - length) < 1e-5;
}

/**
 * The crane's crease pattern (exportFold frame 0): the bird base's creases —
 * both diagonals, both lines through the centre, and the 22.5° petal lines
 * from each corner to the lines through the centre, which they meet at
 * (√2−1)/2 from the edge (extended, they would meet the far edges at √2−1 of
 * their length from the corners) — plus the narrowing, neck, tail and head
 * creases as recorded; Maekawa (|M − V| = 2) at every interior vertex with
 * folded creases.
 */
export async function checkCranePattern(page: Page, extraLines: readonly (readonly [Point2, Point2])[]): Promise<void> {
  const file = await page.evaluate(() => window.tsuru.exportFold());
  const k = (Math.SQRT2 - 1) / 2;
  const bird: [Point2, Point2][] = [
    [[0, 0], [1, 1]], [[1, 0], [0, 1]], [[0.5, 0], [0.5, 1]], [[0, 0.5], [1, 0.5]],
    [[0, 0], [0.5, k]], [[0, 0], [k, 0.5]], [[1, 0], [0.5, k]], [[1, 0], [1 - k, 0.5]],
    [[1, 1], [1 - k, 0.5]], [[1, 1], [0.5, 1 - k]], [[0, 1], [k, 0.5]], [[0, 1], [0.5, 1 - k]],
  ];
  for (const [a, b] of [...bird, ...extraLines]) expect(creasedAlong(file, a, b), `creased from ${a.join(', ')} to ${b.join(', ')}`).toBe(true);
  // Maekawa at the interior vertices of the flat part.
  const coords = file.vertices_coords!;
  const interior = (p: readonly number[]) => p[0]! > 1e-6 && p[0]! < 1 - 1e-6 && p[1]! > 1e-6 && p[1]! < 1 - 1e-6;
  const counts = new Map<number, { m: number; v: number }>();
  file.edges_vertices!.forEach((edge, e) => {
    const a = file.edges_assignment![e]!;
    if (a !== 'M' && a !== 'V') return;
    if (Math.abs(file.edges_foldAngle![e]!) < 179) return;
    for (const v of edge) {
      const c = counts.get(v!) ?? { m: 0, v: 0 };
      if (a === 'M') c.m++;
      else c.v++;
      counts.set(v!, c);
    }
  });
  for (const [v, { m, v: valleys }] of counts) {
    if (interior(coords[v]!)) expect(Math.abs(m - valleys), `Maekawa at ${coords[v]!.join(', ')}`).toBe(2);
  }
}
