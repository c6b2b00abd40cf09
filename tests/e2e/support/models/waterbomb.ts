// The waterbomb base, folded by mouse: the diagonals precreased as
// mountains and the horizontal midline as a valley (chosen on the toolbar),
// then the sheet collapsed by one drag.

import type { Page } from '@playwright/test';
import { drawLine, foldOnto } from '../folding';

export const title = 'Waterbomb base';

export async function fold(page: Page): Promise<string[]> {
  const captions: string[] = [];
  const step = (caption: string) => captions.push(caption);

  await page.locator('#crease-sense').selectOption('mountain');
  await drawLine(page, [0, 0], [1, 1]);
  step('Mountain-crease the diagonal (fold it behind and unfold)');
  await drawLine(page, [1, 0], [0, 1]);
  step('Mountain-crease the other diagonal');
  await page.locator('#crease-sense').selectOption('valley');
  await drawLine(page, [0, 0.5], [1, 0.5]);
  step('Valley-crease the horizontal midline (fold it towards you and unfold)');

  // One drag: the middle of the top edge taken straight down to the middle
  // of the bottom edge. The paper farthest from the press, the bottom
  // triangle, stays on the table; of the flat states that put the pressed
  // point there, the one folding the most precreases: the top half goes
  // behind and the sides fold in along the diagonals (not only the midline).
  await page.locator('#fold-kind').selectOption('collapse');
  await page.keyboard.press('f');
  await foldOnto(page, [0.5, 0.95], [0.5, 0.05]);
  step('Collapse: take the middle of the top edge down to the bottom edge; the sides fold in and the top half goes behind');
  return captions;
}
