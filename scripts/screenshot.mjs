#!/usr/bin/env node
// Takes the README's screenshot (public/screenshot.png) from the production
// build: `npm run build && node scripts/screenshot.mjs`. The gallery's crane
// is played to its end, then the view is orbited a little with a right-drag,
// as a person would.

import { join } from 'node:path';
import { repoRoot } from './setup.mjs';
import { launchChromium, startPreview } from './lib/browser.mjs';

const out = join(repoRoot, 'public', 'screenshot.png');
const server = await startPreview();
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: 960, height: 640 } });
  // The crane from the gallery, played to its last step.
  await page.goto(`${server.url}?model=crane`);
  await page.waitForFunction(() => window.tsuru?.steps?.().playing === true);
  await page.click('#step-skip');
  await page.evaluate(() => window.tsuru.ready());
  const box = await page.locator('canvas#paper').boundingBox();
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(x - 90, y - 150, { steps: 12 });
  await page.mouse.up({ button: 'right' });
  for (let k = 0; k < 1; k++) await page.mouse.wheel(0, -200);
  // Off the canvas: no hover guide in the picture; and the notices gone.
  await page.mouse.move(2, 2);
  await page.locator('#notice').waitFor({ state: 'hidden', timeout: 15_000 }).catch(() => {});
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await server.close();
}
