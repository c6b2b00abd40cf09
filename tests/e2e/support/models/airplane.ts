// The paper airplane (the dart), folded by mouse: the centre line, the top
// corners to it, the new edges to it, in half behind, and the wings lifted
// square to the body, one towards you and one behind.

import type { Page } from '@playwright/test';
import { drawLine, foldOnto, foldUntil, footOn, mirrored } from '../folding';

export const title = 'Paper airplane';

/** tan 22.5°: where the edges folded to the centre line meet the bottom edge, from it. */
const t = Math.tan(Math.PI / 8);

export async function fold(page: Page): Promise<string[]> {
  const captions: string[] = [];
  const step = (caption: string) => captions.push(caption);
  /** A flat fold along the line through sheet points a and b: the sheet point `press` dragged onto where the fold puts it. */
  const foldAcross = (press: [number, number], a: [number, number], b: [number, number], options: { shift?: boolean } = {}) =>
    foldOnto(page, press, mirrored(press, a, b), options);

  await drawLine(page, [0.5, 0], [0.5, 1]);
  step('Draw the centre line');

  await page.keyboard.press('c');
  await drawLine(page, [0.5, 1], [0, 0.5]);
  step('Draw a line from the top middle to the middle of the left edge');
  await foldAcross([0.05, 0.93], [0.5, 1], [0, 0.5]);
  step('Valley-fold the top left corner to the centre line');
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 1], [1, 0.5]);
  step('Draw a line from the top middle to the middle of the right edge');
  await foldAcross([0.95, 0.93], [0.5, 1], [1, 0.5]);
  step('Valley-fold the top right corner to the centre line');

  // From the nose, halving the angle between the new edge and the centre line (the line snaps to it).
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 1], [0.5 - t, 0], [0, 0]);
  step('Draw a line from the nose halving the angle at the left');
  await foldAcross([0.03, 0.3], [0.5, 1], [0.5 - t, 0]);
  step('Valley-fold the left edge to the centre line');
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 1], [0.5 + t, 0], [0, 0]);
  step('Draw a line from the nose halving the angle at the right');
  await foldAcross([0.97, 0.3], [0.5, 1], [0.5 + t, 0]);
  step('Valley-fold the right edge to the centre line');

  // In half along the centre line, the left half behind (Shift), the flaps outside.
  await foldAcross([0.3, 0.1], [0.5, 0], [0.5, 1], { shift: true });
  step('Mountain-fold in half along the centre line, the left half behind');

  // The wings: a line from the nose to the middle of the bottom edge, through every layer.
  await page.keyboard.press('c');
  await drawLine(page, [0.5, 1], [0.5 + t / 2, 0], [0, 0]);
  step('Draw the wing line, from the nose to the middle of the bottom edge');
  const nose: [number, number] = [0.5, 1];
  const wing: [number, number] = [0.5 + t / 2, 0];
  await foldUntil(page, [0.8, 0.1], footOn([0.8, 0.1], nose, wing), 90);
  step('Valley-fold the near wing up to stand square');
  // The far wing's press, seen now that the near wing stands: the same place on the other half of the sheet.
  const farWing: [number, number] = [0.5 - t / 2, 0];
  await foldUntil(page, [0.2, 0.1], footOn([0.2, 0.1], nose, farWing), 90, { shift: true });
  step('Mountain-fold the far wing down behind to stand square: the dart');
  return captions;
}
