// Share links: a whole fold sequence in a URL fragment.
//
//   #v1.<base64url(deflate-raw(binary log))>
//
// The binary log (format 1) is also how operations cross into the solver
// (solver-rs/core/src/operation.rs reads and writes the same bytes). It is a
// varint count of operations, then each
// operation as a tag byte and its fields as zigzag varints of grid integers
// (crease-pattern coordinates × 2²⁰, angles in hundredths of a degree,
// squash factors in thousandths): see `writeOperation`. Tags 0–2 (crease,
// fold, squash) are the first links'; tags 3 (collapse), 4 (crease
// pattern), 5 (hinge fold), 6 (turn over), 7 (precrease), 8 (reverse
// fold) and 9 (compound fold: petal, squash, rabbit ear) came later, so a link without
// them reads exactly as it always did.
//
// Decoding trusts nothing: a strict pattern and a length cap on the text, a
// cap on the inflated size, one deflate stream with nothing after it, bounds
// on every count, then every field checked by a valibot schema (each list
// measured before its entries). Whatever the input, the result is a log or a
// `ShareLinkError` with a message for the user — never a throw of another
// kind, and never a hang (every loop is bounded by the input's length).

import { deflateSync, inflateSync } from 'fflate';
import * as v from 'valibot';
import { ANGLE_STEPS_PER_DEGREE, compoundFoldKinds, FACTOR_STEPS, foldLayersCodes, GRID, type RecordedOperation } from './recorded-operation';

/** The format written now. Every earlier format must keep decoding. */
export const SHARE_FORMAT_VERSION = 1;
/** Longest fragment accepted (characters), far above a chat app's limit. */
export const MAX_FRAGMENT_LENGTH = 32_768;
/** Largest inflated log accepted (bytes). */
export const MAX_INFLATED_BYTES = 1 << 20;
/** Most operations a link may hold. */
export const MAX_OPERATIONS = 2_000;
/**
 * Most crease segments a link may hold. Each segment splits one face, so a
 * replay never makes more than 1 + this many faces.
 */
export const MAX_SEGMENTS = 20_000;

export type ShareLinkProblem =
  | 'not-a-link'
  | 'too-long'
  | 'unknown-version'
  | 'corrupt'
  | 'too-large'
  | 'invalid';

const messages: Record<ShareLinkProblem, string> = {
  'not-a-link': 'This link does not hold a Tsuru fold sequence.',
  'too-long': 'This link is too long to be a Tsuru fold sequence.',
  'unknown-version': 'This link was made by a newer version of Tsuru; reload the page to update it.',
  corrupt: 'This link is damaged (it may have been cut short when it was copied).',
  'too-large': 'This link holds more folds than Tsuru opens.',
  invalid: 'This link holds a fold sequence Tsuru cannot use.',
};

export class ShareLinkError extends Error {
  constructor(
    readonly problem: ShareLinkProblem,
    detail?: string,
  ) {
    super(detail ? `${messages[problem]} (${detail})` : messages[problem]);
    this.name = 'ShareLinkError';
  }
}

// ---------------------------------------------------------------- validation

const unit = v.pipe(v.number(), v.finite(), v.minValue(0), v.maxValue(1));
const finite = v.pipe(v.number(), v.finite(), v.minValue(-1e3), v.maxValue(1e3));
const point2 = v.tuple([unit, unit]);
const point3 = v.tuple([finite, finite, finite]);

/**
 * A list of at most `max` entries: measured before any entry is read or
 * copied (a stored log of ten million entries is refused by its length).
 */
export function listOf<const T extends v.GenericSchema>(item: T, max: number, tooMany: string) {
  return v.pipe(v.custom<unknown[]>(Array.isArray, 'not a list'), v.maxLength(max, tooMany), v.array(item));
}

/** x0, y0, x1, y1 per segment, on the sheet; at least one. */
const segments = v.pipe(
  listOf(unit, 4 * MAX_SEGMENTS, 'too many creases'),
  v.check((s) => s.length > 0 && s.length % 4 === 0, 'segments come in fours'),
);

const angle = v.pipe(v.number(), v.integer(), v.minValue(-180 * ANGLE_STEPS_PER_DEGREE), v.maxValue(180 * ANGLE_STEPS_PER_DEGREE));

const operationSchema = v.variant('kind', [
  v.object({
    kind: v.literal('creasePattern'),
    segments,
  }),
  v.object({
    kind: v.literal('crease'),
    segments,
  }),
  v.object({
    kind: v.literal('fold'),
    face: point2,
    axis: point2,
    angle,
  }),
  v.object({
    kind: v.literal('squash'),
    direction: v.pipe(point3, v.check(([x, y, z]) => Math.hypot(x, y, z) > 1e-3, 'a direction')),
    point: point3,
    factor: v.pipe(v.number(), v.integer(), v.minValue(0), v.maxValue(FACTOR_STEPS)),
  }),
  v.pipe(
    v.object({
      kind: v.literal('collapse'),
      face: point2,
      segments,
      angles: listOf(angle, MAX_SEGMENTS, 'too many creases'),
    }),
    v.check((op) => op.angles.length * 4 === op.segments.length, 'one angle per segment'),
  ),
  v.object({
    kind: v.literal('hingeFold'),
    face: point2,
    axis: point2,
    angle,
    layers: v.picklist(foldLayersCodes),
  }),
  v.object({ kind: v.literal('turnOver') }),
  v.object({ kind: v.literal('precrease'), segments, sense: v.picklist(['valley', 'mountain']) }),
  v.object({ kind: v.literal('reverseFold'), face: point2, axis: point2, side: v.picklist(['inside', 'outside']) }),
  v.object({ kind: v.literal('compoundFold'), fold: v.picklist(compoundFoldKinds), face: point2, axis: point2 }),
]);

const logSchema = v.pipe(
  listOf(operationSchema, MAX_OPERATIONS, 'too many steps'),
  v.check(
    (ops) => ops.reduce((n, op) => n + ('segments' in op ? op.segments.length / 4 : 0), 0) <= MAX_SEGMENTS,
    'too many creases',
  ),
  v.check((ops) => ops.every((op, k) => op.kind !== 'creasePattern' || k === 0), 'a crease pattern comes first'),
);

/** Checks a decoded (or any other untrusted) log. */
export function validateLog(value: unknown): RecordedOperation[] {
  // The first problem is enough (a log of a million bad entries would make a million issues).
  const result = v.safeParse(logSchema, value, { abortEarly: true });
  if (!result.success) throw new ShareLinkError('invalid', result.issues[0]?.message);
  return result.output as RecordedOperation[];
}

// ---------------------------------------------------------------- bytes

/** The tag byte that starts each operation. */
// Tags are never renumbered: a link keeps its meaning. New kinds get new tags
// (format version 1 readers before a tag existed refuse it as invalid).
const Tag = { Crease: 0, Fold: 1, Squash: 2, Collapse: 3, CreasePattern: 4, HingeFold: 5, TurnOver: 6, Precrease: 7, ReverseFold: 8, CompoundFold: 9 } as const;

class Writer {
  private bytes: number[] = [];
  varint(n: number): void {
    // Unsigned LEB128; n is a non-negative integer below 2^53.
    while (n >= 0x80) {
      this.bytes.push((n % 0x80) | 0x80);
      n = Math.floor(n / 0x80);
    }
    this.bytes.push(n);
  }
  signed(n: number): void {
    this.varint(n >= 0 ? 2 * n : -2 * n - 1);
  }
  grid(x: number): void {
    this.signed(Math.round(x * GRID));
  }
  done(): Uint8Array {
    return Uint8Array.from(this.bytes);
  }
}

class Reader {
  private at = 0;
  constructor(private readonly bytes: Uint8Array) {}
  varint(): number {
    let n = 0;
    let scale = 1;
    for (let shift = 0; shift < 8; shift++) {
      if (this.at >= this.bytes.length) throw new ShareLinkError('corrupt', 'truncated');
      const byte = this.bytes[this.at++]!;
      n += (byte & 0x7f) * scale;
      if (byte < 0x80) return n;
      scale *= 0x80;
    }
    throw new ShareLinkError('corrupt', 'number too long');
  }
  signed(): number {
    const n = this.varint();
    return n % 2 === 0 ? n / 2 : -(n + 1) / 2;
  }
  grid(): number {
    return this.signed() / GRID;
  }
  /** A count that the remaining bytes could hold, `each` bytes at least per item. */
  count(max: number, each: number): number {
    const n = this.varint();
    if (n > max) throw new ShareLinkError('too-large');
    if (n * each > this.bytes.length - this.at) throw new ShareLinkError('corrupt', 'truncated');
    return n;
  }
  get finished(): boolean {
    return this.at === this.bytes.length;
  }
}

function writeOperation(w: Writer, op: RecordedOperation): void {
  switch (op.kind) {
    case 'creasePattern':
      w.varint(Tag.CreasePattern);
      w.varint(op.segments.length / 4);
      for (const x of op.segments) w.grid(x);
      return;
    case 'crease':
      w.varint(Tag.Crease);
      w.varint(op.segments.length / 4);
      for (const x of op.segments) w.grid(x);
      return;
    case 'fold':
      w.varint(Tag.Fold);
      for (const x of [...op.face, ...op.axis]) w.grid(x);
      w.signed(op.angle);
      return;
    case 'squash':
      w.varint(Tag.Squash);
      for (const x of [...op.direction, ...op.point]) w.grid(x);
      w.varint(op.factor);
      return;
    case 'collapse':
      // Added in format 1 as a new tag: links without it decode as before.
      w.varint(Tag.Collapse);
      for (const x of op.face) w.grid(x);
      w.varint(op.angles.length);
      for (let k = 0; k < op.angles.length; k++) {
        for (const x of op.segments.slice(4 * k, 4 * k + 4)) w.grid(x);
        w.signed(op.angles[k]!);
      }
      return;
    case 'hingeFold':
      w.varint(Tag.HingeFold);
      for (const x of [...op.face, ...op.axis]) w.grid(x);
      w.signed(op.angle);
      w.varint(foldLayersCodes.indexOf(op.layers));
      return;
    case 'turnOver':
      w.varint(Tag.TurnOver);
      return;
    case 'precrease':
      w.varint(Tag.Precrease);
      w.varint(op.segments.length / 4);
      for (const x of op.segments) w.grid(x);
      w.varint(op.sense === 'valley' ? 1 : 0);
      return;
    case 'reverseFold':
      w.varint(Tag.ReverseFold);
      for (const x of [...op.face, ...op.axis]) w.grid(x);
      w.varint(op.side === 'outside' ? 1 : 0);
      return;
    case 'compoundFold':
      w.varint(Tag.CompoundFold);
      w.varint(compoundFoldKinds.indexOf(op.fold));
      for (const x of [...op.face, ...op.axis]) w.grid(x);
      return;
  }
}

function readOperation(r: Reader): unknown {
  const tag = r.varint();
  switch (tag) {
    case Tag.Crease: {
      const n = r.count(MAX_SEGMENTS, 4);
      return { kind: 'crease', segments: Array.from({ length: 4 * n }, () => r.grid()) };
    }
    case Tag.CreasePattern: {
      const n = r.count(MAX_SEGMENTS, 4);
      return { kind: 'creasePattern', segments: Array.from({ length: 4 * n }, () => r.grid()) };
    }
    case Tag.Fold:
      return { kind: 'fold', face: [r.grid(), r.grid()], axis: [r.grid(), r.grid()], angle: r.signed() };
    case Tag.Squash:
      return {
        kind: 'squash',
        direction: [r.grid(), r.grid(), r.grid()],
        point: [r.grid(), r.grid(), r.grid()],
        factor: r.varint(),
      };
    case Tag.Collapse: {
      const face = [r.grid(), r.grid()];
      const n = r.count(MAX_SEGMENTS, 5);
      const segments: number[] = [];
      const angles: number[] = [];
      for (let k = 0; k < n; k++) {
        segments.push(r.grid(), r.grid(), r.grid(), r.grid());
        angles.push(r.signed());
      }
      return { kind: 'collapse', face, segments, angles };
    }
    case Tag.HingeFold:
      return {
        kind: 'hingeFold',
        face: [r.grid(), r.grid()],
        axis: [r.grid(), r.grid()],
        angle: r.signed(),
        layers: foldLayersCodes[r.varint()],
      };
    case Tag.TurnOver:
      return { kind: 'turnOver' };
    case Tag.ReverseFold: {
      const [face, axis, side] = [[r.grid(), r.grid()], [r.grid(), r.grid()], r.varint()];
      return { kind: 'reverseFold', face, axis, side: side === 1 ? 'outside' : side === 0 ? 'inside' : undefined };
    }
    case Tag.CompoundFold: {
      const fold = compoundFoldKinds[r.varint()];
      return { kind: 'compoundFold', fold, face: [r.grid(), r.grid()], axis: [r.grid(), r.grid()] };
    }
    case Tag.Precrease: {
      const n = r.count(MAX_SEGMENTS, 4);
      const segments = Array.from({ length: 4 * n }, () => r.grid());
      const sense = r.varint();
      return { kind: 'precrease', segments, sense: sense === 1 ? 'valley' : sense === 0 ? 'mountain' : undefined };
    }
    default:
      throw new ShareLinkError('invalid', `unknown operation ${tag}`);
  }
}

export function encodeLog(ops: readonly RecordedOperation[]): Uint8Array {
  const w = new Writer();
  w.varint(ops.length);
  for (const op of ops) writeOperation(w, op);
  return w.done();
}

/** The operations in the bytes, as written, without `validateLog`'s bounds: for logs the solver recorded itself. */
export function readLog(bytes: Uint8Array): RecordedOperation[] {
  const r = new Reader(bytes);
  const n = r.count(MAX_OPERATIONS, 1);
  const ops = Array.from({ length: n }, () => readOperation(r));
  if (!r.finished) throw new ShareLinkError('corrupt', 'trailing bytes');
  return ops as RecordedOperation[];
}

/** A log from untrusted bytes (a link's): read, then every field checked. */
export function decodeLog(bytes: Uint8Array): RecordedOperation[] {
  return validateLog(readLog(bytes));
}

/** One operation as the solver takes it: a log of one. */
export function operationBytes(op: RecordedOperation): Uint8Array {
  return encodeLog([op]);
}

/** The operation in a log of one, as the solver gives it. */
export function operationOf(bytes: Uint8Array): RecordedOperation {
  const [op, ...rest] = readLog(bytes);
  if (!op || rest.length > 0) throw new ShareLinkError('corrupt', 'not one operation');
  return op;
}

// ---------------------------------------------------------------- text

function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  if (text.length % 4 === 1) throw new ShareLinkError('corrupt', 'bad length');
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

const FRAGMENT = /^#?v([1-9][0-9]{0,2})\.([A-Za-z0-9_-]+)$/;

/** The fragment (with its '#') of a link holding `ops`. */
export function encodeShareFragment(ops: readonly RecordedOperation[]): string {
  return `#v${SHARE_FORMAT_VERSION}.${toBase64Url(deflateSync(encodeLog(ops), { level: 9 }))}`;
}

/**
 * The log in a link or fragment (anything ending in `#v1.…`, or the
 * fragment alone). Throws only `ShareLinkError`.
 */
export function decodeShareFragment(linkOrFragment: string): RecordedOperation[] {
  if (typeof linkOrFragment !== 'string') throw new ShareLinkError('not-a-link');
  const hash = linkOrFragment.lastIndexOf('#');
  const fragment = hash >= 0 ? linkOrFragment.slice(hash) : linkOrFragment;
  if (fragment.length > MAX_FRAGMENT_LENGTH) throw new ShareLinkError('too-long');
  const match = FRAGMENT.exec(fragment);
  if (!match) throw new ShareLinkError('not-a-link');
  const version = Number(match[1]);
  if (version > SHARE_FORMAT_VERSION) throw new ShareLinkError('unknown-version');
  // Format 1 is the only one so far; a later format dispatches on `version` here.
  return decodeLog(inflateWhole(fromBase64Url(match[2]!)));
}

/** The bytes of a raw deflate stream, at most `MAX_INFLATED_BYTES` of them. */
function inflateCapped(deflated: Uint8Array): Uint8Array {
  // One byte more than allowed: a log that fills it is too large. (With a
  // buffer of its own, fflate stops once the buffer is full.)
  return inflateSync(deflated, { out: new Uint8Array(MAX_INFLATED_BYTES + 1) });
}

/**
 * The log's bytes from the link's: one whole deflate stream and nothing
 * after it. fflate stops at the stream's last block and ignores what follows
 * (it does not say how much it read: fflate#221), so a link pasted twice
 * would open as one. A deflate stream is a prefix code, so the stream ends
 * before the last byte exactly when the input without that byte still
 * inflates (inflateSync throws "unexpected EOF" on a stream cut short).
 */
function inflateWhole(deflated: Uint8Array): Uint8Array {
  let inflated: Uint8Array;
  try {
    inflated = inflateCapped(deflated);
  } catch {
    throw new ShareLinkError('corrupt', 'cannot inflate');
  }
  if (inflated.length > MAX_INFLATED_BYTES) throw new ShareLinkError('too-large');
  let endsEarly = true;
  try {
    inflateCapped(deflated.subarray(0, -1));
  } catch {
    endsEarly = false;
  }
  if (endsEarly) throw new ShareLinkError('corrupt', 'bytes after the end');
  return inflated;
}
