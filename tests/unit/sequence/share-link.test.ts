// Share links: encode∘decode is the identity on valid logs, and whatever
// text arrives — random, mutated, hostile — decoding gives a log or a
// ShareLinkError, nothing else.

import fc from 'fast-check';
import { deflateSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { GRID, type RecordedOperation } from '../../../web/sequence/recorded-operation';
import {
  decodeShareFragment,
  encodeLog,
  encodeShareFragment,
  MAX_FRAGMENT_LENGTH,
  ShareLinkError,
  type ShareLinkProblem,
  validateLog,
} from '../../../web/sequence/share-link';

const gridUnit = fc.integer({ min: 0, max: GRID }).map((n) => n / GRID);
const gridAny = fc.integer({ min: -4 * GRID, max: 4 * GRID }).map((n) => n / GRID);

const operation: fc.Arbitrary<RecordedOperation> = fc.oneof(
  fc
    .array(fc.tuple(gridUnit, gridUnit, gridUnit, gridUnit), { minLength: 1, maxLength: 12 })
    .map((segments) => ({ kind: 'crease' as const, segments: segments.flat() })),
  fc.record({
    kind: fc.constant('fold' as const),
    face: fc.tuple(gridUnit, gridUnit),
    axis: fc.tuple(gridUnit, gridUnit),
    angle: fc.integer({ min: -18000, max: 18000 }),
  }),
  fc.record({
    kind: fc.constant('squash' as const),
    direction: fc.tuple(gridAny, gridAny, fc.constantFrom(-1, 1)),
    point: fc.tuple(gridAny, gridAny, gridAny),
    factor: fc.integer({ min: 0, max: 1000 }),
  }),
  fc
    .array(fc.tuple(gridUnit, gridUnit, gridUnit, gridUnit, fc.integer({ min: -18000, max: 18000 })), { minLength: 1, maxLength: 12 })
    .chain((creases) =>
      fc.record({
        kind: fc.constant('collapse' as const),
        face: fc.tuple(gridUnit, gridUnit),
        segments: fc.constant(creases.flatMap(([x0, y0, x1, y1]) => [x0, y0, x1, y1])),
        angles: fc.constant(creases.map(([, , , , a]) => a)),
      }),
    ),
  fc.record({
    kind: fc.constant('hingeFold' as const),
    face: fc.tuple(gridUnit, gridUnit),
    axis: fc.tuple(gridUnit, gridUnit),
    angle: fc.integer({ min: -18000, max: 18000 }),
    layers: fc.constantFrom('lifted' as const, 'flap' as const, 'all' as const),
  }),
  fc.constant({ kind: 'turnOver' as const }),
  fc.record({
    kind: fc.constant('reverseFold' as const),
    face: fc.tuple(gridUnit, gridUnit),
    axis: fc.tuple(gridUnit, gridUnit),
    side: fc.constantFrom('inside' as const, 'outside' as const),
  }),
  fc.record({
    kind: fc.constant('compoundFold' as const),
    fold: fc.constantFrom('petal' as const, 'openSink' as const, 'squash' as const, 'rabbitEar' as const),
    face: fc.tuple(gridUnit, gridUnit),
    axis: fc.tuple(gridUnit, gridUnit),
  }),
  fc
    .tuple(fc.array(fc.tuple(gridUnit, gridUnit, gridUnit, gridUnit), { minLength: 1, maxLength: 12 }), fc.constantFrom('valley' as const, 'mountain' as const))
    .map(([segments, sense]) => ({ kind: 'precrease' as const, segments: segments.flat(), sense })),
);
const creasePattern: fc.Arbitrary<RecordedOperation> = fc
  .array(fc.tuple(gridUnit, gridUnit, gridUnit, gridUnit), { minLength: 1, maxLength: 12 })
  .map((segments) => ({ kind: 'creasePattern' as const, segments: segments.flat() }));
/** A log, opened from a crease-pattern file now and then (that step comes first). */
const log = fc
  .tuple(fc.option(creasePattern, { nil: undefined }), fc.array(operation, { maxLength: 30 }))
  .map(([first, rest]) => (first ? [first, ...rest] : rest));

/** Decodes, and says which problem it had (or 'ok'); any other throw fails the test. */
function outcome(text: string): ShareLinkProblem | 'ok' {
  try {
    decodeShareFragment(text);
    return 'ok';
  } catch (error) {
    if (error instanceof ShareLinkError) return error.problem;
    throw error;
  }
}

describe('share links', () => {
  it('refuse a crease pattern anywhere but first', () => {
    const pattern: RecordedOperation = { kind: 'creasePattern', segments: [0, 0, 1, 1] };
    const fold: RecordedOperation = { kind: 'fold', face: [0.25, 0.75], axis: [0.5, 0.5], angle: 18000 };
    expect(decodeShareFragment(encodeShareFragment([pattern, fold]))).toEqual([pattern, fold]);
    expect(outcome(encodeShareFragment([fold, pattern]))).toBe('invalid');
  });

  it('decode what they encode', () => {
    fc.assert(
      fc.property(log, (ops) => {
        const fragment = encodeShareFragment(ops);
        expect(fragment).toMatch(/^#v1\.[A-Za-z0-9_-]+$/);
        expect(decodeShareFragment(fragment)).toEqual(ops);
        expect(decodeShareFragment(`https://example.org/tsuru/?x=1${fragment}`)).toEqual(ops);
      }),
    );
  });

  it('give a log or a ShareLinkError for any text', () => {
    fc.assert(fc.property(fc.string({ maxLength: 300 }), (text) => void outcome(text)));
    fc.assert(fc.property(fc.string({ unit: fc.constantFrom(...'v1.#ABCxyz-_09+/='), maxLength: 200 }), (text) => void outcome(text)));
  });

  it('give a log or a ShareLinkError for any mutation of a valid link', () => {
    fc.assert(
      fc.property(
        log,
        fc.array(fc.tuple(fc.nat(), fc.constantFrom(...'AZaz09-_.#v')), { minLength: 1, maxLength: 4 }),
        fc.nat(),
        (ops, edits, cut) => {
          const fragment = encodeShareFragment(ops);
          const chars = [...fragment];
          for (const [at, c] of edits) chars[at % chars.length] = c;
          void outcome(chars.join(''));
          void outcome(fragment.slice(0, cut % (fragment.length + 1)));
        },
      ),
    );
  });

  it('name what is wrong with hostile links', () => {
    expect(outcome('#hello')).toBe('not-a-link');
    expect(outcome('')).toBe('not-a-link');
    expect(outcome(`#v1.${'A'.repeat(MAX_FRAGMENT_LENGTH)}`)).toBe('too-long');
    expect(outcome('#v2.AAAA')).toBe('unknown-version');
    expect(outcome('#v1.AAAA')).toBe('corrupt');
    // A deflate bomb: 4 MB of zeros in a few kilobytes.
    const bomb = deflateSync(new Uint8Array(4 << 20), { level: 9 });
    const b64 = btoa(String.fromCharCode(...bomb)).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
    expect(b64.length).toBeLessThan(MAX_FRAGMENT_LENGTH);
    expect(outcome(`#v1.${b64}`)).toBe('too-large');
    // A count that promises more than the bytes hold.
    const lying = deflateSync(Uint8Array.from([0xff, 0xff, 0x03]));
    expect(outcome(`#v1.${btoa(String.fromCharCode(...lying)).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '')}`)).toBe('too-large');
    // A crease outside the sheet is invalid.
    const outside = encodeLog([{ kind: 'crease', segments: [0, 0, 2, 2] }]);
    const text = btoa(String.fromCharCode(...deflateSync(outside))).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
    expect(outcome(`#v1.${text}`)).toBe('invalid');
  });

  it('stop checking a log at its first problem, and measure a list before reading its entries', () => {
    let reads = 0;
    const bad = () => ({
      get kind() {
        reads++;
        return 'nope';
      },
    });
    expect(() => validateLog([bad()])).toThrow(ShareLinkError);
    const readsOfOne = reads;
    reads = 0;
    expect(() => validateLog(Array.from({ length: 1_000 }, bad))).toThrow(ShareLinkError);
    expect(reads).toBe(readsOfOne); // the first entry's, not an issue made of every one
    reads = 0;
    expect(() => validateLog(Array.from({ length: 2_001 }, bad))).toThrow(/too many steps/);
    expect(reads).toBe(0);
  });

  it('keep opening the links of every format version (golden links)', async () => {
    const { default: golden } = await import('./fixtures/share-links.json');
    expect(golden.length).toBeGreaterThanOrEqual(1);
    for (const entry of golden) {
      expect(decodeShareFragment(entry.link)).toEqual(entry.operations);
    }
  });
});
