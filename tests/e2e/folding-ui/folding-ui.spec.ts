// The folding interface around the tools: the crease-pattern preview of the
// line being drawn, Escape during a fold, squash, the toolbar's state and the
// help overlay, all with real mouse and keyboard events.

import { expect, test } from '@playwright/test';
import { openTsuru } from '../support/app';
import { drawLine, screenOf, settle } from '../support/folding';

test('the line being drawn shows in the crease pattern, on every layer it will cut', async ({ page }) => {
  await openTsuru(page);
  // Folded in half (by the automation API): the right half lies turned over on the left one.
  await page.evaluate(async () => {
    const t = window.tsuru;
    await t.debug.apply({ kind: 'splitOrthographic', pointA: [0.5, -0.5, 1], pointB: [0.5, 1.5, 1], viewDirection: [0, 0, -1] });
    await t.ready();
    const file = await t.exportFold();
    const crease = file.edges_assignment!.indexOf('F');
    const [a, b] = file.edges_vertices![crease]!;
    const upwards = file.vertices_coords![b]![1]! > file.vertices_coords![a]![1]!;
    await t.debug.apply({ kind: 'rotate', face: t.debug.faceAt([0.75, 0.5])!, edge: crease, angleRadians: upwards ? -Math.PI : Math.PI });
    await t.ready();
  });
  // A line across both layers, parallel to the fold: the preview shows a segment on each layer.
  const a = await screenOf(page, [0.25, 0]);
  const b = await screenOf(page, [0.25, 1]);
  await page.mouse.move(a[0], a[1] + 25);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1] - 25, { steps: 5 });
  await expect.poll(() => page.evaluate(() => window.tsuru.debug.previewCount())).toBe(2);
  await page.mouse.up();
  await settle(page);
  expect(await page.evaluate(() => window.tsuru.debug.previewCount())).toBe(0);
  expect(await page.evaluate(() => window.tsuru.state().faces)).toBe(4);
  // The two new creases (folded flat, so drawn faint) and the valley fold are in the crease pattern.
  await expect(page.locator('#crease-pattern line.cp-flat')).toHaveCount(2);
  await expect(page.locator('#crease-pattern line.cp-valley')).toHaveCount(1);
});

test('a line across the single sheet previews one segment', async ({ page }) => {
  await openTsuru(page);
  const a = await screenOf(page, [0.5, 0]);
  const b = await screenOf(page, [0.5, 1]);
  await page.mouse.move(a[0], a[1] + 25);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1] - 25, { steps: 5 });
  await expect.poll(() => page.evaluate(() => window.tsuru.debug.previewCount())).toBe(1);
  await page.mouse.up();
  await settle(page);
  expect(await page.evaluate(() => window.tsuru.debug.previewCount())).toBe(0);
  await expect(page.locator('#crease-pattern line.cp-flat')).toHaveCount(1);
  await expect(page.locator('#crease-pattern line.cp-boundary')).toHaveCount(6);
});

test('Escape during a fold leaves the paper exactly as it was', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  const before = await page.evaluate(() => window.tsuru.positions());
  const press = await screenOf(page, [0.5, 0.85]);
  await page.mouse.move(press[0], press[1]);
  await page.mouse.down();
  await expect.poll(() => page.evaluate(() => window.tsuru.tool().state)).toBe('fold.rotating');
  await page.mouse.move(press[0] + 10, press[1] + 120, { steps: 8 });
  await expect.poll(() => page.evaluate(() => window.tsuru.tool().disc?.angle ?? 0)).not.toBe(0);
  await page.keyboard.press('Escape');
  await page.mouse.up();
  await settle(page);
  expect(await page.evaluate(() => window.tsuru.tool().state)).toBe('fold.idle');
  expect(await page.evaluate(() => window.tsuru.positions())).toEqual(before);
  expect(await page.evaluate(() => window.tsuru.state().operations)).toBe(1);
});

test('a press on a face without a crease says to draw a fold line first, and offers the Crease tool', async ({ page }) => {
  await openTsuru(page);
  await page.keyboard.press('f');
  await expect(page.locator('#tool-fold')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#paper')).toHaveAttribute('data-tool', 'fold');
  const centre = await screenOf(page, [0.5, 0.5]);
  await page.mouse.move(centre[0], centre[1]);
  await page.mouse.down();
  await page.mouse.move(centre[0] + 30, centre[1] + 30, { steps: 3 });
  await page.mouse.up();
  await expect(page.getByRole('alert')).toContainText('Draw a fold line first');
  await expect(page.locator('#tool-crease')).toHaveAttribute('aria-pressed', 'true');
});

test('squash flattens a fold that is nearly flat, along the view', async ({ page }) => {
  await openTsuru(page);
  // A fold of 150° by the automation API: the upper half hovers over the lower one.
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await page.evaluate(async () => {
    const file = await window.tsuru.exportFold();
    const crease = file.edges_assignment!.indexOf('F');
    await window.tsuru.debug.apply({ kind: 'rotate', face: window.tsuru.debug.faceAt([0.5, 0.8])!, edge: crease, angleRadians: (150 * Math.PI) / 180 });
    await window.tsuru.ready();
  });
  const height = () =>
    page.evaluate(() => {
      const z = window.tsuru.positions().filter((_, i) => i % 3 === 2);
      return Math.max(...z) - Math.min(...z);
    });
  const standing = await height();
  expect(standing).toBeGreaterThan(0.2);
  await page.locator('#paper').focus();
  await page.keyboard.press('s');
  await settle(page);
  expect(await height()).toBeLessThan(1e-3);
  expect(await page.evaluate(() => window.tsuru.state().maxSpringError)).toBeLessThanOrEqual(1e-4);
  expect(await page.evaluate(() => window.tsuru.ops().at(-1)?.kind)).toBe('squash');
});

test('squashing a face that stands on edge, which would leave the paper stretched, is refused with a message and the paper stays standing', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  await page.evaluate(async () => {
    const file = await window.tsuru.exportFold();
    const crease = file.edges_assignment!.indexOf('F');
    await window.tsuru.debug.apply({ kind: 'rotate', face: window.tsuru.debug.faceAt([0.5, 0.8])!, edge: crease, angleRadians: Math.PI / 2 });
    await window.tsuru.ready();
  });
  const standing = await page.evaluate(() => window.tsuru.positions());
  const steps = await page.evaluate(() => window.tsuru.ops().length);
  // From straight above, the upright half is seen edge-on: squashing it along the view would crush it to a line.
  await page.evaluate(() => window.tsuru.squash().catch(() => undefined));
  await settle(page);
  await expect(page.locator('#notice')).toContainText('without stretching');
  expect(await page.evaluate(() => window.tsuru.ops().length)).toBe(steps);
  expect(await page.evaluate(() => window.tsuru.positions())).toEqual(standing);
  // Idle: no more solver messages.
  const events = await page.evaluate(() => window.tsuru.debug.solverEventCount());
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => window.tsuru.debug.solverEventCount())).toBe(events);
});

test('the toolbar is reachable by keyboard, and ? shows the keys', async ({ page }) => {
  await openTsuru(page);
  const fold = page.getByRole('button', { name: 'Fold' });
  await fold.focus();
  await page.keyboard.press('Enter');
  await expect(fold).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByRole('button', { name: 'Crease', exact: true })).toHaveAttribute('aria-pressed', 'false');

  await page.keyboard.press('?');
  const help = page.getByRole('dialog', { name: 'How to fold' });
  await expect(help).toBeVisible();
  await expect(help).toContainText('Ctrl+Z');
  await expect(help).toContainText('two fingers');
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();

  // The crease-pattern view can be hidden and shown again.
  const toggle = page.getByRole('button', { name: 'Crease pattern' });
  await toggle.click();
  await expect(page.locator('#crease-pattern-panel')).toBeHidden();
  await toggle.click();
  await expect(page.locator('#crease-pattern-panel')).toBeVisible();
});
