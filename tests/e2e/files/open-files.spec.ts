// Opening .fold files: a crease pattern from another tool dropped on the
// page becomes a square sheet creased along its lines, unfolded; a file
// Tsuru saved opens (through File → Open…) as its sequence, one undo step per
// operation; work is never replaced without asking; and a broken file, or a
// pattern the solver cannot make, gets a message and leaves the paper as it
// was, still folding.

import { expect, test, type Page } from '@playwright/test';
import { openTsuru } from '../support/app';
import { dropFile, fixture } from '../support/files';
import { drawLine, foldOnto } from '../support/folding';

test.describe.configure({ timeout: 120_000 });

const state = (page: Page) => page.evaluate(() => window.tsuru.state());
const positions = (page: Page) => page.evaluate(() => window.tsuru.positions());
const zs = (xyz: number[]) => xyz.filter((_, i) => i % 3 === 2);

test('a crease pattern dropped on the page opens as a creased, unfolded sheet', async ({ page }) => {
  const log = await openTsuru(page);
  await dropFile(page, 'waterbomb.fold', await fixture('waterbomb.fold'));
  await expect(page.getByRole('alert')).toContainText('Opened “Waterbomb base”');
  await page.evaluate(() => window.tsuru.ready());
  const s = await state(page);
  expect([s.faces, s.creases, s.vertices]).toEqual([8, 8, 9]);
  // Unfolded: flat at z = 0, every crease flat ('F'); a new history whose one step is the pattern.
  expect(zs(await positions(page)).every((z) => z === 0)).toBe(true);
  const file = await page.evaluate(() => window.tsuru.exportFold());
  expect(file.edges_assignment!.filter((a) => a === 'F')).toHaveLength(8);
  expect(s.operations).toBe(1);
  expect((await page.evaluate(() => window.tsuru.ops()))[0]!.kind).toBe('creasePattern');
  await expect(page.locator('#steps button[data-step="1"]')).toContainText('Crease pattern');

  // Rabbit-Ear-like: two whole diagonals that cross; the crossing becomes a vertex.
  // The opened pattern is a step of its own now: replacing it asks first.
  await dropFile(page, 'crossed-diagonals.fold', await fixture('crossed-diagonals.fold'));
  await page.getByRole('dialog').getByRole('button', { name: 'Replace my paper' }).click();
  await expect(page.getByRole('alert')).toContainText('Opened “crossed-diagonals.fold”');
  await page.evaluate(() => window.tsuru.ready());
  expect(await state(page)).toMatchObject({ faces: 4, creases: 4, vertices: 5 });
  // And it folds: one triangle over the other along a half-diagonal.
  await page.evaluate(() => window.tsuru.setTool('fold'));
  expect(Math.abs((await foldOnto(page, [0.5, 0.1], [0.1, 0.5]))!)).toBe(180);
  expect(Math.max(...zs(await positions(page)))).toBeLessThan(1e-3);
  expect((await state(page)).operations).toBe(2);
  // The pattern travels with the fold: a share link opens the same paper, bit for bit.
  const folded = await positions(page);
  const link = await page.evaluate(() => window.tsuru.shareLink());
  expect(await page.evaluate((l) => window.tsuru.loadSequence(l), link)).toBe(true);
  await page.evaluate(() => window.tsuru.ready());
  expect(await positions(page)).toEqual(folded);
  expect(log.errors).toEqual([]);
});

test('work is not replaced without asking: Keep folding keeps it, Replace replaces it', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0.5, 0], [0.5, 1]);
  const before = await positions(page);
  const dialog = page.getByRole('dialog', { name: /Open “Waterbomb base”/ });

  await dropFile(page, 'waterbomb.fold', await fixture('waterbomb.fold'));
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('1 step');
  await dialog.getByRole('button', { name: 'Keep folding' }).click();
  await expect(dialog).not.toBeVisible();
  await page.evaluate(() => window.tsuru.ready());
  expect(await state(page)).toMatchObject({ faces: 2, creases: 1, operations: 1 });
  expect(await positions(page)).toEqual(before);

  // Escape answers no as well.
  await dropFile(page, 'waterbomb.fold', await fixture('waterbomb.fold'));
  await expect(dialog).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).not.toBeVisible();
  expect((await state(page)).operations).toBe(1);

  await dropFile(page, 'waterbomb.fold', await fixture('waterbomb.fold'));
  await dialog.getByRole('button', { name: 'Replace my paper' }).click();
  await expect(page.getByRole('alert')).toContainText('Opened');
  await page.evaluate(() => window.tsuru.ready());
  expect(await state(page)).toMatchObject({ faces: 8, creases: 8, operations: 1 });
});

test('a broken file, or a pattern that cannot be folded, gets a message; the paper stays and still folds', async ({ page }) => {
  const log = await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  const before = { state: await state(page), positions: await positions(page) };

  await dropFile(page, 'broken.fold', await fixture('broken.fold'));
  await expect(page.getByRole('alert')).toContainText('broken.fold cannot be opened');
  await expect(page.getByRole('alert')).toContainText('an edge names a vertex it does not have');
  await expect(page.getByRole('alert')).toHaveAttribute('data-tone', 'error');
  await expect(page.getByRole('dialog')).toHaveCount(0);
  expect(await state(page)).toEqual(before.state);

  await dropFile(page, 'not-json.fold', '{"vertices_coords": [[0, 0]');
  await expect(page.getByRole('alert')).toContainText('not JSON');

  // Parsed fine, refused by the solver after the question: still nothing lost.
  await dropFile(page, 'loose-end.fold', await fixture('loose-end.fold'));
  await page.getByRole('dialog').getByRole('button', { name: 'Replace my paper' }).click();
  await expect(page.getByRole('alert')).toContainText('ends in the middle of a face');
  await page.evaluate(() => window.tsuru.ready());
  expect(await state(page)).toEqual(before.state);
  expect(await positions(page)).toEqual(before.positions);
  await expect(page.locator('#undo')).toBeEnabled();

  // 3,000 random lines across the sheet, a million crossings: refused as soon as they are counted.
  let seed = 7;
  const random = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
  const lines = 3_000;
  const tangle = JSON.stringify({
    vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1], ...Array.from({ length: 2 * lines }, () => [random(), random()])],
    edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], ...Array.from({ length: lines }, (_, k) => [4 + 2 * k, 5 + 2 * k])],
    edges_assignment: ['B', 'B', 'B', 'B', ...Array<string>(lines).fill('M')],
  });
  const started = Date.now();
  await dropFile(page, 'tangle.fold', tangle);
  await page.getByRole('dialog').getByRole('button', { name: 'Replace my paper' }).click();
  await expect(page.getByRole('alert')).toContainText('more crossings');
  console.info(`3,000 random lines refused ${Date.now() - started} ms after the drop`);
  await page.evaluate(() => window.tsuru.ready());
  expect(await positions(page)).toEqual(before.positions);

  // The page still folds: the upper half over onto the lower one.
  expect(Math.abs((await foldOnto(page, [0.5, 0.85], [0.5, 0.15]))!)).toBe(180);
  expect((await state(page)).operations).toBe(2);
  expect(log.errors).toEqual([]);
});

test('a file Tsuru saved opens through File → Open… as its sequence, one undo step per operation', async ({ page: first, browser }) => {
  let page = first;
  await openTsuru(page);
  await drawLine(page, [0, 0], [1, 1]);
  expect(Math.abs((await foldOnto(page, [0.85, 0.15], [0.15, 0.85]))!)).toBe(180);
  const saved = await page.evaluate(async () => JSON.stringify(await window.tsuru.exportFold()));
  const folded = { ops: await page.evaluate(() => window.tsuru.ops()), positions: await positions(page) };

  // A fresh page in a fresh browser context (no autosave): the sequence comes back from the file alone.
  const context = await browser.newContext();
  page = await context.newPage();
  const log = await openTsuru(page);
  expect((await state(page)).operations).toBe(0);
  await page.locator('#file-menu summary').click();
  const choosing = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await choosing).setFiles({ name: 'diagonal.fold', mimeType: 'application/json', buffer: Buffer.from(saved) });
  await expect(page.getByRole('alert')).toContainText('Opened “diagonal.fold”: 2 steps');
  await page.evaluate(() => window.tsuru.ready());
  expect(await page.evaluate(() => window.tsuru.ops())).toEqual(folded.ops);
  // Replayed from the log: the same paper, bit for bit.
  expect(await positions(page)).toEqual(folded.positions);

  // One undo step per operation: back to the creased sheet, then the square.
  await page.evaluate(() => window.tsuru.undo());
  await page.evaluate(() => window.tsuru.ready());
  expect(await state(page)).toMatchObject({ faces: 2, operations: 1 });
  expect(Math.max(...zs(await positions(page)).map(Math.abs))).toBeLessThan(1e-6);
  await page.evaluate(() => window.tsuru.undo());
  await page.evaluate(() => window.tsuru.ready());
  expect(await state(page)).toMatchObject({ faces: 1, operations: 0 });
  await page.evaluate(() => window.tsuru.redo());
  await page.evaluate(() => window.tsuru.redo());
  await page.evaluate(() => window.tsuru.ready());
  expect(await positions(page)).toEqual(folded.positions);
  expect(log.errors).toEqual([]);
  await context.close();
});
