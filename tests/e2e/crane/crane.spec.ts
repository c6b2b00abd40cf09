// The traditional crane (折鶴) folded from a fresh sheet by mouse alone, as
// its standard diagram gives it (/work/shared/docs/crane.md): real mouse
// events at `screenOf` positions, toolbar choices and keys, every gesture
// counted (../support/crane.ts). Ends in the crane's crease pattern.
//
// With CRANE_BENCH_OUT set, writes {gestures, ms} there (the bench
// tests/bench/crane-by-mouse.bench.mjs runs this spec).

import { expect, test } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { openTsuru } from '../support/app';
import { birdOf, birdToCrane, checkCranePattern, gestures, petalFold, precreaseAndCollapse, turnOver } from '../support/crane';
import { isFlat } from '../support/folding';

test.describe.configure({ timeout: 600_000 });

test('the crane from a fresh sheet by mouse alone: precreases, square base, petal folds front and back, legs, neck, tail, head, wings', async ({ page }) => {
  gestures.clear();
  const log = await openTsuru(page);
  const started = Date.now();
  const report = (error?: unknown) => {
    const total = [...gestures.values()].reduce((a, b) => a + b, 0);
    const perStep = Object.fromEntries(gestures);
    console.log('gestures', total, JSON.stringify(perStep));
    const out = process.env['CRANE_BENCH_OUT'];
    // eslint-disable-next-line no-control-regex
    const message = error ? String(error instanceof Error ? error.message : error).replace(/\u001b\[[0-9;]*m/g, '').replace(/\s+/g, ' ').slice(0, 400) : '';
    if (out) writeFileSync(out, JSON.stringify(error ? { error: message, gestures: total, perStep } : { gestures: total, ms: Date.now() - started, perStep }));
  };
  try {
    // 1–3.
    await precreaseAndCollapse(page);
    // 4–5 on the front flap, as one gesture: the petal fold makes the creases step 4 would.
    await petalFold(page, 'front');
    // 6: turned over, 4–5 again (the lines are there, through every layer): the bird base.
    await turnOver(page, '6 turn over');
    await petalFold(page, 'back');
    expect(isFlat(await page.evaluate(() => window.tsuru.exportFold()), 1e-5)).toBe(true);
    // 7–10, from the bird's points: the legs' corners at the bottom, the petals' at the top.
    const lines = await birdToCrane(page, await birdOf(page));
    await checkCranePattern(page, lines);
  } catch (error) {
    report(error);
    throw error;
  }
  // The gestures in all are reported (the bench's goal: ≤ 40), not enforced.
  report();
  expect(log.errors).toEqual([]);
});
