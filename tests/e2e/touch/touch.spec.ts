// Touch, through Chromium's own touch input (CDP Input.dispatchTouchEvent,
// which the page receives as pointer events of type "touch"): one finger
// draws a fold line; two fingers orbit and zoom the view and make nothing.

import { expect, test, type CDPSession } from '@playwright/test';
import { openTsuru } from '../support/app';
import { affineFit, screenOf, settle } from '../support/folding';

test.use({ hasTouch: true });

type Finger = { x: number; y: number; id: number };

async function touch(cdp: CDPSession, type: 'touchStart' | 'touchMove' | 'touchEnd', fingers: Finger[]): Promise<void> {
  await cdp.send('Input.dispatchTouchEvent', { type, touchPoints: fingers });
}

test('one finger creases; two fingers move the camera and crease nothing', async ({ page }) => {
  await openTsuru(page);
  const cdp = await page.context().newCDPSession(page);

  const a = await screenOf(page, [0.5, 0]);
  const b = await screenOf(page, [0.5, 1]);
  const from = { x: a[0], y: a[1] + 20, id: 1 };
  await touch(cdp, 'touchStart', [from]);
  for (let k = 1; k <= 6; k++) {
    await touch(cdp, 'touchMove', [{ id: 1, x: a[0], y: a[1] + 20 + ((b[1] - 40 - a[1]) * k) / 6 }]);
  }
  await touch(cdp, 'touchEnd', []);
  await settle(page);
  expect(await page.evaluate(() => window.tsuru.state())).toMatchObject({ faces: 2, creases: 1 });

  // Two fingers spreading apart and turning: a pinch-zoom and orbit of the view.
  const corner = await screenOf(page, [1, 1]);
  const c = await screenOf(page, [0.3, 0.3]);
  await touch(cdp, 'touchStart', [{ x: c[0], y: c[1], id: 2 }]);
  await touch(cdp, 'touchStart', [{ x: c[0], y: c[1], id: 2 }, { x: c[0] + 60, y: c[1], id: 3 }]);
  for (let k = 1; k <= 6; k++) {
    await touch(cdp, 'touchMove', [
      { x: c[0] - 10 * k, y: c[1] + 12 * k, id: 2 },
      { x: c[0] + 60 + 10 * k, y: c[1] + 12 * k, id: 3 },
    ]);
  }
  await touch(cdp, 'touchEnd', []);
  await settle(page);
  const moved = await screenOf(page, [1, 1]);
  expect(Math.hypot(moved[0] - corner[0], moved[1] - corner[1])).toBeGreaterThan(10);
  expect(await page.evaluate(() => window.tsuru.state())).toMatchObject({ faces: 2, creases: 1, operations: 1 });
});

test.describe('on a phone-sized screen', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  /** One finger from the sheet point `from` straight to where `to` is seen, in steps. */
  async function swipe(cdp: CDPSession, page: import('@playwright/test').Page, from: readonly [number, number], to: readonly [number, number]) {
    const a = await screenOf(page, from);
    const b = await screenOf(page, to);
    await touch(cdp, 'touchStart', [{ x: a[0], y: a[1], id: 1 }]);
    for (let k = 1; k <= 8; k++) await touch(cdp, 'touchMove', [{ id: 1, x: a[0] + ((b[0] - a[0]) * k) / 8, y: a[1] + ((b[1] - a[1]) * k) / 8 }]);
    await touch(cdp, 'touchEnd', []);
    await settle(page);
  }

  /**
   * A finger's tap on a button, a moment after the last swipe as a person's
   * comes, until `done` says it took: Chromium may swallow a tap that follows
   * a fling, and a person taps again.
   */
  async function tap(page: import('@playwright/test').Page, selector: string, done: () => Promise<boolean>) {
    await page.waitForTimeout(800);
    await expect(async () => {
      await page.locator(selector).tap();
      await settle(page);
      expect(await done()).toBe(true);
    }).toPass({ timeout: 20_000 });
  }
  const pressed = (page: import('@playwright/test').Page, selector: string, value: boolean) => async () =>
    (await page.locator(selector).getAttribute('aria-pressed')) === String(value);

  test('a finger creases and folds flat, the toolbar folds behind, and the model turns over', async ({ page }) => {
    await openTsuru(page);
    const cdp = await page.context().newCDPSession(page);
    await swipe(cdp, page, [0, 0.5], [1, 0.5]);
    expect(await page.evaluate(() => window.tsuru.state())).toMatchObject({ faces: 2, creases: 1 });
    // With Behind pressed (no Shift on a phone), the top half dragged onto the bottom one goes behind: a mountain fold.
    await tap(page, '#fold-behind', pressed(page, '#fold-behind', true));
    await swipe(cdp, page, [0.5, 0.95], [0.5, 0.05]);
    expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'hingeFold', angle: -18000 });
    await tap(page, '#fold-behind', pressed(page, '#fold-behind', false));
    // A crease through both layers, then the right half folded onto the left towards the viewer: a valley fold.
    await tap(page, '#tool-crease', pressed(page, '#tool-crease', true));
    await swipe(cdp, page, [0.5, 0], [0.5, 0.5]);
    await swipe(cdp, page, [0.95, 0.25], [0.05, 0.25]);
    expect((await page.evaluate(() => window.tsuru.ops())).at(-1)).toMatchObject({ kind: 'hingeFold', angle: 18000 });
    await tap(page, '#turn-over', async () => (await page.evaluate(() => window.tsuru.ops())).at(-1)?.kind === 'turnOver');
    expect((await page.evaluate(() => window.tsuru.ops())).map((op) => op.kind)).toEqual(['crease', 'hingeFold', 'crease', 'hingeFold', 'turnOver']);
  });

  // A quick swipe's end is a fling to Chromium (even on the paper, which never scrolls), and a tap
  // during that fling only stops it, with no click, unless the page consumes the swipe's moves
  // (input-wiring.ts). The crane by touch lost its first turn-over this way, so its collapse went wrong.
  test('a single tap on a button just after a swipe takes', async ({ page }) => {
    await openTsuru(page);
    const cdp = await page.context().newCDPSession(page);
    const kinds = async () => (await page.evaluate(() => window.tsuru.ops())).map((op) => op.kind);
    await swipe(cdp, page, [0, 0.5], [1, 0.5]);
    await page.locator('#turn-over').tap();
    await expect.poll(kinds, { timeout: 3000 }).toEqual(['crease', 'turnOver']);
    await settle(page);
    await swipe(cdp, page, [0.5, 0.95], [0.5, 0.05]);
    expect(await kinds()).toEqual(['crease', 'turnOver', 'hingeFold']);
    await page.locator('#turn-over').tap();
    await expect.poll(kinds, { timeout: 3000 }).toEqual(['crease', 'turnOver', 'hingeFold', 'turnOver']);
  });

  // The steps' player was wider than a phone, and the body (overflow: hidden, still scrollable by a
  // script) was scrolled sideways by the step list's scrollIntoView and again by a tap on the toolbar:
  // the canvas moved under the finger between looking and pressing (the crane by touch's kite crease
  // missed its corner by 11 px).
  test('the page stays put: no step or tap scrolls it sideways', async ({ page }) => {
    await openTsuru(page);
    const cdp = await page.context().newCDPSession(page);
    const layout = () =>
      page.evaluate(() => ({
        canvasLeft: document.querySelector('#paper')!.getBoundingClientRect().left,
        bodyScroll: document.body.scrollLeft,
        playerRight: document.querySelector('#sequence .player')!.getBoundingClientRect().right,
        corner: window.tsuru.screenOf([0, 0]),
      }));
    const start = await layout();
    expect(start).toMatchObject({ canvasLeft: 0, bodyScroll: 0 });
    expect(start.playerRight).toBeLessThanOrEqual(390);
    await swipe(cdp, page, [0, 0.5], [1, 0.5]);
    await page.locator('#tool-crease').tap();
    await page.locator('#tool-crease').tap();
    await page.locator('#step-speed').tap();
    await page.keyboard.press('Escape');
    await settle(page);
    expect(await layout()).toEqual(start);
  });

  /** The kinds of the steps made so far, a compound fold's by what it is. */
  const stepKinds = async (page: import('@playwright/test').Page) =>
    (await page.evaluate(() => window.tsuru.ops())).map((op) => (op.kind === 'compoundFold' ? op.fold : op.kind));

  /** One finger from the table point `from` straight to `to` (world xy), seen through the fit of three vertices whose places are known. */
  async function swipeTable(cdp: CDPSession, page: import('@playwright/test').Page, fit: (p: readonly number[]) => [number, number], from: readonly [number, number], to: readonly [number, number]) {
    const [a, b] = [fit(from), fit(to)];
    await touch(cdp, 'touchStart', [{ x: a[0], y: a[1], id: 1 }]);
    for (let k = 1; k <= 12; k++) await touch(cdp, 'touchMove', [{ id: 1, x: a[0] + ((b[0] - a[0]) * k) / 12, y: a[1] + ((b[1] - a[1]) * k) / 12 }]);
    await touch(cdp, 'touchEnd', []);
    await settle(page);
  }

  test('the rabbit-ear fold by one finger', async ({ page }) => {
    await openTsuru(page);
    const cdp = await page.context().newCDPSession(page);
    const kinds = () => stepKinds(page);
    // The square folded in half along a diagonal (the corner (1, 1) onto the origin).
    await swipe(cdp, page, [1, 0], [0, 1]);
    await swipe(cdp, page, [0.9, 0.9], [0.1, 0.1]);
    expect(await kinds()).toEqual(['crease', 'hingeFold']);
    // A rabbit ear: a leg dragged towards the diagonal, to where its point lands.
    await page.locator('#fold-kind').selectOption('rabbitEar');
    const table = async (): Promise<(p: readonly number[]) => [number, number]> =>
      affineFit([[0, 0], [1, 0], [0, 1]], [await screenOf(page, [0, 0]), await screenOf(page, [1, 0]), await screenOf(page, [0, 1])]);
    const R = (2 - Math.SQRT2) / 2;
    const along = [R - 1, R].map((x) => x / Math.hypot(R - 1, R)) as [number, number];
    const t = (0.5 - 1) * along[0] + 0.05 * along[1];
    await swipeTable(cdp, page, await table(), [0.5, 0.05], [2 * (1 + t * along[0]) - 0.5, 2 * (t * along[1]) - 0.05]);
    expect((await kinds()).slice(-2)).toEqual(['crease', 'rabbitEar']);
    const tip = await page.evaluate(() => window.tsuru.exportFold()).then((file) => {
      const v = file.vertices_coords!.findIndex((c) => c[0] === 0 && c[1] === 0);
      return file.file_frames[0]!.vertices_coords![v]!;
    });
    expect(Math.hypot(tip[0]! - (1 - Math.SQRT1_2), tip[1]! - Math.SQRT1_2)).toBeLessThan(1e-4);
  });

  test('the squash fold by one finger', async ({ page }) => {
    await openTsuru(page);
    const cdp = await page.context().newCDPSession(page);
    const kinds = () => stepKinds(page);
    // The square folded in half twice: the corner (1, 1) onto the origin, then (1, 0) onto (0, 1).
    await swipe(cdp, page, [1, 0], [0, 1]);
    await swipe(cdp, page, [0.9, 0.9], [0.1, 0.1]);
    await tap(page, '#tool-crease', pressed(page, '#tool-crease', true));
    await swipe(cdp, page, [0, 0], [0.5, 0.5]);
    await swipe(cdp, page, [0.7, 0.1], [0.1, 0.7]);
    expect(await kinds()).toEqual(['crease', 'hingeFold', 'crease', 'hingeFold']);
    await page.locator('#fold-kind').selectOption('squash');
    const folded = affineFit([[0, 0], [0, 1], [0.5, 0.5]], [await screenOf(page, [0, 0]), await screenOf(page, [1, 0]), await screenOf(page, [0.5, 0.5])]);
    await swipeTable(cdp, page, folded, [0.1, 0.3], [0.3, 0.1]);
    expect((await kinds()).slice(-2)).toEqual(['crease', 'squash']);
    const opened = await page.evaluate(() => window.tsuru.exportFold()).then((file) => {
      const v = file.vertices_coords!.findIndex((c) => c[0] === 1 && c[1] === 0);
      return file.file_frames[0]!.vertices_coords![v]!;
    });
    expect(Math.hypot(opened[0]!, opened[1]!)).toBeLessThan(1e-4);
  });
});
