// A gesture between the solver's answer and its commit. A tool's gesture
// changes the paper first (`applyGesture`, `endRotation`) and is committed
// after, maybe only once a question has been answered ("drop the later
// steps?"). Meanwhile the paper may come to rest: that settled state, not
// the one the gesture was answered with, is where its history entry ends.

export type OpenGesture =
  /** No gesture waits for a commit: a settle refines the history's latest entry. */
  | { readonly phase: 'none' }
  /** A gesture changed the paper and waits for its commit; the paper is still moving. */
  | { readonly phase: 'uncommitted' }
  /** The same, and the paper has come to rest at `snapshot` (no `settled` will follow the commit). */
  | { readonly phase: 'settled'; readonly snapshot: Uint8Array };

export const noOpenGesture: OpenGesture = { phase: 'none' };
export const uncommittedGesture: OpenGesture = { phase: 'uncommitted' };
