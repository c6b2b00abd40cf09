// Kiosk mode in the e2e tests: the page opened with Playwright's fake clock
// installed first (its time still flows by itself; fastForward jumps it for
// the idle timer), and the exhibit's state read from window.tsuru.kiosk.

import { expect, type Page } from '@playwright/test';
import type { TsuruKioskApi } from '../../../web/kiosk/kiosk-api';
import type { ConsoleLog } from './app';

export type KioskState = ReturnType<TsuruKioskApi['state']>;

export async function openKiosk(page: Page, query = '', { clock = true } = {}): Promise<ConsoleLog> {
  const log: ConsoleLog = { errors: [] };
  page.on('console', (message) => {
    if (message.type() === 'error') log.errors.push(message.text());
  });
  page.on('pageerror', (error) => log.errors.push(`${error.name}: ${error.message}`));
  if (clock) await page.clock.install();
  await page.goto(`/?kiosk${query}`);
  await page.waitForFunction(() => typeof window.tsuru?.kiosk?.state === 'function');
  return log;
}

export function kioskState(page: Page): Promise<KioskState> {
  return page.evaluate(() => window.tsuru.kiosk!.state());
}

/** Waits until the attract loop has shown step `step` (or later) of a model. */
export async function attractAtStep(page: Page, step: number): Promise<void> {
  await expect
    .poll(async () => {
      const state = await kioskState(page);
      return state.phase === 'attract' && state.model !== null && state.step >= step;
    }, { timeout: 30_000 })
    .toBe(true);
}

/** A visitor session, waited for (the fresh sheet loaded). */
export async function inSession(page: Page): Promise<void> {
  await expect.poll(async () => (await kioskState(page)).phase, { timeout: 20_000 }).toBe('visitor');
  await page.evaluate(() => window.tsuru.ready());
}
