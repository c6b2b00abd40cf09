// The seam through which a Tsuru file's fold sequence is opened: Sequences
// (web/sequence/sequences.ts) implements it, replaying the log in the worker
// with one undo entry per operation.

import type { RecordedOperation } from '../sequence/recorded-operation';

export interface SequenceOpener {
  /** Replaces the paper with the sequence; rejects with a message when a step cannot be made (the paper is then unchanged). */
  openSequence(operations: readonly RecordedOperation[], title: string | null): Promise<void>;
}
