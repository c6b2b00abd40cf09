// The crane's hand steps around the petal fold, by mouse as a person folds
// them (real mouse events at `screenOf` positions, the toolbar, keys; no
// test hooks): step 4 on the preliminary base folded by mouse, and steps
// 7–10 from the bird base a share link opens. The gestures live in
// ../support/crane.ts, one function per step, asserting as they go.

import { expect, test } from '@playwright/test';
import { openTsuru } from '../support/app';
import { gestures, kiteFoldsAndUnfold, precreaseAndCollapse } from '../support/crane';

test.describe.configure({ timeout: 300_000 });

test('step 4: on the preliminary base, kite folds and the top triangle folded down, flat, and unfolded again, remembering their sense', async ({ page }) => {
  const log = await openTsuru(page);
  await precreaseAndCollapse(page);
  await kiteFoldsAndUnfold(page, 'front');
  console.log('gestures', JSON.stringify([...gestures]));
  expect(log.errors).toEqual([]);
});
