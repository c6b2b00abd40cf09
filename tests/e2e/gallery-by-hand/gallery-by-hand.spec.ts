// The gallery is what a person's gestures make: each hand-folded model's
// gestures (tests/e2e/support/models/, what scripts/gallery/make.spec.ts
// folded to write public/gallery/) replayed by real mouse events in the
// page record exactly the committed file's operations, with its captions.
// A change to the tools that changes how a model folds shows up here; then
// `npm run gallery` makes the files again.

import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { parseGallerySequence } from '../../../web/sequence/gallery';
import { openTsuru } from '../support/app';
import { handFolded } from '../support/models';

// The crane takes some 2 minutes on a loaded 2-core machine.
test.describe.configure({ timeout: 420_000 });

for (const [name, model] of Object.entries(handFolded)) {
  test(`${name}: the gestures record the gallery file's operations`, async ({ page }) => {
    const json: unknown = JSON.parse(readFileSync(new URL(`../../../public/gallery/${name}.json`, import.meta.url), 'utf8'));
    const sequence = parseGallerySequence(json);
    const log = await openTsuru(page);
    const captions = await model.fold(page);
    expect(await page.evaluate(() => window.tsuru.ops())).toEqual(sequence.steps.map((s) => s.operation));
    expect(captions).toEqual(sequence.steps.map((s) => s.caption));
    expect(model.title).toBe(sequence.title);
    expect((await page.evaluate(() => window.tsuru.state())).maxSpringError).toBeLessThan(1e-4);
    expect(log.errors).toEqual([]);
  });
}
