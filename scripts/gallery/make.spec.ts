// `npm run gallery`: folds each model of the gallery in the page, by real
// mouse events as a person folds it (tests/e2e/support/models/NAME.ts), and
// writes public/gallery/NAME.json: the operations the page recorded, each
// with the caption of its step. The files are committed;
// tests/unit/gallery.test.ts replays them and pins what they fold to, and
// tests/e2e/gallery-by-hand checks that the gestures still make them.

import { writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { openTsuru } from '../../tests/e2e/support/app';
import { handFolded } from '../../tests/e2e/support/models';

for (const [name, model] of Object.entries(handFolded)) {
  test(name, async ({ page }) => {
    const log = await openTsuru(page);
    const captions = await model.fold(page);
    const operations = await page.evaluate(() => window.tsuru.ops());
    expect(operations, 'one caption per step').toHaveLength(captions.length);
    const state = await page.evaluate(() => window.tsuru.state());
    expect(state.maxSpringError).toBeLessThan(1e-4);
    expect(log.errors).toEqual([]);
    const sequence = { format: 1, name, title: model.title, steps: captions.map((caption, k) => ({ caption, operation: operations[k] })) };
    writeFileSync(new URL(`../../public/gallery/${name}.json`, import.meta.url), `${JSON.stringify(sequence, null, 1)}\n`);
    console.log(`${name}: ${captions.length} steps, ${state.faces} faces, max spring error ${state.maxSpringError.toExponential(2)}`);
  });
}
