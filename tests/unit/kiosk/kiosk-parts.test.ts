// The kiosk's smaller parts: the language, the visitors' folds, the wake lock, the QR code.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { qrPath } from '../../../web/kiosk/qr';
import { chooseLanguage, galleryText, kioskStrings, languages } from '../../../web/kiosk/strings';
import { UNREADABLE_FOLDS_KEY, VisitorFolds, VISITOR_FOLDS_KEY } from '../../../web/kiosk/visitor-folds';
import { keepScreenAwake } from '../../../web/kiosk/wake-lock';
import { galleryModels, parseGallerySequence } from '../../../web/sequence/gallery';
import type { RecordedOperation } from '../../../web/sequence/recorded-operation';
import { readFileSync } from 'node:fs';

describe('the language', () => {
  it('?lang wins, then the first of the browser languages the kiosk has, then English', () => {
    expect(chooseLanguage('ja', ['en-US'])).toBe('ja');
    expect(chooseLanguage(null, ['fr-FR', 'ja-JP', 'en'])).toBe('ja');
    expect(chooseLanguage(null, ['en-GB', 'ja'])).toBe('en');
    expect(chooseLanguage(null, ['de'])).toBe('en');
    expect(chooseLanguage(null, [])).toBe('en');
  });

  it('every string is there in both languages, and differs', () => {
    for (const key of Object.keys(kioskStrings.en) as (keyof typeof kioskStrings.en)[]) {
      for (const language of languages) expect(kioskStrings[language][key], `${language}.${key}`).toBeTruthy();
      if (typeof kioskStrings.en[key] === 'string') expect(kioskStrings.ja[key]).not.toBe(kioskStrings.en[key]);
    }
    expect(kioskStrings.ja.returningIn(7)).toContain('7');
  });

  it('every gallery title and caption has its Japanese', () => {
    for (const name of galleryModels) {
      const sequence = parseGallerySequence(JSON.parse(readFileSync(new URL(`../../../public/gallery/${name}.json`, import.meta.url), 'utf8')));
      for (const text of [sequence.title, ...sequence.steps.map((s) => s.caption)]) {
        expect(galleryText(text, 'ja'), text).not.toBe(text);
        expect(galleryText(text, 'en')).toBe(text);
      }
    }
  });
});

describe("the visitors' folds", () => {
  const crease: RecordedOperation = { kind: 'crease', segments: [0, 0.5, 1, 0.5] };
  const memory = () => {
    const map = new Map<string, unknown>();
    return { map, store: { get: (k: string) => map.get(k), set: (k: string, v: unknown) => void map.set(k, structuredClone(v)) } };
  };

  it('saves a session, replaces its earlier save, keeps the last ones, drops empty folds', () => {
    const { store } = memory();
    let now = 0;
    const folds = new VisitorFolds(store, 3, () => now);
    folds.save('a', 0, [crease]);
    now = 5;
    folds.save('a', 0, [crease, crease]);
    expect(folds.list()).toEqual([{ id: 'a', startedAt: 0, savedAt: 5, operations: [crease, crease] }]);
    for (const id of ['b', 'c', 'd']) folds.save(id, 1, [crease]);
    expect(folds.list().map((f) => f.id)).toEqual(['b', 'c', 'd']);
    folds.save('c', 1, []);
    expect(folds.list().map((f) => f.id)).toEqual(['b', 'd']);
  });

  it('an unreadable list reads as empty, and is kept aside, not saved over', () => {
    const { map, store } = memory();
    map.set(VISITOR_FOLDS_KEY, 'not a list');
    const folds = new VisitorFolds(store);
    expect(folds.list()).toEqual([]);
    folds.save('a', 0, [crease]);
    expect(folds.list()).toHaveLength(1);
    expect(map.get(UNREADABLE_FOLDS_KEY)).toEqual(['not a list']);
  });

  it('whatever the stored list holds, a save keeps every entry: in the list if it reads, aside if not', () => {
    const good = fc.record({ id: fc.string({ maxLength: 8 }), startedAt: fc.nat(), savedAt: fc.nat(), operations: fc.constant([crease]) });
    fc.assert(
      fc.property(fc.array(fc.oneof(good, fc.jsonValue()), { maxLength: 20 }), (entries) => {
        const { map, store } = memory();
        map.set(VISITOR_FOLDS_KEY, entries);
        const folds = new VisitorFolds(store, 100);
        const readable = folds.list();
        folds.save('\u0000new', 0, [crease]);
        const kept = [...(map.get(VISITOR_FOLDS_KEY) as unknown[]), ...((map.get(UNREADABLE_FOLDS_KEY) as unknown[] | undefined) ?? [])];
        for (const entry of entries) expect(kept).toContainEqual(entry);
        expect(folds.list()).toHaveLength(readable.length + 1);
      }),
      { seed: 12, numRuns: 200 },
    );
  });

  it('an entry that does not read leaves the others readable, and is kept aside on the next save', () => {
    const { map, store } = memory();
    const good = { id: 'a', startedAt: 0, savedAt: 1, operations: [crease] };
    const bad = { id: 'b', startedAt: 0, savedAt: 2, operations: [{ kind: 'crease', segments: [9, 9, 9, 9] }] };
    map.set(VISITOR_FOLDS_KEY, [good, bad, 'garbage']);
    const folds = new VisitorFolds(store);
    expect(folds.list()).toEqual([good]);
    folds.save('c', 0, [crease]);
    expect(folds.list().map((f) => f.id)).toEqual(['a', 'c']);
    expect(map.get(UNREADABLE_FOLDS_KEY)).toEqual([bad, 'garbage']);
  });
});

describe('the screen wake lock', () => {
  class Sentinel extends EventTarget {
    released = false;
    async release() {
      this.released = true;
    }
  }
  it('is requested at start and again whenever the page becomes visible', async () => {
    const sentinels: Sentinel[] = [];
    const document = Object.assign(new EventTarget(), { visibilityState: 'visible' as DocumentVisibilityState });
    const navigator = {
      wakeLock: {
        request: async () => {
          const s = new Sentinel();
          sentinels.push(s);
          return s;
        },
      },
    };
    const lock = keepScreenAwake({ navigator, document });
    await Promise.resolve();
    await Promise.resolve();
    expect(lock.held).toBe(true);
    // Hidden: the browser releases the lock.
    document.visibilityState = 'hidden';
    sentinels[0]!.released = true;
    document.dispatchEvent(new Event('visibilitychange'));
    await Promise.resolve();
    expect(lock.held).toBe(false);
    document.visibilityState = 'visible';
    document.dispatchEvent(new Event('visibilitychange'));
    await new Promise((resolve) => setTimeout(resolve, 0));
    expect(lock.granted).toBe(2);
    expect(lock.held).toBe(true);
    lock.dispose();
    expect(sentinels[1]!.released).toBe(true);
  });

  it('says so when the browser has none', () => {
    const messages: string[] = [];
    const lock = keepScreenAwake({ navigator: {}, document: Object.assign(new EventTarget(), { visibilityState: 'visible' as const }) }, (m) => messages.push(m));
    expect(lock.held).toBe(false);
    expect(messages).toEqual([expect.stringMatching(/no Screen Wake Lock/)]);
  });
});

describe('the QR code', () => {
  it('is a square of modules with the quiet zone, finder patterns in three corners', () => {
    const link = 'https://tsuru.example/#v1.' + 'A'.repeat(300);
    const { size, d } = qrPath(link);
    const dark = new Set([...d.matchAll(/M(\d+) (\d+)/g)].map((m) => `${m[1]},${m[2]}`));
    expect(size).toBeGreaterThan(41);
    // Quiet zone: nothing dark in the 4-module border.
    for (const cell of dark) {
      const [x, y] = cell.split(',').map(Number) as [number, number];
      expect(x >= 4 && y >= 4 && x < size - 4 && y < size - 4, cell).toBe(true);
    }
    // The finder patterns: a dark 7-module ring with a dark 3×3 centre, at the three corners.
    for (const [ox, oy] of [[4, 4], [size - 11, 4], [4, size - 11]] as const) {
      for (let k = 0; k < 7; k++) {
        expect(dark.has(`${ox + k},${oy}`)).toBe(true);
        expect(dark.has(`${ox},${oy + k}`)).toBe(true);
      }
      expect(dark.has(`${ox + 1},${oy + 1}`)).toBe(false);
      expect(dark.has(`${ox + 3},${oy + 3}`)).toBe(true);
    }
    expect(qrPath(link)).toEqual({ size, d });
  });
});
