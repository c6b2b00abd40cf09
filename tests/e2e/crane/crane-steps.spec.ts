// The crane's hand steps around the petal fold, by mouse as a person folds
// them (real mouse events at `screenOf` positions, the toolbar, keys; no
// test hooks): step 4 on the preliminary base folded by mouse, and steps
// 7–10 from the bird base a share link opens. The gestures live in
// ../support/crane.ts, one function per step, asserting as they go.

import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { openTsuru, tsuruReady, type ConsoleLog } from '../support/app';
import { birdOf, birdToCrane, gestures, kiteFoldsAndUnfold, petalFold, precreaseAndCollapse, turnOver } from '../support/crane';
import { isFlat, whereIs } from '../support/folding';
import { parseGallerySequence } from '../../../web/sequence/gallery';
import { encodeShareFragment } from '../../../web/sequence/share-link';

test.describe.configure({ timeout: 300_000 });

test('step 4: on the preliminary base, kite folds and the top triangle folded down, flat, and unfolded again, remembering their sense', async ({ page }) => {
  const log = await openTsuru(page);
  await precreaseAndCollapse(page);
  await kiteFoldsAndUnfold(page, 'front');
  console.log('gestures', JSON.stringify([...gestures]));
  expect(log.errors).toEqual([]);
});

// FIXME (issue 10, open): every gesture of steps 1–6 now goes through (the back's kite folds and unfolds
// included), but the front's petal fold, after the kite folds and their unfolding by mouse, lifts no corner
// (replayed in the engine: all four sheet corners still at the open corner after it); the back's then
// lifts one, so the end has three corners at the open end (measured 2026-12-21). The compound-folds
// spec's bird base (lines creased, no kite folds and unfolds first) is sound.
test.fixme('steps 1–6 by mouse: the bird base from a fresh sheet as the diagram folds it, the kite folds behind unfolding over the petal-folded front', async ({ page }) => {
  const log = await openTsuru(page);
  await precreaseAndCollapse(page);
  await petalFold(page, 'front', await kiteFoldsAndUnfold(page, 'front'));
  await turnOver(page, '6 turn over');
  await petalFold(page, 'back', await kiteFoldsAndUnfold(page, 'back'));
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-5)).toBe(true);
  // The long diamond: two of the sheet's corners at each end (the legs' tips at the bottom, the petals' at the top).
  const bird = await birdOf(page);
  const [bottom, top] = [await whereIs(page, bird.bottom), await whereIs(page, bird.top)];
  const corners = [[0, 0], [1, 0], [1, 1], [0, 1]] as const;
  const at = await Promise.all(corners.map((c) => whereIs(page, c)));
  const near = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!) < 1e-5;
  expect([at.filter((p) => near(p, bottom)).length, at.filter((p) => near(p, top)).length]).toEqual([2, 2]);
  console.log('gestures', JSON.stringify([...gestures]));
  expect(log.errors).toEqual([]);
});

/** The bird base as a user gets it: the link of the gallery crane's first 10 operations, opened and skipped to its end. */
async function openBirdBase(page: Page): Promise<ConsoleLog> {
  const json: unknown = JSON.parse(readFileSync(new URL('../../../public/gallery/crane.json', import.meta.url), 'utf8'));
  const ops = parseGallerySequence(json).steps.slice(0, 10).map((s) => s.operation);
  // 4 creases, the square-base collapse, 3 creases, 2 petal collapses.
  expect(ops.map((op) => op.kind)).toEqual(['crease', 'crease', 'crease', 'crease', 'collapse', 'crease', 'crease', 'crease', 'collapse', 'collapse']);
  const log = await openTsuru(page, `/${encodeShareFragment(ops)}`);
  await page.locator('#step-skip').click();
  await tsuruReady(page);
  expect(await page.evaluate(() => window.tsuru.steps())).toEqual({ position: 10, length: 10, playing: false });
  return log;
}

/** The bird base of the gallery: its points, as crease-pattern points (the legs' tip, the petals' tip, the side corners). */
const bird = { bottom: [1, 0], top: [0, 0], sides: [[0.7928934097290039, 0.5], [0.2071065902709961, 0.5]] } as const;

test('the bird base a share link opens: a long diamond, flat, legs at the bottom and petals at the top', async ({ page }) => {
  const log = await openBirdBase(page);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  const [bottom, top] = [await whereIs(page, bird.bottom), await whereIs(page, bird.top)];
  expect(await whereIs(page, [0, 1])).toEqual(bottom.map((c) => expect.closeTo(c, 6)));
  expect(await whereIs(page, [1, 1])).toEqual(top.map((c) => expect.closeTo(c, 6)));
  expect(log.errors).toEqual([]);
});

// FIXME (issue 10, open): the gallery's bird base (scripted collapses) has no valid layer order, and
// live folds on it are now refused by the layer solver (the back's first narrowing fold). Passes on the
// engine before the solver judged folds; wants the bird base folded by mouse (compound-folds.spec.ts).
test.fixme('step 7 by mouse from the bird base: the legs narrowed front and back, each lower edge flat on the centre line', async ({ page }) => {
  const log = await openBirdBase(page);
  await birdToCrane(page, { bottom: bird.bottom, top: bird.top, sides: [bird.sides[0], bird.sides[1]] }, 7);
  console.log('gestures', JSON.stringify([...gestures]));
  expect(log.errors).toEqual([]);
});

// Fails today at step 8: the engine refuses the inside reverse fold of the narrowed leg ("this fold cannot lie
// flat here: its layers would have to cross", hinges::reverse_fold_targets), on the gallery's own narrowed bird
// too, whose recorded collapse of the same line is flat (see the branch's report).
// FIXME (issue 10, open): blocked at step 8, the tail's inside reverse fold: after the narrowing hinge
// folds, collinear folded creases carry opposite senses (Maekawa fails where the narrowing line crosses
// the leg's kite creases), and the flat-state check refuses the reverse fold.
test.fixme('steps 8–10 by mouse from the bird base: neck and tail reversed up, the head, the wings', async ({ page }) => {
  const log = await openBirdBase(page);
  await birdToCrane(page, { bottom: bird.bottom, top: bird.top, sides: [bird.sides[0], bird.sides[1]] });
  console.log('gestures', JSON.stringify([...gestures]));
  expect(log.errors).toEqual([]);
});
