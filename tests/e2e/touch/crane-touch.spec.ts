// The crane on a phone: the same gestures as tests/e2e/crane/crane.spec.ts
// (../support/crane.ts), on a 390×844 touch screen: taps for the toolbar,
// one finger for every drag (Chromium's touch input through CDP).

import { expect, test } from '@playwright/test';
import { openTsuru } from '../support/app';
import { birdOf, birdToCrane, checkCranePattern, gestures, petalFold, precreaseAndCollapse, turnOver, useTouch } from '../support/crane';
import { isFlat } from '../support/folding';

test.describe.configure({ timeout: 600_000 });
test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

test('the crane by touch on a phone-sized screen', async ({ page }) => {
  gestures.clear();
  const log = await openTsuru(page);
  await useTouch(page);
  try {
    await precreaseAndCollapse(page);
    await petalFold(page, 'front');
    await turnOver(page, '6 turn over');
    await petalFold(page, 'back');
    expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
    await checkCranePattern(page, await birdToCrane(page, await birdOf(page)));
  } finally {
    console.log('gestures', JSON.stringify([...gestures]));
  }
  expect(log.errors).toEqual([]);
});
