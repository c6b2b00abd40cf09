// Opening FOLD files (the FOLD specification: https://github.com/edemaine/fold/blob/main/doc/spec.md).
//
// - A file Tsuru wrote carries its operation log under `tsuru:ops` (files
//   from before: `tsuru:operations`): it opens as that sequence, replayed.
// - A crease-pattern file from another tool (ORIPA, Rabbit Ear, Origami
//   Simulator) opens as a square sheet creased along its lines, unfolded,
//   ready to fold by hand: its mountain, valley, flat and unassigned edges
//   become creases; boundary edges are the sheet's outline.
//
// Files are untrusted. Before the JSON is parsed, its text is measured: a
// file nested too deep, with a list (or object) of too many entries, or too
// many lists and objects in all, is refused before anything is made of its
// entries. Then only the parts used are checked, by valibot schemas that
// stop at the first problem (no list of a million issues): the titles, then
// a Tsuru file's log, or another tool's crease pattern, each of its lists
// measured against the solver's cap before its entries are read. Every
// refusal is a `FoldFileError` with a message.

import * as v from 'valibot';
import type { RecordedOperation } from './recorded-operation';
import { listOf, MAX_SEGMENTS as MAX_LINK_SEGMENTS, ShareLinkError, validateLog } from './share-link';

/** Largest file accepted (characters of JSON). */
export const MAX_FOLD_FILE_LENGTH = 8 << 20;
/** Most crease edges a crease pattern may have (the solver's import cap). */
export const MAX_PATTERN_EDGES = 4_000;
/**
 * Most entries one list (or object) of a file may have. Tsuru's own longest
 * lists are a crease pattern's segments in its log (at most 4 × 20,000
 * numbers) and a frame's face orders (a triple per pair of faces that
 * overlap: the crane's 104 faces have 864; a model of a thousand faces all
 * stacked would have half a million). A list of a million short entries is
 * refused before it is parsed.
 */
export const MAX_FOLD_LIST_ENTRIES = 1 << 19;
/** Deepest nesting of lists and objects (Tsuru writes 5: a frame's face's vertices). */
export const MAX_FOLD_NESTING = 16;
/** Most lists and objects in all (the crane's export has 16,000 in 220 kB: an 8 MB file of its kind, 600,000). */
export const MAX_FOLD_CONTAINERS = 1 << 20;
/** Where Tsuru writes the operation log. */
export const OPS_KEY = 'tsuru:ops';
/** Where Tsuru wrote it before; still read. */
export const OPERATIONS_KEY = 'tsuru:operations';

export class FoldFileError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'FoldFileError';
  }
}

export type OpenedFold =
  | { kind: 'sequence'; title: string | null; operations: RecordedOperation[] }
  | {
      kind: 'creasePattern';
      title: string | null;
      /** x0, y0, x1, y1 per crease, on the unit square. */
      segments: Float64Array;
    };

/** Most edges (creases and the sheet's outline in pieces) a crease pattern from another tool may list. */
export const MAX_FILE_EDGES = 8 * MAX_PATTERN_EDGES;
const TOO_MANY_CREASES = 'This crease pattern has more creases than Tsuru opens.';

const coordinate = v.pipe(v.number(), v.finite());
/** What every file is read for: its titles. */
const titlesSchema = v.looseObject({
  file_title: v.optional(v.string()),
  frame_title: v.optional(v.string()),
});
/** What a crease pattern from another tool is read for; each list measured before its entries are checked. */
const creasePatternSchema = v.looseObject({
  vertices_coords: v.optional(listOf(v.pipe(v.array(coordinate), v.minLength(2), v.maxLength(3)), 2 * MAX_FILE_EDGES, TOO_MANY_CREASES)),
  edges_vertices: v.optional(
    listOf(v.tuple([v.pipe(v.number(), v.integer(), v.minValue(0)), v.pipe(v.number(), v.integer(), v.minValue(0))]), MAX_FILE_EDGES, TOO_MANY_CREASES),
  ),
  edges_assignment: v.optional(listOf(v.string(), MAX_FILE_EDGES, TOO_MANY_CREASES)),
  frame_classes: v.optional(listOf(v.string(), 64, 'too many frame classes')),
});

/** The fields of `schema` in the file, or its first problem as a FoldFileError. */
function read<S extends v.GenericSchema>(schema: S, json: unknown): v.InferOutput<S> {
  const parsed = v.safeParse(schema, json, { abortEarly: true });
  if (parsed.success) return parsed.output;
  const message = parsed.issues[0]?.message ?? 'bad field';
  throw new FoldFileError(message === TOO_MANY_CREASES ? message : `This FOLD file is damaged (${message}).`);
}

const [QUOTE, BACKSLASH, COMMA] = ['"', '\\', ','].map((c) => c.charCodeAt(0));
const OPENERS = new Set(['[', '{'].map((c) => c.charCodeAt(0)));
const CLOSERS = new Set([']', '}'].map((c) => c.charCodeAt(0)));

/**
 * Refuses, from the text alone, JSON too deep, with a list or object of too
 * many entries, or with too many of them: JSON.parse would make a value of
 * every entry first. One pass, with a count per open level (at most
 * `MAX_FOLD_NESTING`). Text that is not JSON gets through: JSON.parse
 * refuses it next.
 */
function checkJsonShape(text: string): void {
  const commas: number[] = []; // per open list or object, the commas met so far
  let containers = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c === QUOTE) {
      for (i++; i < text.length && text.charCodeAt(i) !== QUOTE; i++) if (text.charCodeAt(i) === BACKSLASH) i++;
    } else if (OPENERS.has(c)) {
      if (++containers > MAX_FOLD_CONTAINERS) throw new FoldFileError('This file has more lists than a fold Tsuru opens.');
      if (commas.push(0) > MAX_FOLD_NESTING) throw new FoldFileError('This file is nested deeper than a FOLD file is.');
    } else if (CLOSERS.has(c)) {
      commas.pop();
    } else if (c === COMMA && commas.length > 0 && ++commas[commas.length - 1]! >= MAX_FOLD_LIST_ENTRIES) {
      throw new FoldFileError(`This file has a list of more than ${MAX_FOLD_LIST_ENTRIES.toLocaleString('en')} entries, more than a fold Tsuru opens.`);
    }
  }
}

/** Opens the text of a .fold file. Throws only FoldFileError. */
export function openFoldFile(text: string): OpenedFold {
  if (text.length > MAX_FOLD_FILE_LENGTH) throw new FoldFileError('This file is too large to be a fold Tsuru can open.');
  checkJsonShape(text);
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    throw new FoldFileError('This file is not a FOLD file (it is not JSON).');
  }
  if (typeof json !== 'object' || json === null || Array.isArray(json)) {
    throw new FoldFileError('This file is not a FOLD file.');
  }
  const record = json as Record<string, unknown>;
  const fold = read(titlesSchema, json);
  // A frame's title names the model only in a file of one frame; in one of
  // many (Tsuru's: "Crease pattern", then the folded form and the steps) it
  // names the frame.
  const title = fold.file_title ?? (Array.isArray(record['file_frames']) ? null : fold.frame_title) ?? null;

  const logKey = OPS_KEY in record ? OPS_KEY : OPERATIONS_KEY in record ? OPERATIONS_KEY : null;
  if (logKey) {
    try {
      return { kind: 'sequence', title, operations: validateLog(record[logKey]) };
    } catch (error) {
      if (error instanceof ShareLinkError) throw new FoldFileError(`This Tsuru file's fold sequence cannot be used (${error.message})`);
      throw error;
    }
  }
  return { kind: 'creasePattern', title, segments: creasePatternSegments(read(creasePatternSchema, json)) };
}

function creasePatternSegments(fold: v.InferOutput<typeof creasePatternSchema>): Float64Array {
  const coords = fold.vertices_coords;
  const edges = fold.edges_vertices;
  if (!coords || !edges || coords.length === 0) {
    throw new FoldFileError('This FOLD file has no crease pattern (no vertices and edges).');
  }
  if ((fold.frame_classes ?? []).includes('foldedForm')) {
    throw new FoldFileError('This FOLD file holds a folded form, not a crease pattern.');
  }
  if (coords.some((c) => c.length === 3 && Math.abs(c[2]!) > 1e-9)) {
    throw new FoldFileError('This FOLD file holds a folded form in 3D, not a flat crease pattern.');
  }
  const assignments = fold.edges_assignment ?? [];
  if (assignments.includes('C')) throw new FoldFileError('This crease pattern has cuts, and Tsuru folds uncut paper.');

  // The sheet: the bounding box of every vertex, which must be a square.
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of coords) {
    [x0, y0, x1, y1] = [Math.min(x0, x!), Math.min(y0, y!), Math.max(x1, x!), Math.max(y1, y!)];
  }
  const [width, height] = [x1 - x0, y1 - y0];
  if (!(width > 0) || Math.abs(width - height) > 1e-3 * Math.max(width, height)) {
    throw new FoldFileError(`Tsuru folds square paper, and this crease pattern is ${+width.toPrecision(4)} × ${+height.toPrecision(4)}.`);
  }
  const size = Math.max(width, height);
  const segments: number[] = [];
  edges.forEach(([a, b], e) => {
    const kind = (assignments[e] ?? 'U').toUpperCase();
    if (kind === 'B' || kind === 'J') return;
    const [p, q] = [coords[a], coords[b]];
    if (!p || !q) throw new FoldFileError('This FOLD file is damaged (an edge names a vertex it does not have).');
    segments.push((p[0]! - x0) / size, (p[1]! - y0) / size, (q[0]! - x0) / size, (q[1]! - y0) / size);
  });
  if (segments.length / 4 > Math.min(MAX_PATTERN_EDGES, MAX_LINK_SEGMENTS)) {
    throw new FoldFileError(TOO_MANY_CREASES);
  }
  return Float64Array.from(segments);
}
