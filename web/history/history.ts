// Undo and redo: one entry per gesture, each the operation (as data) and the
// solver's snapshots before and after it. Undo loads `before`, redo loads
// `after`, so both restore the paper bit for bit (snapshots hold f64
// positions) without replaying anything. The operations alone, in order, are
// the log that replay and share links are made of.
//
// Snapshots are copied in and out: the solver client transfers the buffers it
// sends, which would otherwise empty the history's own copies.

import type { RecordedOperation } from '../sequence/recorded-operation';

export interface HistoryEntry {
  readonly operation: RecordedOperation;
  readonly before: Uint8Array;
  readonly after: Uint8Array;
}

/** The serialised operation log: what replay and share links read. */
export interface OperationLog {
  version: 1;
  operations: RecordedOperation[];
}

export class History {
  private readonly done: HistoryEntry[] = [];
  private readonly undone: HistoryEntry[] = [];
  private currentSnapshot: Uint8Array;
  /** Whether the paper is still settling after the latest commit (its `after` may be refined). */
  private settling = false;

  constructor(
    initial: Uint8Array,
    private readonly onChange: (history: History) => void = () => {},
  ) {
    this.currentSnapshot = initial.slice();
  }

  get canUndo(): boolean {
    return this.done.length > 0;
  }

  get canRedo(): boolean {
    return this.undone.length > 0;
  }

  get undoCount(): number {
    return this.done.length;
  }

  get redoCount(): number {
    return this.undone.length;
  }

  /** Every step of the sequence, done and undone: the length of the step list. */
  get stepCount(): number {
    return this.done.length + this.undone.length;
  }

  /** A copy of the state the paper is in, as far as the history knows: the start of the next gesture. */
  get current(): Uint8Array {
    return this.currentSnapshot.slice();
  }

  /** The applied entries, oldest first. */
  get entries(): readonly HistoryEntry[] {
    return this.done;
  }

  /** The operations that made the current state, oldest first. */
  get operations(): RecordedOperation[] {
    return this.done.map((entry) => entry.operation);
  }

  /** Records a gesture: `after` is the solver's snapshot right after it. Redo is cleared. */
  commit(operation: RecordedOperation, after: Uint8Array): HistoryEntry {
    const entry: HistoryEntry = { operation, before: this.currentSnapshot, after: after.slice() };
    this.done.push(entry);
    this.undone.length = 0;
    this.currentSnapshot = entry.after;
    this.settling = true;
    this.onChange(this);
    return entry;
  }

  /**
   * The solver settled (its `settled` event carried a snapshot). After a
   * commit, the settled state replaces the entry's `after`, so that redo
   * lands where the paper came to rest rather than mid-relaxation; after an
   * undo or redo the loaded snapshot stays as it was. Returns whether the
   * entry was refined.
   */
  settle(snapshot: Uint8Array): boolean {
    if (!this.settling) return false;
    this.settling = false;
    const last = this.done.pop();
    if (!last) return false;
    const refined: HistoryEntry = { ...last, after: snapshot.slice() };
    this.done.push(refined);
    this.currentSnapshot = refined.after;
    return true;
  }

  /** A copy of the state before the first step. */
  get initialState(): Uint8Array {
    return this.initialSnapshot().slice();
  }

  private initialSnapshot(): Uint8Array {
    const first = this.done[0] ?? this.undone[this.undone.length - 1];
    return first ? first.before : this.currentSnapshot;
  }

  /** The snapshot to load to undo the latest entry (a copy), or null. */
  undo(): Uint8Array | null {
    return this.move(this.done, this.undone, 'before');
  }

  /** The snapshot to load to redo the latest undone entry (a copy), or null. */
  redo(): Uint8Array | null {
    return this.move(this.undone, this.done, 'after');
  }

  /** Moves the latest entry of `from` onto `to`; the state is then its `side` snapshot (a copy is returned). */
  private move(from: HistoryEntry[], to: HistoryEntry[], side: 'before' | 'after'): Uint8Array | null {
    const entry = from.pop();
    if (!entry) return null;
    to.push(entry);
    this.currentSnapshot = entry[side];
    this.settling = false;
    this.onChange(this);
    return entry[side].slice();
  }

  /** Forgets everything, starting again from `initial` (a new sheet, a loaded file). */
  reset(initial: Uint8Array): void {
    this.done.length = 0;
    this.undone.length = 0;
    this.currentSnapshot = initial.slice();
    this.settling = false;
    this.onChange(this);
  }

  /** Every entry, redo steps included, oldest first: the whole sequence a step list shows. */
  get allEntries(): readonly HistoryEntry[] {
    return [...this.done, ...[...this.undone].reverse()];
  }

  /**
   * Starts again from `initial` with a whole sequence already made: `steps`
   * are the operations with the state after each, and the paper shows the
   * first `position` of them (the rest can be redone).
   */
  replaceWith(initial: Uint8Array, steps: readonly { operation: RecordedOperation; after: Uint8Array }[], position: number): void {
    if (position < 0 || position > steps.length) throw new RangeError(`step ${position} is not in a sequence of ${steps.length}`);
    const entries: HistoryEntry[] = [];
    let before: Uint8Array = initial.slice();
    for (const step of steps) {
      const entry: HistoryEntry = { operation: step.operation, before, after: step.after.slice() };
      entries.push(entry);
      before = entry.after;
    }
    this.done.length = 0;
    this.done.push(...entries.slice(0, position));
    this.undone.length = 0;
    this.undone.push(...entries.slice(position).reverse());
    this.currentSnapshot = position > 0 ? entries[position - 1]!.after : initial.slice();
    this.settling = false;
    this.onChange(this);
  }

  /** Moves to step `n` of the whole sequence (0: the sheet before the first); returns the snapshot to load. */
  goto(n: number): Uint8Array {
    const total = this.stepCount;
    if (!Number.isInteger(n) || n < 0 || n > total) throw new RangeError(`step ${n} is not in a sequence of ${total}`);
    while (this.done.length > n) this.undone.push(this.done.pop()!);
    while (this.done.length < n) this.done.push(this.undone.pop()!);
    this.currentSnapshot = n > 0 ? this.done[n - 1]!.after : this.initialSnapshot();
    this.settling = false;
    this.onChange(this);
    return this.currentSnapshot.slice();
  }

  /** The operation log of the current state (undone entries are not part of it). */
  toJSON(): OperationLog {
    return { version: 1, operations: this.operations };
  }
}
