// What visitors folded, kept on the kiosk's machine apart from the normal
// autosave: the attract loop never restores a visitor's fold, a restart of
// the exhibit starts in the attract loop, and the list is there for the
// operator (the last `keep` sessions, newest last, in localStorage).

import * as v from 'valibot';
import type { SyncKeyValueStore } from '../sequence/autosave';
import type { RecordedOperation } from '../sequence/recorded-operation';
import { validateLog } from '../sequence/share-link';

export const VISITOR_FOLDS_KEY = 'visitor-folds';
/** Where entries of the list that do not read are kept (for the operator), instead of being saved over. */
export const UNREADABLE_FOLDS_KEY = 'visitor-folds-unreadable';

export interface VisitorFold {
  id: string;
  startedAt: number;
  savedAt: number;
  operations: RecordedOperation[];
}

const foldSchema = v.object({ id: v.pipe(v.string(), v.maxLength(64)), startedAt: v.number(), savedAt: v.number(), operations: v.unknown() });

/** One fold of the stored list, checked as a link's log is; null when it does not read. */
function readFold(entry: unknown): VisitorFold | null {
  const parsed = v.safeParse(foldSchema, entry, { abortEarly: true });
  if (!parsed.success) return null;
  try {
    return { ...parsed.output, operations: validateLog(parsed.output.operations) };
  } catch {
    return null;
  }
}

export class VisitorFolds {
  constructor(
    private readonly store: SyncKeyValueStore,
    private readonly keep = 50,
    private readonly now: () => number = Date.now,
  ) {}

  /** The folds kept, oldest first; those that do not read are left out (and kept aside on the next save). */
  list(): VisitorFold[] {
    return this.read().folds;
  }

  /** The stored list: the entries that read, and the rest (the whole value when it is not a list). */
  private read(): { folds: VisitorFold[]; unreadable: unknown[] } {
    let raw: unknown;
    try {
      raw = this.store.get(VISITOR_FOLDS_KEY);
    } catch {
      return { folds: [], unreadable: [] };
    }
    if (raw === undefined || raw === null) return { folds: [], unreadable: [] };
    // The list is never longer than `keep`: a longer one is not ours, and is kept whole.
    if (!Array.isArray(raw) || raw.length > this.keep) return { folds: [], unreadable: [raw] };
    const folds: VisitorFold[] = [];
    const unreadable: unknown[] = [];
    for (const entry of raw) {
      const fold = readFold(entry);
      if (fold) folds.push(fold);
      else unreadable.push(entry);
    }
    return { folds, unreadable };
  }

  /**
   * Saves a session's fold (replacing its earlier save); an empty fold is not
   * kept. Entries of the list that do not read are moved under
   * UNREADABLE_FOLDS_KEY first; when they cannot be, nothing is written.
   */
  save(id: string, startedAt: number, operations: readonly RecordedOperation[]): void {
    const { folds: stored, unreadable } = this.read();
    const others = stored.filter((fold) => fold.id !== id);
    const folds =
      operations.length > 0 ? [...others, { id, startedAt, savedAt: this.now(), operations: [...operations] }] : others;
    try {
      if (unreadable.length > 0) {
        const aside = this.store.get(UNREADABLE_FOLDS_KEY);
        this.store.set(UNREADABLE_FOLDS_KEY, [...(Array.isArray(aside) ? aside : aside === undefined ? [] : [aside]), ...unreadable].slice(-this.keep));
        console.warn(`${unreadable.length} stored visitor fold(s) could not be read; kept under ${UNREADABLE_FOLDS_KEY}`);
      }
      this.store.set(VISITOR_FOLDS_KEY, folds.slice(-this.keep));
    } catch (error) {
      console.warn('the visitor fold could not be saved', error);
    }
  }
}
