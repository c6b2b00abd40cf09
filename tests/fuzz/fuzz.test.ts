// `npm run fuzz` (not `npm test`): the web side's part of the long fuzzing
// run (issue 12), through the real WASM in Node.
//
// - files: mutated .fold files (real exports of the gallery's models, their
//   text and their values changed at random) opened as the page opens them,
//   and what opens made by the engine (a log replayed, a crease pattern
//   imported);
// - replays: random fold sequences made on a live paper, shared by link
//   (encoded, decoded) and replayed: the replay must give the live paper bit
//   for bit.
//
// Each writes {tried, ok, refused, panics, hangs, over_tolerance, slowest_ms,
// peak_mb} to $TSURU_FUZZ_OUT/<part>.json (panics: a throw that is not the
// decoder's or engine's own refusal, or a refusal without a message; hangs:
// a case over 1 s). Counts come from TSURU_FUZZ_FILES / TSURU_FUZZ_REPLAYS.

import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FoldFileError, openFoldFile } from '../../web/sequence/fold-import';
import { galleryModels } from '../../web/sequence/gallery';
import type { RecordedOperation } from '../../web/sequence/recorded-operation';
import { decodeShareFragment, encodeLog, encodeShareFragment, readLog, ShareLinkError } from '../../web/sequence/share-link';
import { Paper, PaperError, type Vec3 } from '../../web/solver/paper';
import { exportOf } from '../unit/support/gallery-exports';
import { loadSolver } from '../unit/support/real-wasm';

loadSolver();

interface Counts {
  tried: number;
  ok: number;
  refused: number;
  panics: number;
  hangs: number;
  over_tolerance: number;
  slowest_ms: number;
  peak_mb: number;
  /** Replays: the operations recorded, over all sequences. */
  operations?: number;
}

const counts = (): Counts => ({ tried: 0, ok: 0, refused: 0, panics: 0, hangs: 0, over_tolerance: 0, slowest_ms: 0, peak_mb: 0 });

function write(part: string, result: Counts): void {
  result.peak_mb = Math.round(process.resourceUsage().maxRSS / 102.4) / 10;
  result.slowest_ms = Math.round(result.slowest_ms * 10) / 10;
  const dir = process.env.TSURU_FUZZ_OUT ?? 'fuzz-results.parts';
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, `${part}.json`), JSON.stringify(result));
  console.info(`${part}: ${JSON.stringify(result)}`);
}

/** Times one case into `c`; its outcome is 'ok', 'refused' or 'panic'. */
function timed(c: Counts, run: () => 'ok' | 'refused' | 'panic'): void {
  c.tried++;
  const start = performance.now();
  const outcome = run();
  const ms = performance.now() - start;
  c.slowest_ms = Math.max(c.slowest_ms, ms);
  if (ms > 1000) c.hangs++;
  if (outcome === 'ok') c.ok++;
  else if (outcome === 'refused') c.refused++;
  else c.panics++;
}

const refusal = (error: unknown) =>
  (error instanceof FoldFileError || error instanceof PaperError || error instanceof ShareLinkError) && error.message.length > 0 ? 'refused' : 'panic';

/** What the page does with an opened file: the engine makes it. */
function make(text: string): 'ok' | 'refused' | 'panic' {
  try {
    const opened = openFoldFile(text);
    const paper = opened.kind === 'sequence' ? Paper.replay(encodeLog(opened.operations)) : Paper.fromCreasePattern(opened.segments);
    const positions = paper.positions();
    paper.free();
    return positions.every(Number.isFinite) ? 'ok' : 'panic';
  } catch (error) {
    if (error instanceof WebAssembly.RuntimeError) throw error; // the instance is dead: stop the run there
    return refusal(error);
  }
}

/** A random change of a JSON value: one node replaced by something hostile. */
function mutateValue(value: unknown, rand: () => number): unknown {
  const hostile = [null, 0, -1, 1e308, -1e308, 0.5, 2 ** 32, '', 'x', [], {}, [[]], [0, 0], [1e300, NaN], true, Array(3).fill(-0)];
  const pick = () => hostile[Math.floor(rand() * hostile.length)];
  const walk = (node: unknown, depth: number): unknown => {
    if (Array.isArray(node) && node.length > 0) {
      const copy = [...node];
      const k = Math.floor(rand() * copy.length);
      copy[k] = rand() < 0.3 || depth > 6 ? pick() : walk(copy[k], depth + 1);
      if (rand() < 0.1) copy.splice(Math.floor(rand() * copy.length), 1);
      return copy;
    }
    if (node && typeof node === 'object') {
      const keys = Object.keys(node);
      if (keys.length === 0) return pick();
      const copy: Record<string, unknown> = { ...(node as Record<string, unknown>) };
      const key = keys[Math.floor(rand() * keys.length)]!;
      copy[key] = rand() < 0.3 || depth > 6 ? pick() : walk(copy[key], depth + 1);
      return copy;
    }
    return pick();
  };
  return walk(value, 0);
}

/** A random change of a text: characters replaced, inserted, deleted, a slice repeated or cut off. */
function mutateText(text: string, rand: () => number): string {
  const at = Math.floor(rand() * text.length);
  const chars = '{}[],:"0123456789.-eE ntrufals\\';
  const char = () => chars[Math.floor(rand() * chars.length)]!;
  switch (Math.floor(rand() * 5)) {
    case 0:
      return text.slice(0, at) + char() + text.slice(at + 1);
    case 1:
      return text.slice(0, at) + char() + text.slice(at);
    case 2:
      return text.slice(0, at) + text.slice(at + 1 + Math.floor(rand() * 20));
    case 3: {
      const end = Math.min(text.length, at + Math.floor(rand() * 2000));
      return text.slice(0, end) + text.slice(at, end) + text.slice(end);
    }
    default:
      return text.slice(0, at);
  }
}

describe('fuzz', () => {
  it('files: mutated .fold files open or are refused with a message', () => {
    const n = Number(process.env.TSURU_FUZZ_FILES ?? 200);
    const exports = galleryModels.map(exportOf);
    const values = exports.map((text) => JSON.parse(text) as unknown);
    const c = counts();
    fc.assert(
      fc.property(fc.nat(exports.length - 1), fc.boolean(), fc.integer({ min: 1, max: 4 }), fc.infiniteStream(fc.double({ min: 0, max: 1, maxExcluded: true, noNaN: true })), (k, asText, times, stream) => {
        const it = stream[Symbol.iterator]();
        const rand = () => it.next().value as number;
        let text = asText ? exports[k]! : JSON.stringify(mutateValue(values[k], rand));
        if (asText) for (let t = 0; t < times; t++) text = mutateText(text, rand);
        timed(c, () => make(text));
      }),
      { numRuns: n, seed: 12 },
    );
    write('files', c);
    expect(c.panics).toBe(0);
  }, 3_600_000);

  it('replays: random sequences shared by link replay bit for bit', () => {
    const n = Number(process.env.TSURU_FUZZ_REPLAYS ?? 20);
    const c: Counts = { ...counts(), operations: 0 };
    // Coordinates on a grid of a thousandth (fast-check's doubles lean to the tiny).
    const at = fc.integer({ min: -200, max: 1200 }).map((k) => k / 1000);
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.nat(5), at, at, at, at, fc.nat()), { minLength: 6, maxLength: 16 }), (steps) => {
        timed(c, () => {
          const live = new Paper();
          const log: RecordedOperation[] = [];
          try {
            for (const [kind, x0, y0, x1, y1, pick] of steps) {
              let recorded: Uint8Array | null = null;
              try {
                recorded = gesture(live, kind, [x0, y0, x1, y1], pick);
              } catch (error) {
                if (process.env.TSURU_FUZZ_TRACE) console.info(kind, String(error));
                if (refusal(error) === 'panic') return 'panic';
              }
              if (process.env.TSURU_FUZZ_TRACE) console.info(kind, x0, y0, x1, y1, pick, recorded ? 'recorded' : 'nothing');
              if (recorded) log.push(...readLog(recorded));
              c.operations! += recorded ? 1 : 0;
              live.settleFinish();
            }
            // What a commit accepts (SETTLE.accepted): a recorded state is exact to its grid only.
            if (live.maxSpringError() > 1e-3) c.over_tolerance++;
            const shared = decodeShareFragment(encodeShareFragment(log));
            const replay = Paper.replay(encodeLog(shared));
            const same = bytesEqual(replay.snapshot(), live.snapshot());
            replay.free();
            return same ? 'ok' : 'panic';
          } catch (error) {
            if (error instanceof WebAssembly.RuntimeError) throw error;
            return refusal(error);
          } finally {
            live.free();
          }
        });
      }),
      { numRuns: n, seed: 13 },
    );
    write('replays', c);
    expect(c.panics).toBe(0);
  }, 3_600_000);
});

/** One gesture of kind `kind` on the live paper, committed; its record. */
function gesture(paper: Paper, kind: number, [x0, y0, x1, y1]: number[], pick: number): Uint8Array | null {
  const faces = paper.faceCount();
  const face = pick % faces;
  const press = centroid(paper, face);
  switch (kind) {
    case 0:
    case 1: {
      // The line through the two points, drawn from beyond the sheet to beyond it.
      const [dx, dy] = [3 * (x1! - x0!), 3 * (y1! - y0!)];
      return paper.commitOrthographic([x0! - dx, y0! - dy, 5], [x0! + dx, y0! + dy, 5], [0, 0, -1]).recorded;
    }
    case 2: {
      const { hinges } = paper.hinges(face, press);
      const hinge = hinges[pick % Math.max(1, hinges.length)];
      if (!hinge) return null;
      const layers = (['lifted', 'all', 'flap'] as const)[pick % 3]!;
      paper.beginHingeRotation(face, hinge.edge, layers, pick % 2 === 0);
      paper.setRotation(pick % 2 === 0 ? Math.PI : -Math.PI);
      return paper.endRotation();
    }
    case 3: {
      const plans = paper.planCollapses(face, press);
      const plan = plans[pick % Math.max(1, plans.length)];
      return plan ? paper.commitOperation(plan.operation).recorded : null;
    }
    case 4:
      return paper.commitTurnOver().recorded;
    default: {
      const edgeFaces = paper.edgeFaces();
      const edges = paper.edges();
      const creases: number[] = [];
      for (let e = 0; e < edges.length / 3; e++) if (edges[3 * e + 2] !== 0 && (edgeFaces[2 * e] === face || edgeFaces[2 * e + 1] === face)) creases.push(e);
      const edge = creases[pick % Math.max(1, creases.length)];
      return edge === undefined ? null : paper.commitRotate(face, edge, ((pick % 4) - 1.5) * (Math.PI / 1.5)).recorded;
    }
  }
}

function centroid(paper: Paper, face: number): Vec3 {
  const loops = paper.faceVertices();
  const positions = paper.positions();
  let at = 0;
  for (let f = 0; f < face; f++) at += loops[at]! + 1;
  const n = loops[at]!;
  const sum = [0, 0, 0];
  for (let k = 1; k <= n; k++) for (let i = 0; i < 3; i++) sum[i]! += positions[3 * loops[at + k]! + i]! / n;
  return sum as unknown as Vec3;
}

function bytesEqual(a: Uint8Array, b: Uint8Array): boolean {
  return a.length === b.length && a.every((x, k) => x === b[k]);
}
