// Autosave: debounced writes of the latest session, flushes on demand,
// restores what it wrote, and keeps (never drops) a record it cannot read.

import fc from 'fast-check';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { Autosave, BROKEN_KEY, SESSION_KEY, type KeyValueStore } from '../../../web/sequence/autosave';
import type { RecordedOperation } from '../../../web/sequence/recorded-operation';

class MapStore implements KeyValueStore {
  readonly map = new Map<string, unknown>();
  writes = 0;
  async get(key: string) {
    return structuredClone(this.map.get(key));
  }
  async set(key: string, value: unknown) {
    this.writes++;
    this.map.set(key, structuredClone(value));
  }
}

const crease: RecordedOperation = { kind: 'crease', segments: [0, 0, 1, 1] };
const fold: RecordedOperation = { kind: 'fold', face: [0.25, 0.75], axis: [0.5, 0.5], angle: 18000 };

describe('autosave', () => {
  beforeEach(() => void vi.useFakeTimers());
  afterEach(() => void vi.useRealTimers());

  it('writes once after a burst of commits, with the latest session', async () => {
    const store = new MapStore();
    const autosave = new Autosave(store, 400, () => 1234);
    autosave.save({ operations: [crease], position: 1 });
    autosave.save({ operations: [crease, fold], position: 2 });
    await vi.advanceTimersByTimeAsync(399);
    expect(store.writes).toBe(0);
    await vi.advanceTimersByTimeAsync(1);
    expect(store.writes).toBe(1);
    expect(store.map.get(SESSION_KEY)).toEqual({ format: 1, savedAt: 1234, position: 2, operations: [crease, fold] });
    const restored = await new Autosave(store).load();
    expect(restored).toEqual({ kind: 'restored', session: { operations: [crease, fold], position: 2 } });
  });

  it('flushes at once when asked (the page is being hidden)', async () => {
    const store = new MapStore();
    const autosave = new Autosave(store);
    autosave.save({ operations: [crease, fold], position: 1 });
    await autosave.flush();
    expect(store.writes).toBe(1);
    expect(await autosave.load()).toEqual({ kind: 'restored', session: { operations: [crease, fold], position: 1 } });
    await autosave.flush();
    expect(store.writes).toBe(1);
  });

  it('reports an empty store, and keeps an unreadable record under a backup key', async () => {
    const store = new MapStore();
    expect(await new Autosave(store).load()).toEqual({ kind: 'empty' });
    const broken = { format: 1, savedAt: 1, position: 5, operations: [crease] };
    store.map.set(SESSION_KEY, broken);
    const result = await new Autosave(store).load();
    expect(result.kind).toBe('unreadable');
    expect(store.map.get(BROKEN_KEY)).toEqual(broken);
    store.map.set(SESSION_KEY, { format: 1, savedAt: 1, position: 0, operations: [{ kind: 'crease', segments: [9, 9, 9, 9] }] });
    expect((await new Autosave(store).load()).kind).toBe('unreadable');
  });

  it('refuses a stored log by its length, before reading its entries', async () => {
    const store = new MapStore();
    // A billion holes: reading them one by one would not end in a test's time.
    store.map.set(SESSION_KEY, { format: 1, savedAt: 1, position: 0, operations: new Array(1e9) });
    const result = await new Autosave(store).load();
    expect(result).toMatchObject({ kind: 'unreadable', message: expect.stringMatching(/too many steps/) });
  });

  it('sets a record that reads but does not replay aside, so the next save does not lose it', async () => {
    const store = new MapStore();
    const saved = { format: 1, savedAt: 1, position: 1, operations: [fold] };
    store.map.set(SESSION_KEY, saved);
    const autosave = new Autosave(store, 0);
    expect((await autosave.load()).kind).toBe('restored');
    expect(await autosave.setAside()).toBe('the saved data is kept');
    autosave.save({ operations: [crease], position: 1 });
    await autosave.flush();
    expect(store.map.get(BROKEN_KEY)).toEqual(saved);
    expect(store.map.get(SESSION_KEY)).toMatchObject({ operations: [crease] });
  });

  it('any stored value gives a session, nothing, or a message with the value kept aside; never a throw', async () => {
    const real = { format: 1, savedAt: 1, position: 2, operations: [crease, fold] };
    /** The real record with one of its parts replaced by anything. */
    const mutated = fc.oneof(
      fc.jsonValue(),
      fc.record({ key: fc.constantFrom('format', 'savedAt', 'position', 'operations'), value: fc.jsonValue() }).map(({ key, value }) => ({ ...real, [key]: value })),
      fc.record({ at: fc.nat({ max: 1 }), value: fc.jsonValue() }).map(({ at, value }) => ({ ...real, operations: real.operations.map((op, k) => (k === at ? value : op)) })),
    );
    await fc.assert(
      fc.asyncProperty(mutated, async (raw) => {
        const store = new MapStore();
        store.map.set(SESSION_KEY, raw);
        const result = await new Autosave(store).load();
        if (result.kind === 'unreadable') {
          expect(result.message.length).toBeGreaterThan(0);
          expect(store.map.get(BROKEN_KEY)).toEqual(raw);
        } else if (result.kind === 'restored') {
          expect(result.session.position).toBeLessThanOrEqual(result.session.operations.length);
        }
      }),
      { seed: 12, numRuns: 300 },
    );
  });

  it('saves nothing over an unreadable record it could not back up, and says so', async () => {
    const store = new MapStore();
    store.set = async (key, value) => {
      if (key === BROKEN_KEY) throw new Error('quota');
      store.map.set(key, structuredClone(value));
    };
    const broken = { format: 1, savedAt: 1, position: 9, operations: [crease] };
    store.map.set(SESSION_KEY, broken);
    const autosave = new Autosave(store, 0);
    expect(await autosave.load()).toMatchObject({ kind: 'unreadable', message: expect.stringMatching(/could not be copied aside/) });
    autosave.save({ operations: [crease], position: 1 });
    await autosave.flush();
    expect(store.map.get(SESSION_KEY)).toEqual(broken);
  });
});

describe('autosave when the page closes', () => {
  class SyncMap {
    readonly map = new Map<string, unknown>();
    get(key: string) {
      return structuredClone(this.map.get(key));
    }
    set(key: string, value: unknown) {
      this.map.set(key, structuredClone(value));
    }
  }

  it('writes the last words synchronously, and the newer record wins on load', async () => {
    // An IndexedDB that never finishes writing: the page was closed under it.
    const stuck: KeyValueStore = {
      get: async () => ({ format: 1, savedAt: 10, position: 1, operations: [crease] }),
      set: () => new Promise(() => {}),
    };
    const lastWords = new SyncMap();
    let clock = 20;
    const autosave = new Autosave(stuck, 400, () => clock, lastWords);
    autosave.save({ operations: [crease, fold], position: 2 });
    void autosave.flush({ closing: true });
    expect(lastWords.map.get(SESSION_KEY)).toEqual({ format: 1, savedAt: 20, position: 2, operations: [crease, fold] });
    expect(await new Autosave(stuck, 400, () => clock, lastWords).load()).toEqual({
      kind: 'restored',
      session: { operations: [crease, fold], position: 2 },
    });
    // An older last-words record loses to a newer IndexedDB one.
    clock = 5;
    lastWords.set(SESSION_KEY, { format: 1, savedAt: 5, position: 0, operations: [crease] });
    expect(await new Autosave(stuck, 400, () => clock, lastWords).load()).toEqual({
      kind: 'restored',
      session: { operations: [crease], position: 1 },
    });
  });

  it('a plain flush does not touch the synchronous store', async () => {
    const store = new MapStore();
    const lastWords = new SyncMap();
    const autosave = new Autosave(store, 400, Date.now, lastWords);
    autosave.save({ operations: [crease], position: 1 });
    await autosave.flush();
    expect(lastWords.map.size).toBe(0);
    expect(store.writes).toBe(1);
  });
});
