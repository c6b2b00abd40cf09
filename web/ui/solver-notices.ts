// What the page says about the solver worker: that it could not start, that
// it crashed and the paper was restored, or that it kept crashing and gave up.

import type { SolverCrash } from '../solver/client';
import type { Notice } from './notice';

/** Marks the page `data-solver="ready"` once the solver answers, or says why it could not start. */
export function reportSolverStart(hello: Promise<unknown>, notice: Notice, root: HTMLElement = document.documentElement): void {
  hello.then(
    () => {
      root.dataset['solver'] = 'ready';
    },
    (error: unknown) => {
      root.dataset['solver'] = 'failed';
      notice.show(`The solver could not start: ${error instanceof Error ? error.message : String(error)}`, {
        tone: 'error',
        sticky: true,
      });
    },
  );
}

/** The solver crashed: `restored` when the last committed state is back, else `failure` (why the session gave up). */
export function reportSolverCrash(notice: Notice, crash: SolverCrash, restored: boolean, failure: string | null): void {
  console.warn(`solver crashed (${crash.reason}): ${crash.message}`);
  if (restored) {
    notice.show('The solver stopped unexpectedly. The paper was restored to its last committed state.', { tone: 'error' });
  } else {
    notice.show(failure ?? `The solver stopped: ${crash.message}`, { tone: 'error', sticky: true });
  }
}
