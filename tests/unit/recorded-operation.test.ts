// Recorded operations refer to the paper by crease-pattern geometry on a
// grid; the solver records them from gestures and applies them (they cross
// as bytes: a log of one in the share link's format). Applied to the state
// before the gesture they give what the gesture gave, and their fold angles
// read as valley (+) and mountain (−).

import { describe, expect, it } from 'vitest';
import { GRID, recordCreasePattern, type RecordedOperation } from '../../web/sequence/recorded-operation';
import { decodeShareFragment, encodeLog, operationBytes, operationOf } from '../../web/sequence/share-link';
import { LogReplay, PaperError, type Paper as PaperType } from '../../web/solver/paper';
import { loadSolver, replayed } from './support/real-wasm';

const Paper = loadSolver();
const apply = (paper: PaperType, op: RecordedOperation) => paper.apply(operationBytes(op));

const sortedCreasePattern = (paper: PaperType) => {
  const cp = paper.creasePatternPositions();
  return Array.from({ length: paper.vertexCount() }, (_, v) => `${cp[2 * v]!.toFixed(6)},${cp[2 * v + 1]!.toFixed(6)}`).sort();
};

const grid = (x: number) => Math.round(x * GRID) / GRID;

describe('recorded operations', () => {
  it('the golden link of the hand folds (precrease, hinge fold, reverse fold, turn over) replays to its last step', async () => {
    const { default: golden } = await import('./sequence/fixtures/share-links.json');
    const entry = golden.find((e) => e.note.includes('reverseFold'))!;
    const replay = new LogReplay(encodeLog(decodeShareFragment(entry.link)));
    while (replay.step());
    expect([replay.done, replay.total]).toEqual([7, 7]);
    replay.free();
  });

  it('the golden link of the petal fold (compound fold, tag 9) replays: one corner of the square base goes up to the long diamond\'s tip', async () => {
    const { default: golden } = await import('./sequence/fixtures/share-links.json');
    const entry = golden.find((e) => e.note.includes('compoundFold'))!;
    const ops = decodeShareFragment(entry.link);
    expect(ops.at(-1)).toMatchObject({ kind: 'compoundFold', fold: 'petal' });
    const paper = replayed(ops);
    const cp = paper.creasePatternPositions();
    const pos = paper.positions();
    const corners = [0, 1, 2, 3].map((v) => [pos[3 * v]!, pos[3 * v + 1]!, pos[3 * v + 2]!]);
    expect(Array.from(cp.subarray(0, 8))).toEqual([0, 0, 1, 0, 1, 1, 0, 1]);
    const tip = 0.5 + Math.tan(Math.PI / 8) / 2;
    expect(corners.filter(([x, y]) => Math.hypot(x! - tip, y! - tip) < 1e-4)).toHaveLength(1);
    expect(corners.filter(([x, y]) => Math.hypot(x!, y!) < 1e-6)).toHaveLength(3);
    expect(Math.max(...corners.map((c) => Math.abs(c[2]!)))).toBeLessThan(1e-6);
    paper.free();
  });

  it('a crease pattern from a file lays on a fresh sheet exactly as the file opens, and only there', () => {
    // The waterbomb base: both diagonals and both midlines, as pieces from the centre.
    const pattern = [0.5, 0.5, 0, 0, 0.5, 0.5, 1, 0, 0.5, 0.5, 1, 1, 0.5, 0.5, 0, 1, 0.5, 0.5, 0.5, 0, 0.5, 0.5, 1, 0.5, 0.5, 0.5, 0.5, 1, 0.5, 0.5, 0, 0.5];
    const recorded = recordCreasePattern(pattern);
    const opened = Paper.fromCreasePattern(pattern);
    const replayed = new Paper();
    expect(apply(replayed, recorded)).toBe(8);
    expect(Array.from(replayed.snapshot())).toEqual(Array.from(opened.snapshot()));
    // Not over a fold already made: the paper is left as it was.
    const before = Array.from(replayed.snapshot());
    expect(() => apply(replayed, recorded)).toThrow(/fresh sheet/);
    try {
      apply(replayed, recorded);
    } catch (error) {
      expect(error).toBeInstanceOf(PaperError);
      expect((error as PaperError).reason).toBe('crease-pattern');
    }
    expect(Array.from(replayed.snapshot())).toEqual(before);
    for (const p of [opened, replayed]) p.free();
  });

  it('a fold line is recorded from the creases it made and replays from them, through both layers', () => {
    const live = new Paper();
    live.splitOrthographic([-1, -1, 5], [2, 2, 5], [0, 0, -1]);
    const flap = live.faceAt(0.1, 0.9);
    live.rotateFace(flap, live.axisForCreasePattern(flap, [0.1, 0.9]), Math.PI, 0.1);
    const before = live.snapshot();
    const commit = live.commitOrthographic([1, 0, 5], [0.5, 0.5, 5], [0, 0, -1]);
    expect(commit.facesSplit).toBe(2);
    const recorded = operationOf(commit.recorded!);
    if (recorded.kind !== 'crease') throw new Error(`not a crease: ${recorded.kind}`);
    expect(recorded.segments).toHaveLength(8);
    for (const x of recorded.segments) expect(Number.isInteger(x * GRID)).toBe(true);

    const replay = Paper.fromSnapshot(before);
    expect(apply(replay, recorded)).toBe(2);
    expect(replay.faceCount()).toBe(live.faceCount());
    expect(sortedCreasePattern(replay)).toEqual(sortedCreasePattern(live));
    expect(Array.from(replay.positionsF64())).toEqual(Array.from(live.positionsF64()));
    // A line that cuts nothing records nothing and changes nothing (once settled: a gesture starts from rest).
    live.settleFinish();
    const snapshot = Array.from(live.snapshot());
    expect(live.commitOrthographic([3, 3, 5], [4, 3, 5], [0, 0, -1])).toEqual({ facesSplit: 0, recorded: null });
    expect(Array.from(live.snapshot())).toEqual(snapshot);
    for (const p of [live, replay]) p.free();
  });

  it('a precrease keeps its sense as the viewer saw it, through the bytes the link writes', () => {
    const live = new Paper();
    const commit = live.commitOrthographic([0, 0, 5], [1, 1, 5], [0, 0, -1], 'mountain');
    const recorded = operationOf(commit.recorded!);
    expect(recorded).toEqual({ kind: 'precrease', segments: [0, 0, 1, 1], sense: 'mountain' });
    // Unfolded, a mountain crease of the paper (seen from its front, as the viewer sees it here).
    const crease = Array.from({ length: live.edgeCount() }, (_, e) => e).find((e) => live.edges()[3 * e + 2] !== 0)!;
    expect(live.edges()[3 * crease + 2]).toBe(1); // flat
    expect(live.edgeSenses()[crease]).toBe(-1);
    const replay = new Paper();
    expect(apply(replay, { kind: 'precrease', segments: [0, 0, 1, 1], sense: 'valley' })).toBe(1);
    expect(Array.from(replay.edgeSenses()).filter((s) => s !== 0)).toEqual([1]);
    for (const p of [live, replay]) p.free();
  });

  it('a hinge fold and a turn over, encoded by the link codec, replay in the solver', () => {
    const paper = new Paper();
    apply(paper, { kind: 'crease', segments: [0, 0.5, 1, 0.5] });
    apply(paper, { kind: 'hingeFold', face: [0.5, 0.75], axis: [0.5, 0.5], angle: 18000, layers: 'lifted' });
    paper.settleFully();
    const p = paper.positionsF64();
    const at = (u: number, v: number) => {
      const cp = paper.creasePatternPositionsF64();
      const k = Array.from({ length: paper.vertexCount() }, (_, i) => i).find((i) => cp[2 * i] === u && cp[2 * i + 1] === v)!;
      return [p[3 * k]!, p[3 * k + 1]!, p[3 * k + 2]!];
    };
    // The upper half lies on the lower, towards the viewer: a valley fold as seen.
    at(0, 1).forEach((x, k) => expect(x).toBeCloseTo([0, 0, 0][k]!, 12));
    expect(Array.from(paper.foldAngles()).filter((a) => a !== 0)).toEqual([180]);
    apply(paper, { kind: 'turnOver' });
    const q = paper.positionsF64();
    for (let v = 0; v < paper.vertexCount(); v++) expect(q[3 * v]).toBeCloseTo(1 - p[3 * v]!, 12);
    paper.free();
  });

  it('a fold replays bit-identically, and a positive angle is a valley fold', () => {
    const paper = new Paper();
    paper.splitOrthographic([0.5, -1, 5], [0.5, 2, 5], [0, 0, -1]);
    paper.settleFully();
    const before = paper.snapshot();
    const face = paper.faceAt(0.9, 0.5);
    const edge = paper.axisForCreasePattern(face, [0.9, 0.5]);
    for (const angle of [Math.PI / 2, -Math.PI / 2]) {
      const recorded = operationOf(Paper.fromSnapshot(before).recordFold(face, edge, angle));
      if (recorded.kind !== 'fold') throw new Error('not a fold');
      expect(Math.abs(recorded.angle)).toBe(9000);
      const direct = Paper.fromSnapshot(before);
      direct.rotateFace(face, edge, angle, (5 * Math.PI) / 180);
      const replay = Paper.fromSnapshot(before);
      apply(replay, recorded);
      expect(Array.from(replay.positionsF64())).toEqual(Array.from(direct.positionsF64()));
      const crease = Array.from(replay.foldAngles()).find((_, e) => replay.edges()[3 * e + 2]! >= 2)!;
      expect(Math.sign(crease)).toBe(Math.sign(recorded.angle));
      expect(Math.abs(crease)).toBeCloseTo(90, 0);
      // The engine's commit of the same gesture is that replay.
      const committed = Paper.fromSnapshot(before);
      expect(operationOf(committed.commitRotate(face, edge, angle).recorded!)).toEqual(recorded);
      expect(Array.from(committed.positionsF64())).toEqual(Array.from(replay.positionsF64()));
      for (const p of [direct, replay, committed]) p.free();
    }
    paper.free();
  });

  it('a rotation gesture ends as the recorded fold a replay makes', () => {
    const paper = new Paper();
    paper.splitOrthographic([0.5, -1, 5], [0.5, 2, 5], [0, 0, -1]);
    paper.settleFinish();
    const before = paper.snapshot();
    const face = paper.faceAt(0.9, 0.5);
    const edge = paper.axisForCreasePattern(face, [0.9, 0.5]);
    paper.beginRotation(face, edge);
    expect(paper.gestureOpen).toBe(true);
    paper.setRotation(1);
    paper.setRotation(Math.PI);
    expect(paper.rotationAxis()?.angle).toBe(Math.PI);
    const recorded = operationOf(paper.endRotation());
    expect(paper.gestureOpen).toBe(false);
    expect(paper.rotationAxis()).toBeNull();
    const replay = Paper.fromSnapshot(before);
    apply(replay, recorded);
    expect(Array.from(paper.positionsF64())).toEqual(Array.from(replay.positionsF64()));
    for (const p of [paper, replay]) p.free();
  });

  it('a fold that refers to paper that is not there fails with a message and a reason', () => {
    const paper = new Paper();
    expect(() => apply(paper, { kind: 'fold', face: [0.5, 0.5], axis: [0.5, 0.5], angle: 9000 })).toThrow(/not there/);
    expect(() => apply(paper, { kind: 'fold', face: [0.5, 0.5], axis: [0.5, 0.5], angle: 9000 })).toThrow(expect.objectContaining({ reason: 'not-there' }));
    paper.free();
  });

  it('squash parameters land on the grid and the factor is clamped', () => {
    const paper = new Paper();
    const op = operationOf(paper.commitSquash([0.1, 0.2, -1], [0.3, 0.4, 0.123456789], 1.7).recorded!);
    expect(op).toEqual({ kind: 'squash', direction: [grid(0.1), grid(0.2), -1], point: [grid(0.3), grid(0.4), grid(0.123456789)], factor: 1000 });
    paper.free();
  });

  it('a collapse folds every crease on its segments together, the named face staying still', () => {
    const paper = new Paper();
    for (const [a, b, c, d] of [[0, 0, 1, 1], [1, 0, 0, 1], [0, 0.5, 1, 0.5], [0.5, 0, 0.5, 1]] as const) {
      paper.splitOrthographic([a - (c - a), b - (d - b), 5], [c + (c - a), d + (d - b), 5], [0, 0, -1]);
    }
    expect(paper.faceCount()).toBe(8);
    const { recorded } = paper.commitCollapse([0.35, 0.15], [0, 0, 1, 1, 1, 0, 0, 1, 0, 0.5, 1, 0.5], [-Math.PI, -Math.PI, Math.PI]);
    const op = operationOf(recorded!);
    expect(op).toEqual({ kind: 'collapse', face: [grid(0.35), grid(0.15)], segments: [0, 0, 1, 1, 1, 0, 0, 1, 0, 0.5, 1, 0.5], angles: [-18000, -18000, 18000] });
    expect(paper.maxSpringError()).toBeLessThan(1e-12);
    // The top corners land on the bottom ones; the bottom edge stays.
    const pos = paper.positionsF64();
    const cp = paper.creasePatternPositions();
    for (let v = 0; v < paper.vertexCount(); v++) {
      const [u, w] = [cp[2 * v]!, cp[2 * v + 1]!];
      const expected = w > 0.99 ? [u, 0, 0] : w < 0.01 ? [u, 0, 0] : null;
      if (expected) expect(Array.from(pos.subarray(3 * v, 3 * v + 3)).map((x) => +x.toFixed(9) + 0)).toEqual(expected);
    }
    const angles = paper.foldAngles();
    expect(Array.from(angles).filter((a) => Math.abs(a + 180) < 1e-3).length).toBe(4);
    expect(Array.from(angles).filter((a) => Math.abs(a - 180) < 1e-3).length).toBe(2);
    paper.free();
  });

  it('a collapse that refers to paper that is not there fails with a message and changes nothing', () => {
    const paper = new Paper();
    apply(paper, { kind: 'crease', segments: [0, 0, 1, 1] });
    const before = paper.positionsF64();
    expect(() => apply(paper, { kind: 'collapse', face: [0.9, 0.1], segments: [0, 0, 1, 1, 0, 1, 1, 0], angles: [9000, 9000] })).toThrow(/not there.*segment 1/);
    expect(() => apply(paper, { kind: 'collapse', face: [2, 2], segments: [0, 0, 1, 1], angles: [9000] })).toThrow(/not there/);
    expect(paper.positionsF64()).toEqual(before);
    paper.free();
  });

  it('a replay names the step that cannot be made', () => {
    const log: RecordedOperation[] = [
      { kind: 'crease', segments: [0.5, 0, 0.5, 1] },
      { kind: 'fold', face: [0.1, 0.1], axis: [0.9, 0.9], angle: 9000 },
    ];
    expect(() => Paper.replay(new Uint8Array(0))).toThrow(expect.objectContaining({ reason: 'corrupt' }));
    try {
      Paper.replay(operationBytesOfLog(log));
      throw new Error('replayed');
    } catch (error) {
      expect(error).toBeInstanceOf(PaperError);
      expect(error).toMatchObject({ reason: 'not-there', step: 1, message: 'Step 2 cannot be made: this fold refers to paper that is not there' });
    }
  });
});

function operationBytesOfLog(log: RecordedOperation[]): Uint8Array {
  const parts = log.map((op) => operationBytes(op).subarray(1));
  return Uint8Array.from([log.length, ...parts.flatMap((p) => Array.from(p))]);
}
