// Opening .fold files that are hostile or damaged: real exports of the
// gallery's models (replayed in the real WASM), mutated, and generated files
// made to take memory. Whatever the file, openFoldFile gives a fold or a
// FoldFileError with a message, and a file too big in its shape is refused
// from its text, before JSON.parse makes a value of every entry.

import fc from 'fast-check';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { FoldFileError, MAX_FILE_EDGES, MAX_FOLD_CONTAINERS, MAX_FOLD_LIST_ENTRIES, MAX_FOLD_NESTING, openFoldFile } from '../../../web/sequence/fold-import';
import { galleryModels } from '../../../web/sequence/gallery';
import { exportOf } from '../support/gallery-exports';

const exports = galleryModels.map(exportOf);

/** Opens, and gives the refusal's message (or 'opened'); any other throw, or an empty message, fails the test. */
function problem(text: string): string {
  try {
    openFoldFile(text);
    return 'opened';
  } catch (error) {
    if (!(error instanceof FoldFileError)) throw error;
    expect(error.message.length).toBeGreaterThan(0);
    return error.message;
  }
}

/**
 * The refusal of `text`, with the time and memory it took printed (measured,
 * not asserted): the heap and resident set grown, and the process's peak
 * resident set before and after (it rises only if refusing went past it).
 */
function measured(label: string, text: string): string {
  const before = process.memoryUsage();
  const peakBefore = process.resourceUsage().maxRSS;
  const start = performance.now();
  const message = problem(text);
  const after = process.memoryUsage();
  const peakAfter = process.resourceUsage().maxRSS;
  const mb = (bytes: number) => (bytes / 2 ** 20).toFixed(0);
  console.info(
    `${label} (${mb(text.length)} M characters): ${(performance.now() - start).toFixed(0)} ms, heap +${mb(after.heapUsed - before.heapUsed)} MB, ` +
      `rss +${mb(after.rss - before.rss)} MB, peak rss ${mb(peakBefore * 1024)} → ${mb(peakAfter * 1024)} MB: ${message}`,
  );
  return message;
}

const list = (n: number, item: string) => `[${Array(n).fill(item).join(',')}]`;

describe('hostile .fold files', () => {
  afterEach(() => vi.restoreAllMocks());

  it('are refused from their text, before JSON.parse, when a list is too long, the nesting too deep or the lists too many', () => {
    const parse = vi.spyOn(JSON, 'parse');
    const pattern = '"vertices_coords":[[0,0],[1,1]],"edges_vertices":[[0,1]]';
    // A million short entries. Before the text was measured, valibot made an
    // issue of each: 3.2 s and a peak resident set of 680 MB for the numbers,
    // 21 s and 1.7 GB for the empty lists, 4.8 s and 2 GB for the log.
    expect(measured('a million numbers as edge assignments', `{${pattern},"edges_assignment":${list(1_000_000, '0')}}`)).toMatch(/a list of more than 524,288 entries/);
    expect(measured('a million empty lists as edges', `{"vertices_coords":[[0,0],[1,1]],"edges_vertices":${list(1_000_000, '[]')}}`)).toMatch(/a list of more than/);
    expect(measured('a million steps in the log', `{"tsuru:ops":${list(1_000_000, '0')}}`)).toMatch(/a list of more than/);
    expect(problem(`{${pattern},"file_frames":${'['.repeat(MAX_FOLD_NESTING)}${']'.repeat(MAX_FOLD_NESTING)}}`)).toMatch(/nested deeper/);
    expect(measured('four million levels of nesting', `${'['.repeat(4_000_000)}${']'.repeat(4_000_000)}`)).toMatch(/nested deeper/);
    const lists = Math.ceil((MAX_FOLD_CONTAINERS + 1) / 50_000);
    const many = `{${Array.from({ length: lists }, (_, k) => `"x${k}":${list(50_000, '{}')}`).join(',')}}`;
    expect(measured('a million empty objects', many)).toMatch(/more lists/);
    expect(parse).not.toHaveBeenCalled();
    // Commas and brackets inside strings are not counted.
    expect(problem(`{${pattern},"file_title":${JSON.stringify(','.repeat(MAX_FOLD_LIST_ENTRIES + 1) + '['.repeat(100))}}`)).toBe('opened');
  });

  it("a crease pattern's lists are measured before their entries are checked, and a list of bad entries is refused at its first", () => {
    const pattern = (n: number) => `{"vertices_coords":[[0,0],[1,1]],"edges_vertices":[[0,1]],"edges_assignment":${list(n, '0')}}`;
    expect(measured('half a million numbers as edge assignments', pattern(MAX_FOLD_LIST_ENTRIES - 1))).toBe('This crease pattern has more creases than Tsuru opens.');
    // Within the cap, valibot stops at the first bad entry (no issue made per entry).
    expect(measured('32,000 numbers as edge assignments', pattern(MAX_FILE_EDGES))).toMatch(/damaged \(Invalid type: Expected string but received 0\)\.$/);
    const log = `{"tsuru:ops":[${Array(1_999).fill('{"kind":"turnOver"}').join(',')},${list(MAX_FOLD_LIST_ENTRIES - 1, '0')}]}`;
    expect(measured('a log with a list of half a million numbers', log)).toMatch(/cannot be used/);
  });
});

describe('real .fold exports, mutated', () => {
  const parsed = exports.map((text) => JSON.parse(text) as unknown);

  it('open as they are', () => {
    for (const text of exports) expect(openFoldFile(text).kind).toBe('sequence');
  });

  it('give a fold or a FoldFileError whatever is edited in their text', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...exports),
        fc.array(fc.tuple(fc.nat(), fc.nat({ max: 8 }), fc.constantFrom(...'[]{},:"\\0-9e.tfn ')), { minLength: 1, maxLength: 6 }),
        (text, edits) => {
          let edited = text;
          for (const [at, cut, c] of edits) {
            const k = at % (edited.length + 1);
            edited = edited.slice(0, k) + c + edited.slice(k + cut);
          }
          void problem(edited);
        },
      ),
      { seed: 12, numRuns: 300 },
    );
  });

  it('give a fold or a FoldFileError whatever value is put anywhere in them', () => {
    /** Every list and object in a value, with a way to put something in place of one of its entries. */
    const places = (value: unknown): { parent: Record<string, unknown>; key: string }[] => {
      const found: { parent: Record<string, unknown>; key: string }[] = [];
      const walk = (v: unknown) => {
        if (typeof v !== 'object' || v === null) return;
        for (const key of Object.keys(v)) {
          found.push({ parent: v as Record<string, unknown>, key });
          walk((v as Record<string, unknown>)[key]);
        }
      };
      walk(value);
      return found;
    };
    const hostile = fc.oneof(
      fc.jsonValue({ maxDepth: 3 }),
      fc.constantFrom(null, [], {}, '', -1, 1e308, [[0, 0]], [0, 1], 'C', { kind: 'crease' }),
    );
    const times: number[] = [];
    fc.assert(
      fc.property(fc.nat({ max: parsed.length - 1 }), fc.array(fc.tuple(fc.nat(), hostile, fc.boolean()), { minLength: 1, maxLength: 4 }), (model, edits) => {
        const value = structuredClone(parsed[model]);
        for (const [at, replacement, remove] of edits) {
          const all = places(value);
          if (all.length === 0) break;
          const { parent, key } = all[at % all.length]!;
          if (remove) delete parent[key];
          else parent[key] = replacement;
        }
        const start = performance.now();
        void problem(JSON.stringify(value));
        times.push(performance.now() - start);
      }),
      { seed: 12, numRuns: 200 },
    );
    times.sort((a, b) => a - b);
    console.info(`.fold value mutations: median ${times[times.length >> 1]!.toFixed(1)} ms, slowest ${times.at(-1)!.toFixed(1)} ms`);
  });
});
