// The drinking cup, folded by mouse: a diagonal book fold, the two corners
// folded across, the flaps down in front and behind.

import type { Page } from '@playwright/test';
import { drawLine, foldOnto } from '../folding';

export const title = 'Drinking cup';

/** √2 − 1: where the first corner's fold line meets the right edge. */
const s = Math.SQRT2 - 1;
/** A hair off the diagonal, on the layer beneath: aimed there, a line's end snaps onto the diagonal's point square to it. */
const d = 0.004;

export async function fold(page: Page): Promise<string[]> {
  const captions: string[] = [];
  const step = (caption: string) => captions.push(caption);

  await drawLine(page, [0, 0], [1, 1]);
  step('Draw the diagonal');
  await foldOnto(page, [0.1, 0.9], [0.9, 0.1]);
  step('Valley-fold the top left half over onto the other: a triangle');

  // The top corner (1, 1) folds so that the edge below it comes to lie
  // parallel to the fold at the bottom: the line from (1, √2 − 1) on the
  // right edge to the diagonal, each end snapped onto its edge.
  await page.keyboard.press('c');
  await drawLine(page, [1, s], [1 - s + d, 1 - s - d], [0, 0]);
  step('Draw a line across the top corner');
  await foldOnto(page, [0.97, 0.95], [1 - s + 0.01, 0.03]);
  step('Valley-fold the top corner down to the bottom edge');

  // The left corner's line runs from the first corner's tip (a vertex now)
  // to the diagonal (it also halves the angle there): its tip lands where
  // the first corner's line meets the right edge.
  await page.keyboard.press('c');
  await drawLine(page, [1, 1], [s + d, s - d], [0, 0]);
  step("Draw a line across the left corner, from the first corner's tip");
  await foldOnto(page, [0.05, 0.02], [0.98, s - 0.02]);
  step('Valley-fold the left corner across to the right edge');

  // The top: the line between the two corners' tips, through both layers left above them.
  await page.keyboard.press('c');
  await drawLine(page, [1, 1], [0, 0], [0, 0]);
  step("Draw a line between the two corners' tips");
  // The front layer's point, at (1, 0) on the table, folded down over the corners.
  await foldOnto(page, [0.02, 0.98], [0.606, 0.394]);
  step('Valley-fold the front flap of the right angle over the corners');
  await foldOnto(page, [0.98, 0.02], [0.606, 0.394], { shift: true });
  step('Mountain-fold the back flap behind: the cup');
  return captions;
}
