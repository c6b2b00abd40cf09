// The crane (折鶴), folded by mouse from its standard diagram
// (/work/shared/docs/crane.md), the gestures of ../crane.ts: precreases and
// the square base in one drag, the petal folds front and back (the bird
// base), the legs narrowed, the neck and tail and the head inside-reverse-
// folded, the wings folded down and opened each its own way.

import { expect, type Page } from '@playwright/test';
import { birdOf, birdToCrane, petalFold, precreaseAndCollapse, turnOver, type CraneStep } from '../crane';

export const title = 'Crane (折鶴)';

export async function fold(page: Page): Promise<string[]> {
  const captions: string[] = [];
  let recorded = 0;
  /** The captions of the operations the step just made, one each. */
  const made = async (names: readonly string[]): Promise<void> => {
    const ops = (await page.evaluate(() => window.tsuru.ops())).length;
    expect(ops - recorded, `one caption per operation of "${names[0]}"`).toBe(names.length);
    recorded = ops;
    captions.push(...names);
  };

  await precreaseAndCollapse(page);
  await made([
    'Valley-crease the diagonal (fold it towards you and unfold)',
    'Valley-crease the other diagonal',
    'Mountain-crease the vertical centre line (fold it behind and unfold)',
    'Mountain-crease the horizontal centre line',
    'Collapse into the square base: one corner taken down onto the opposite one, the sides folding in',
  ]);
  await petalFold(page, 'front');
  await made([
    'The petal fold\'s lines: the lower edges to the centre line, the top triangle down (creased through every layer)',
    'Petal-fold the front: its bottom corner lifted up, the sides folding in',
  ]);
  await turnOver(page, '6 turn over');
  await made(['Turn over']);
  await petalFold(page, 'back');
  await made(['Petal-fold the back the same way: the bird base']);
  const steps: Record<CraneStep, readonly string[]> = {
    'narrow front': [
      'Draw the line narrowing one leg: from the bottom point, halving the angle',
      'Draw the other leg\'s line',
      'Narrow the leg: its lower edge to the centre line',
      'Narrow the other leg',
    ],
    'narrow back': ['Turn over', 'Narrow the legs behind the same way', 'And the other'],
    tail: ['Draw the tail\'s line across one leg', 'Inside-reverse-fold the tail up'],
    neck: ['Draw the neck\'s line across the other leg', 'Inside-reverse-fold the neck up'],
    head: ['Draw the head\'s line across the neck\'s tip', 'Inside-reverse-fold the head down'],
    wings: ['Draw the wings\' line across the body', 'Fold the front wing down and open it square to the body', 'Turn over', 'Open the back wing the same way: the crane'],
  };
  await birdToCrane(page, await birdOf(page), (step) => made(steps[step]));
  return captions;
}
