// The page loads cleanly, the worker and its WASM answer, and the paper is the
// fresh unit square: one face, four vertices.

import { expect, test } from '@playwright/test';
import { openTsuru } from '../support/app';

test('loads with no console error, and the solver answers', async ({ page }) => {
  const log = await openTsuru(page);
  // `hello` made a Paper inside the worker's WASM and reported its vertex count.
  await expect(page.locator('html')).toHaveAttribute('data-solver', 'ready');
  expect(log.errors).toEqual([]);
});

test('after ready(), state() reports one face and four vertices', async ({ page }) => {
  await openTsuru(page);
  const state = await page.evaluate(() => window.tsuru.state());
  expect(state.faces).toBe(1);
  expect(state.vertices).toBe(4);
  expect(state.creases).toBe(0);
  expect(state.operations).toBe(0);
  expect(state.settled).toBe(true);
  // The unit square is exactly at its rest lengths.
  expect(state.maxSpringError).toBeLessThan(1e-12);
  await expect(page.locator('#status')).toContainText('1 face');
});
