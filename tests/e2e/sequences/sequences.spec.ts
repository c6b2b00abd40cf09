// Sequences end to end: a fold made by mouse is shared as a link and opened
// in a fresh page with the same geometry, bit for bit; a reload restores the
// autosaved paper and its undo history; the step list and the player move
// through the steps; links never silently replace a fold; hostile links are
// refused with a message and the page still folds; a link at the cap replays
// with progress and can be stopped; every gallery model opens by ?model= and
// plays to its end.

import { expect, test, type Page } from '@playwright/test';
import { openTsuru, tsuruReady } from '../support/app';
import { drawLine, foldOnto, settle } from '../support/folding';
import { readFileSync } from 'node:fs';
import { galleryModels, parseGallerySequence } from '../../../web/sequence/gallery';
import type { RecordedOperation } from '../../../web/sequence/recorded-operation';
import { encodeShareFragment, MAX_OPERATIONS } from '../../../web/sequence/share-link';
import { replayed } from '../../unit/support/real-wasm';

/** A gallery model replayed in Node with the same WASM (where tests/unit/gallery.test.ts pins its hash). */
function replayedInNode(name: string): number[] {
  const json: unknown = JSON.parse(readFileSync(new URL(`../../../public/gallery/${name}.json`, import.meta.url), 'utf8'));
  const paper = replayed(parseGallerySequence(json).steps.map((s) => s.operation));
  const positions = Array.from(paper.positions());
  paper.free();
  return positions;
}

test.describe.configure({ timeout: 180_000 });

const positions = (page: Page) => page.evaluate(() => window.tsuru.positions());
const steps = (page: Page) => page.evaluate(() => window.tsuru.steps());

/** The diagonal valley fold, by mouse: 2 operations. */
async function foldDiagonal(page: Page): Promise<void> {
  await drawLine(page, [0, 0], [1, 1]);
  expect(Math.abs((await foldOnto(page, [0.85, 0.15], [0.15, 0.85]))!)).toBe(180);
}

test('a fold made by mouse, shared by link, opens in a fresh page with identical geometry', async ({ page, browser }) => {
  const log = await openTsuru(page);
  await foldDiagonal(page);
  await page.keyboard.press('c');
  await drawLine(page, [1, 0], [0.5, 0.5], [5, 3]);
  const made = await positions(page);
  const ops = await page.evaluate(() => window.tsuru.ops());
  expect(ops.map((op) => op.kind)).toEqual(['crease', 'hingeFold', 'crease']);

  // The step list names every step, the current one marked.
  const list = page.locator('#steps button');
  await expect(list).toHaveCount(4);
  await expect(list.nth(1)).toContainText('Crease');
  await expect(list.nth(2)).toContainText('Valley fold');
  await expect(list.nth(3)).toHaveAttribute('aria-current', 'step');

  // The Share button copies the link (the clipboard is read back).
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.getByRole('button', { name: 'Share' }).click();
  await expect(page.locator('#notice')).toContainText('Link copied');
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  const link = await page.evaluate(() => window.tsuru.shareLink());
  expect(copied).toBe(link);
  expect(link).toMatch(/#v1\.[A-Za-z0-9_-]+$/);

  // A fresh browser context: no autosave, nothing shared but the link.
  const context = await browser.newContext();
  const other = await context.newPage();
  const otherLog = await openTsuru(other, link.replace(/^https?:\/\/[^/]+/, ''));
  // Opening plays the sequence from the start, with a skip to the end.
  await expect(other.locator('#step-skip')).toBeVisible();
  await other.locator('#step-skip').click();
  await tsuruReady(other);
  expect(await steps(other)).toEqual({ position: 3, length: 3, playing: false });
  expect(await other.evaluate(() => window.tsuru.ops())).toEqual(ops);
  expect(await positions(other)).toEqual(made);
  // The link is read once: the address no longer holds it.
  expect(await other.evaluate(() => location.hash)).toBe('');
  expect(otherLog.errors).toEqual([]);
  await context.close();
  expect(log.errors).toEqual([]);
});

test('a reload restores the paper and its undo history from the autosave', async ({ page }) => {
  await openTsuru(page);
  const square = await positions(page);
  await drawLine(page, [0, 0], [1, 1]);
  const creased = await positions(page);
  await foldDiagonal2(page);
  const folded = await positions(page);
  // Undo once: the redo step is saved too.
  await page.keyboard.press('Control+z');
  await settle(page);
  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  await page.reload();
  await tsuruReady(page);
  expect(await steps(page)).toEqual({ position: 2, length: 2, playing: false });
  expect(await positions(page)).toEqual(folded);
  await page.getByRole('button', { name: 'Undo' }).click();
  await settle(page);
  expect(await positions(page)).toEqual(creased);
  // Undone, then reloaded: the paper is at step 1 with step 2 to redo.
  await page.reload();
  await tsuruReady(page);
  expect(await steps(page)).toEqual({ position: 1, length: 2, playing: false });
  expect(await positions(page)).toEqual(creased);
  await page.getByRole('button', { name: 'Redo' }).click();
  await settle(page);
  expect(await positions(page)).toEqual(folded);
  // New sheet asks first, and Undo brings the fold back.
  await page.getByRole('button', { name: 'New sheet' }).click();
  await page.getByRole('button', { name: 'New sheet', exact: true }).last().click();
  await settle(page);
  expect(await positions(page)).toEqual(square);
  expect(await steps(page)).toEqual({ position: 0, length: 0, playing: false });
  await page.getByRole('button', { name: 'Undo' }).click();
  await settle(page);
  expect(await positions(page)).toEqual(folded);
});

async function foldDiagonal2(page: Page): Promise<void> {
  expect(Math.abs((await foldOnto(page, [0.85, 0.15], [0.15, 0.85]))!)).toBe(180);
}

test('the step list and the player move through the steps; folding from a past step asks first', async ({ page }) => {
  await openTsuru(page);
  await foldDiagonal(page);
  const folded = await positions(page);
  await page.keyboard.press('c');
  await drawLine(page, [1, 0], [0.5, 0.5], [5, 3]);
  const last = await positions(page);

  // Choose step 1 in the list: the crease only.
  await page.locator('#steps button[data-step="1"]').click();
  await settle(page);
  expect((await steps(page)).position).toBe(1);
  // Next animates the fold over and lands exactly on step 2.
  await page.getByRole('button', { name: 'Next step' }).click();
  await settle(page);
  expect(await positions(page)).toEqual(folded);
  // The scrubber and Previous.
  await page.locator('#step-scrubber').fill('3');
  await settle(page);
  expect(await positions(page)).toEqual(last);
  await page.getByRole('button', { name: 'Previous step' }).click();
  await settle(page);
  expect(await positions(page)).toEqual(folded);
  // Play from the start, fast, to the end.
  await page.locator('#step-speed').selectOption('4');
  await page.locator('#steps button[data-step="0"]').click();
  await settle(page);
  await page.getByRole('button', { name: 'Play' }).click();
  await expect.poll(() => steps(page), { timeout: 30_000 }).toEqual({ position: 3, length: 3, playing: false });
  await settle(page);
  expect(await positions(page)).toEqual(last);

  // Fold from step 2: the app asks whether to drop step 3. No: the paper is as it was.
  await page.evaluate(() => window.tsuru.gotoStep(2));
  await settle(page);
  await page.keyboard.press('c');
  await drawLineNoSettle(page, [0, 1], [0.5, 0.5]);
  await expect(page.getByRole('dialog')).toContainText('Drop the 1 later step?');
  await page.getByRole('button', { name: 'Cancel this fold' }).click();
  await settle(page);
  expect(await positions(page)).toEqual(folded);
  expect(await steps(page)).toEqual({ position: 2, length: 3, playing: false });
  // Yes: a new crease, between the middles of the triangle's short sides, replaces step 3.
  const before = await page.evaluate(() => window.tsuru.ops());
  await page.keyboard.press('c');
  await drawLineNoSettle(page, [0, 0.5], [0.5, 1]);
  await page.getByRole('button', { name: 'Drop them and fold here' }).click();
  await settle(page);
  expect((await steps(page)).length).toBe(3);
  const after = await page.evaluate(() => window.tsuru.ops());
  expect(after.slice(0, 2)).toEqual(before.slice(0, 2));
  expect(after[2]!.kind).toBe('crease');
  expect(after[2]).not.toEqual(before[2]);
  expect(await positions(page)).not.toEqual(last);
});

async function drawLineNoSettle(page: Page, from: [number, number], to: [number, number]): Promise<void> {
  const a = (await page.evaluate((p) => window.tsuru.screenOf(p), from))!;
  const b = (await page.evaluate((p) => window.tsuru.screenOf(p), to))!;
  await page.mouse.move(a[0] + 3, a[1] - 2);
  await page.mouse.down();
  await page.mouse.move(b[0] + 2, b[1] + 3, { steps: 6 });
  await page.mouse.up();
}

test('opening a link over a fold asks first, and keeping the fold keeps it', async ({ page }) => {
  await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  const link = await page.evaluate(() => window.tsuru.shareLink());
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 0], [0.5, 1]);
  const mine = await positions(page);
  await page.goto(link.replace(/^https?:\/\/[^/]+/, ''));
  await expect(page.getByRole('dialog')).toContainText('Open the shared fold?');
  await page.getByRole('button', { name: 'Keep my fold' }).click();
  await tsuruReady(page);
  expect(await positions(page)).toEqual(mine);
  expect((await steps(page)).length).toBe(2);
  // Opened after all (through the API): one Undo brings the fold back.
  expect(await page.evaluate((l) => window.tsuru.loadSequence(l), link)).toBe(true);
  await tsuruReady(page);
  expect((await steps(page)).length).toBe(1);
  await page.getByRole('button', { name: 'Undo' }).click();
  await settle(page);
  await page.getByRole('button', { name: 'Undo' }).click();
  await settle(page);
  expect(await positions(page)).toEqual(mine);
});

test('hostile and broken links get a message, and the page still folds', async ({ page }) => {
  const hostile = [
    '#v1.' + 'A'.repeat(40_000), // too long
    '#v9.AAAA', // a version from the future
    '#v1.!!!!', // not base64url
    '#v1.AAAAAAAA', // not deflate
    '#javascript:alert(1)',
  ];
  for (const fragment of hostile) {
    const log = await openTsuru(page, `/${fragment}`);
    await expect(page.locator('#notice')).toContainText(/link/i);
    expect(await page.evaluate(() => window.tsuru.state().faces)).toBe(1);
    expect(log.errors).toEqual([]);
  }
  // Through the API too: a typed refusal, not a throw.
  expect(await page.evaluate(() => window.tsuru.loadSequence('#v1.AAAA'))).toBe(false);
  await drawLine(page, [0, 0], [1, 1]);
  expect(await page.evaluate(() => window.tsuru.state().faces)).toBe(2);
});

test('a link at the cap (the crane, its last step repeated to 2,000) replays with progress, the page answering, and the worker stops it between two steps', async ({ page }) => {
  const json: unknown = JSON.parse(readFileSync(new URL('../../../public/gallery/crane.json', import.meta.url), 'utf8'));
  const crane = parseGallerySequence(json).steps.map((s) => s.operation);
  const link = encodeShareFragment([...crane, ...Array<RecordedOperation>(MAX_OPERATIONS - crane.length).fill(crane.at(-1)!)]);
  const workersStarted: string[] = [];
  page.on('worker', (worker) => workersStarted.push(worker.url()));
  const log = await openTsuru(page);
  await drawLine(page, [0, 0.5], [1, 0.5]);
  const mine = await positions(page);
  expect(workersStarted).toHaveLength(1);
  // How late a 10 ms timer on the page's main thread runs while the link opens: the replay is the worker's.
  await page.evaluate(() => {
    const w = window as unknown as { latest: number; worstLateMs: number };
    w.worstLateMs = 0;
    w.latest = performance.now();
    setInterval(() => {
      const now = performance.now();
      w.worstLateMs = Math.max(w.worstLateMs, now - w.latest - 10);
      w.latest = now;
    }, 10);
  });
  const started = Date.now();
  await page.evaluate((l) => {
    (window as unknown as { opening: Promise<boolean> }).opening = window.tsuru.loadSequence(l);
  }, link);
  const stop = page.getByRole('button', { name: 'Stop opening' });
  await expect(stop).toBeVisible();
  await expect.poll(() => page.locator('#replay-progress').evaluate((p: HTMLProgressElement) => p.value), { timeout: 60_000 }).toBeGreaterThan(50);
  const progress = await page.locator('#replay-progress').evaluate((p: HTMLProgressElement) => [p.value, p.max]);
  const stopAt = Date.now();
  await stop.click();
  expect(await page.evaluate(() => (window as unknown as { opening: Promise<boolean> }).opening)).toBe(false);
  const stoppedInMs = Date.now() - stopAt;
  await expect(page.locator('#notice')).toContainText('Opening stopped');
  await expect(stop).toBeHidden();
  const worstLateMs = await page.evaluate(() => (window as unknown as { worstLateMs: number }).worstLateMs);
  console.info(
    `stopped at ${progress[0]} / ${progress[1]} steps after ${stopAt - started} ms, ${stoppedInMs} ms after Stop; the main thread's timer ran at worst ${worstLateMs.toFixed(0)} ms late`,
  );
  await tsuruReady(page);
  // The worker stopped the replay itself (between two of its steps): it was not replaced.
  expect(workersStarted).toHaveLength(1);
  expect(await positions(page)).toEqual(mine);
  expect((await steps(page)).length).toBe(1);
  // The same worker folds on.
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 0], [0.5, 1]);
  expect(await page.evaluate(() => window.tsuru.state().faces)).toBe(4);
  expect(log.errors).toEqual([]);
});

test('every gallery model opens by ?model= and plays to its end', async ({ page }) => {
  const log = { errors: [] as string[] };
  page.on('pageerror', (error) => log.errors.push(error.message));
  for (const [k, name] of galleryModels.entries()) {
    await page.goto(`/?model=${name}`);
    if (k > 0) {
      // The model before is autosaved, so opening this one over it asks first.
      await expect(page.getByRole('dialog')).toContainText('Open');
      await page.getByRole('button', { name: 'Open it' }).click();
    }
    // Replayed in the worker, then played through from the start.
    await page.waitForFunction(() => window.tsuru?.steps?.().playing === true);
    if (k === 0) {
      // The first plays to the end on its own, at 4×.
      await page.locator('#step-speed').selectOption('4');
      await expect.poll(() => steps(page), { timeout: 90_000 }).toMatchObject({ playing: false });
      const s = await steps(page);
      expect(s.position).toBe(s.length);
    } else {
      await page.locator('#step-skip').click();
      await expect(page.locator('#step-skip')).toBeHidden();
    }
    await tsuruReady(page);
    const s = await steps(page);
    expect(s.length).toBeGreaterThan(3);
    expect(s.position).toBe(s.length);
    const state = await page.evaluate(() => window.tsuru.state());
    expect(state.operations).toBe(s.length);
    expect(state.maxSpringError).toBeLessThanOrEqual(1e-3);
    expect((await positions(page)).every(Number.isFinite)).toBe(true);
    // Replayed in the worker, played through by the page: the pinned state, bit for bit.
    expect(await positions(page)).toEqual(replayedInNode(name));
    // Captions from the gallery file name the steps.
    await expect(page.locator('#steps button[data-step="1"]')).not.toHaveText(/^1\. Crease$/);
  }
  expect(log.errors).toEqual([]);
});
