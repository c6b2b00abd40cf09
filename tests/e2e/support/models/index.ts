// The gallery's models as a person folds them: each one's gestures (real
// mouse events and the toolbar, from the view the page opens with), in step
// order. scripts/gallery/make.spec.ts folds them to write public/gallery/;
// tests/e2e/gallery-by-hand replays them against those files.

import type { Page } from '@playwright/test';
import * as airplane from './airplane';
import * as crane from './crane';
import * as cup from './cup';
import * as waterbomb from './waterbomb';

export interface HandFoldedModel {
  title: string;
  /** Folds the model on a fresh sheet; resolves to each step's caption, in step order. */
  fold(page: Page): Promise<string[]>;
}

/** Every model of the gallery, folded by hand. */
export const handFolded: Record<'airplane' | 'cup' | 'waterbomb' | 'crane', HandFoldedModel> = { airplane, cup, waterbomb, crane };
