// Share links made from the gallery's real sequences, mutated: whatever the
// mutation, decoding gives a log or a ShareLinkError with a message, and a
// link with anything after its deflate stream (pasted twice, say) is refused.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { galleryModels, operationsOf, parseGallerySequence } from '../../../web/sequence/gallery';
import { decodeShareFragment, encodeShareFragment, ShareLinkError, type ShareLinkProblem } from '../../../web/sequence/share-link';

const links = galleryModels.map((name) =>
  encodeShareFragment(operationsOf(parseGallerySequence(JSON.parse(readFileSync(`public/gallery/${name}.json`, 'utf8'))))),
);
const payloadChar = fc.constantFrom(...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_');

/** Decodes, and says which problem it had (or 'ok'); any other throw, or an empty message, fails the test. */
function outcome(text: string): ShareLinkProblem | 'ok' {
  try {
    decodeShareFragment(text);
    return 'ok';
  } catch (error) {
    if (!(error instanceof ShareLinkError)) throw error;
    expect(error.message.length).toBeGreaterThan(0);
    return error.problem;
  }
}

/** An edit of a link's text: a character changed, put in, taken out; a slice repeated; the end cut off. */
const mutation = fc.oneof(
  fc.record({ kind: fc.constant('set' as const), at: fc.nat(), c: payloadChar }),
  fc.record({ kind: fc.constant('insert' as const), at: fc.nat(), c: payloadChar }),
  fc.record({ kind: fc.constant('delete' as const), at: fc.nat() }),
  fc.record({ kind: fc.constant('repeat' as const), at: fc.nat(), length: fc.nat({ max: 64 }) }),
  fc.record({ kind: fc.constant('cut' as const), at: fc.nat() }),
);

type Edit = typeof mutation extends fc.Arbitrary<infer E> ? E : never;

function mutate(link: string, edits: readonly Edit[]): string {
  let text = link;
  for (const edit of edits) {
    const at = edit.at % (text.length + 1);
    if (edit.kind === 'set') text = text.slice(0, at) + edit.c + text.slice(at + 1);
    else if (edit.kind === 'insert') text = text.slice(0, at) + edit.c + text.slice(at);
    else if (edit.kind === 'delete') text = text.slice(0, at) + text.slice(at + 1);
    else if (edit.kind === 'repeat') text = text.slice(0, at + edit.length) + text.slice(at, at + edit.length) + text.slice(at + edit.length);
    else text = text.slice(0, at);
  }
  return text;
}

describe('share links of the gallery', () => {
  it('decode, every one', () => {
    for (const link of links) expect(outcome(link)).toBe('ok');
  });

  it('are refused with a message when the payload is pasted twice, or anything follows it', () => {
    for (const link of links) expect(outcome(link + link.slice(link.indexOf('.') + 1))).toBe('corrupt');
    fc.assert(
      fc.property(fc.constantFrom(...links), fc.array(payloadChar, { minLength: 1, maxLength: 40 }), (link, tail) => {
        expect(outcome(link + tail.join(''))).toBe('corrupt');
      }),
      { seed: 12, numRuns: 200 },
    );
  });

  it('give a log or a ShareLinkError, mutated in any way', () => {
    const times: number[] = [];
    fc.assert(
      fc.property(fc.constantFrom(...links), fc.array(mutation, { minLength: 1, maxLength: 6 }), (link, edits) => {
        const start = performance.now();
        void outcome(mutate(link, edits));
        times.push(performance.now() - start);
      }),
      { seed: 12, numRuns: 300 },
    );
    times.sort((a, b) => a - b);
    console.info(`share-link mutations: median ${times[times.length >> 1]!.toFixed(2)} ms, slowest ${times.at(-1)!.toFixed(2)} ms`);
  });
});
