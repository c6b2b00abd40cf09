// The crane's steps on their own, by mouse as a person folds them (real
// mouse events at `screenOf` positions, the toolbar, keys; no test hooks):
// step 4 on the preliminary base folded by mouse, and the bird base a share
// link opens. The whole crane is ./crane.spec.ts; the gestures live in
// ../support/crane.ts, one function per step, asserting as they go.

import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { openTsuru, tsuruReady, type ConsoleLog } from '../support/app';
import { gestures, kiteFoldsAndUnfold, precreaseAndCollapse } from '../support/crane';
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

/** The bird base as a user gets it: the link of the gallery crane's operations up to its bird base, opened and skipped to its end. */
async function openBirdBase(page: Page): Promise<ConsoleLog> {
  const json: unknown = JSON.parse(readFileSync(new URL('../../../public/gallery/crane.json', import.meta.url), 'utf8'));
  const steps = parseGallerySequence(json).steps;
  const ops = steps.slice(0, steps.findIndex((s) => /bird base/.test(s.caption)) + 1).map((s) => s.operation);
  // 4 precreases, the square-base collapse, the petal's lines, the petal folds front and (turned over) back.
  expect(ops.map((op) => op.kind)).toEqual(['precrease', 'precrease', 'precrease', 'precrease', 'collapse', 'crease', 'compoundFold', 'turnOver', 'compoundFold']);
  const log = await openTsuru(page, `/${encodeShareFragment(ops)}`);
  await page.locator('#step-skip').click();
  await tsuruReady(page);
  expect(await page.evaluate(() => window.tsuru.steps())).toEqual({ position: ops.length, length: ops.length, playing: false });
  return log;
}

test('the bird base a share link opens: a long diamond, flat, legs at the bottom and petals at the top', async ({ page }) => {
  const log = await openBirdBase(page);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(isFlat(file, 1e-6)).toBe(true);
  // The legs' tips (two corners of the sheet) at one point, the petals' (the other two) at another, the
  // sheet's side apart.
  const [legs, petals] = [await whereIs(page, [0, 0]), await whereIs(page, [1, 0])];
  expect(await whereIs(page, [1, 1])).toEqual(legs.map((c) => expect.closeTo(c, 5)));
  expect(await whereIs(page, [0, 1])).toEqual(petals.map((c) => expect.closeTo(c, 5)));
  expect(Math.hypot(legs[0]! - petals[0]!, legs[1]! - petals[1]!)).toBeCloseTo(1, 4);
  expect(log.errors).toEqual([]);
});
