// What the sequence modules show and ask, as an interface the page implements
// with its widgets (the step list, the notice, the question dialog): the log
// layer knows no widget.

/** A question before something replaces the person's work; the safe answer is `cancel`. */
export interface Question {
  title: string;
  message: string;
  confirm: string;
  cancel: string;
}

export interface SequencesView {
  /** A replay got `done` of `total` steps far; null: it is over. */
  showReplayProgress(done: number | null, total?: number): void;
  /** The captions of the steps shown (a gallery model's), or none. */
  setCaptions(captions: (string | null)[]): void;
  notify(message: string, options?: { tone?: 'info' | 'error'; sticky?: boolean }): void;
  /** Resolves true when the person confirms. */
  ask(question: Question): Promise<boolean>;
}
