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
