// Autosave: every commit is kept locally, so a reload, a crashed tab or a
// closed browser comes back to exactly the same paper and undo history.
//
// What is saved is the operation log and how far along it the paper is (the
// entries past `position` are the redo steps): the state is a deterministic
// function of the log, so a replay restores it bit for bit, and the record
// stays small. Writes are debounced and flushed when the page is hidden or
// closed. A record that does not validate, or does not replay, is never
// thrown away: it is kept under a backup key and the app starts on a fresh
// sheet with a message; when it cannot be kept there, nothing is saved over
// it (the message says so).

import * as v from 'valibot';
import type { RecordedOperation } from './recorded-operation';
import { validateLog } from './share-link';

export interface SavedSession {
  /** The whole log, redo steps included. */
  operations: RecordedOperation[];
  /** How many operations of the log the paper shows (the rest can be redone). */
  position: number;
}

/** The storage under the autosave: IndexedDB in the app, a Map in tests. */
export interface KeyValueStore {
  get(key: string): Promise<unknown>;
  set(key: string, value: unknown): Promise<void>;
}

/**
 * A synchronous store (localStorage in the app) for the last words of a page
 * being closed: an IndexedDB write started in `pagehide` may not finish, a
 * localStorage write does. On load the newer of the two records wins.
 */
export interface SyncKeyValueStore {
  get(key: string): unknown;
  set(key: string, value: unknown): void;
}

export const SESSION_KEY = 'session';
export const BROKEN_KEY = 'session-unreadable';

const recordSchema = v.object({
  format: v.literal(1),
  savedAt: v.number(),
  position: v.pipe(v.number(), v.integer(), v.minValue(0)),
  operations: v.unknown(),
});

export type LoadResult =
  | { kind: 'empty' }
  | { kind: 'restored'; session: SavedSession }
  | { kind: 'unreadable'; message: string };

export class Autosave {
  private pending: SavedSession | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private writing: Promise<void> = Promise.resolve();
  /** An unreadable record that could not be backed up is still under SESSION_KEY: no save may write over it. */
  private guardingUnreadable = false;

  constructor(
    private readonly store: KeyValueStore,
    /** Quiet time before a write (ms). */
    private readonly debounceMs = 400,
    private readonly now: () => number = Date.now,
    private readonly lastWords: SyncKeyValueStore | null = null,
  ) {}

  /** Schedules a save of this session (the latest one wins). */
  save(session: SavedSession): void {
    if (this.guardingUnreadable) return;
    this.pending = { operations: [...session.operations], position: session.position };
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.flush(), this.debounceMs);
  }

  /**
   * Writes what is pending now. `closing` (on `visibilitychange` to hidden and
   * on `pagehide`) also writes it to the synchronous store at once.
   */
  flush({ closing = false } = {}): Promise<void> {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    const session = this.pending;
    this.pending = null;
    if (session) {
      const record = { format: 1, savedAt: this.now(), position: session.position, operations: session.operations };
      if (closing && this.lastWords) {
        try {
          this.lastWords.set(SESSION_KEY, record);
        } catch {
          // full or disabled: the IndexedDB write below still has its chance
        }
      }
      // Started now, not after a microtask: on `pagehide` the page may not get another turn.
      const write = this.store.set(SESSION_KEY, record);
      this.writing = Promise.all([this.writing, write]).then(() => undefined);
    }
    return this.writing;
  }

  private readLastWords(): unknown {
    try {
      return this.lastWords?.get(SESSION_KEY);
    } catch {
      return undefined;
    }
  }

  /** The saved session, if any and readable. */
  async load(): Promise<LoadResult> {
    const raw = newer(await this.store.get(SESSION_KEY), this.readLastWords());
    if (raw === undefined || raw === null) return { kind: 'empty' };
    try {
      const record = v.parse(recordSchema, raw);
      const operations = validateLog(record.operations);
      if (record.position > operations.length) throw new Error('position past the end of the log');
      return { kind: 'restored', session: { operations, position: record.position } };
    } catch (error) {
      const detail = error instanceof Error ? error.message : String(error);
      return { kind: 'unreadable', message: `The fold saved on this device could not be read, so a fresh sheet was started; ${await this.keepAside(raw)} (${detail}).` };
    }
  }

  /**
   * Keeps the saved record under the backup key: one that reads but does not
   * replay (the caller found out). Resolves to what became of it, for the
   * message.
   */
  async setAside(): Promise<string> {
    return this.keepAside(newer(await this.store.get(SESSION_KEY), this.readLastWords()));
  }

  private async keepAside(raw: unknown): Promise<string> {
    try {
      await this.store.set(BROKEN_KEY, raw);
      return 'the saved data is kept';
    } catch {
      this.guardingUnreadable = true;
      return 'the saved data could not be copied aside, so this page saves nothing over it (reload to try again)';
    }
  }
}

/** The record saved later of two (either may be missing or unreadable: a readable one wins then). */
function newer(a: unknown, b: unknown): unknown {
  const savedAt = (r: unknown) => {
    const parsed = v.safeParse(recordSchema, r);
    return parsed.success ? parsed.output.savedAt : -Infinity;
  };
  if (b === undefined || b === null) return a;
  if (a === undefined || a === null) return b;
  return savedAt(b) > savedAt(a) ? b : a;
}

/** A SyncKeyValueStore in localStorage, under a prefix. */
export function localStorageStore(storage: Storage, prefix = 'tsuru:autosave:'): SyncKeyValueStore {
  return {
    get: (key) => {
      const text = storage.getItem(prefix + key);
      if (text === null) return undefined;
      try {
        return JSON.parse(text) as unknown;
      } catch {
        return text; // kept as it is: the loader reports it unreadable and backs it up
      }
    },
    set: (key, value) => storage.setItem(prefix + key, JSON.stringify(value)),
  };
}

/** A KeyValueStore on one IndexedDB object store. */
export function indexedDbStore(databaseName = 'tsuru', storeName = 'autosave'): KeyValueStore {
  const opening = new Promise<IDBDatabase>((resolve, reject) => {
    const request = indexedDB.open(databaseName, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(storeName);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
  const run = <T>(mode: IDBTransactionMode, act: (store: IDBObjectStore) => IDBRequest<T>) =>
    opening.then(
      (db) =>
        new Promise<T>((resolve, reject) => {
          const transaction = db.transaction(storeName, mode);
          const request = act(transaction.objectStore(storeName));
          transaction.oncomplete = () => resolve(request.result);
          transaction.onerror = () => reject(transaction.error);
          transaction.onabort = () => reject(transaction.error);
        }),
    );
  return {
    get: (key) => run('readonly', (store) => store.get(key)),
    set: async (key, value) => {
      await run('readwrite', (store) => store.put(value, key));
    },
  };
}

/**
 * The page's autosave: IndexedDB, with localStorage for the write made as
 * the page closes, flushed whenever the page is hidden or left. Null when
 * the browser keeps no storage (private mode, disabled): nothing is saved.
 */
export function startPageAutosave(win: Window): Autosave | null {
  let autosave: Autosave;
  try {
    if (typeof indexedDB === 'undefined') return null;
    autosave = new Autosave(indexedDbStore(), undefined, undefined, localStorageStore(win.localStorage));
  } catch {
    return null; // storage disabled: the session is not kept
  }
  const flush = () => void autosave.flush({ closing: true }).catch((error: unknown) => console.warn('autosave failed', error));
  win.document.addEventListener('visibilitychange', () => {
    if (win.document.visibilityState === 'hidden') flush();
  });
  win.addEventListener('pagehide', flush);
  return autosave;
}
