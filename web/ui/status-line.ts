// The status line under the toolbar: the paper's faces and creases, and
// whether the solver has settled.

import type { ModelBuffers, RelaxStatus } from '../solver/protocol';

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

/** The status line's text: "loading…" until the first model. */
export function statusText(model: ModelBuffers | null, status: RelaxStatus): string {
  if (!model) return 'loading…';
  const settling = status.stuck ? 'could not settle fully' : status.settled ? 'settled' : 'settling…';
  return `${plural(model.faceCount, 'face')} · ${plural(model.creaseCount, 'crease')} · ${settling}`;
}

export class StatusLine {
  constructor(private readonly element: HTMLElement) {}

  show(model: ModelBuffers | null, status: RelaxStatus): void {
    this.element.textContent = statusText(model, status);
  }
}
