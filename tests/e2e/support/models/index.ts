// The gallery's models as a person folds them: each one's gestures (real
// mouse events and the toolbar, from the view the page opens with), in step
// order. scripts/gallery/make.spec.ts folds them to write public/gallery/;
// tests/e2e/gallery-by-hand replays them against those files.

import type { Page } from '@playwright/test';
import * as airplane from './airplane';
import * as cup from './cup';
import * as waterbomb from './waterbomb';

export interface HandFoldedModel {
  title: string;
  /** Folds the model on a fresh sheet; resolves to each step's caption, in step order. */
  fold(page: Page): Promise<string[]>;
}

/**
 * The models folded by hand. The crane is not here yet: it is still made by
 * scripts/gallery/make.mjs until its hand steps (petal folds) are gestures.
 */
export const handFolded: Record<'airplane' | 'cup' | 'waterbomb', HandFoldedModel> = { airplane, cup, waterbomb };
