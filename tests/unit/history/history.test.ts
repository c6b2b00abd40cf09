import { describe, expect, it } from 'vitest';
import { History } from '../../../web/history/history';
import type { RecordedOperation } from '../../../web/sequence/recorded-operation';

const split: RecordedOperation = { kind: 'crease', segments: [0, 0, 1, 1] };
const fold: RecordedOperation = { kind: 'fold', face: [0.75, 0.25], axis: [0.5, 0.5], angle: 18000 };
const squash: RecordedOperation = { kind: 'squash', direction: [0, 0, -1], point: [0.5, 0.5, 0], factor: 1000 };

/** Distinct snapshot-like bytes. */
const bytes = (...values: number[]) => Uint8Array.from(values);

describe('history', () => {
  it('undoes and redoes in order, returning byte-identical snapshots', () => {
    const s0 = bytes(0, 0, 0);
    const s1 = bytes(1, 2, 3);
    const s2 = bytes(4, 5, 6, 7);
    const history = new History(s0);
    history.commit(split, s1);
    history.commit(fold, s2);
    expect([history.undoCount, history.redoCount]).toEqual([2, 0]);
    expect(history.undo()).toEqual(s1);
    expect(history.undo()).toEqual(s0);
    expect(history.undo()).toBeNull();
    expect(history.canUndo).toBe(false);
    expect(history.redo()).toEqual(s1);
    expect(history.redo()).toEqual(s2);
    expect(history.redo()).toBeNull();
    expect(history.current).toEqual(s2);
    expect(history.entries.map((e) => e.operation)).toEqual([split, fold]);
    expect(history.entries[1]).toEqual({ operation: fold, before: s1, after: s2 });
  });

  it('clears redo on a new commit, whose "before" is the state undone to', () => {
    const history = new History(bytes(0));
    history.commit(split, bytes(1));
    history.commit(fold, bytes(2));
    history.undo();
    history.commit(squash, bytes(3));
    expect(history.canRedo).toBe(false);
    expect(history.redo()).toBeNull();
    expect(history.operations).toEqual([split, squash]);
    expect(history.entries[1]!.before).toEqual(bytes(1));
    expect(history.undo()).toEqual(bytes(1));
  });

  it('keeps its own copies: what it is given or returns can be changed or transferred away', () => {
    const given = bytes(9, 9);
    const history = new History(bytes(0));
    history.commit(split, given);
    given[0] = 1;
    const undone = history.undo()!;
    // The client transfers what it sends: simulate that by detaching the returned buffer.
    structuredClone(undone, { transfer: [undone.buffer] });
    expect(undone.byteLength).toBe(0);
    expect(history.redo()).toEqual(bytes(9, 9));
    expect(history.undo()).toEqual(bytes(0));
  });

  it('refines the latest entry with the settled snapshot, but not after an undo or redo', () => {
    const history = new History(bytes(0));
    history.commit(fold, bytes(1));
    expect(history.settle(bytes(1, 1))).toBe(true);
    expect(history.current).toEqual(bytes(1, 1));
    expect(history.settle(bytes(1, 2))).toBe(false); // settled once already
    history.commit(split, bytes(2));
    expect(history.entries[1]!.before).toEqual(bytes(1, 1));
    expect(history.undo()).toEqual(bytes(1, 1));
    expect(history.settle(bytes(7))).toBe(false);
    expect(history.redo()).toEqual(bytes(2));
    expect(history.settle(bytes(8))).toBe(false);
    expect(history.undo()).toEqual(bytes(1, 1));
  });

  it('serialises the operation log of the current state, and it survives JSON', () => {
    const history = new History(bytes(0));
    history.commit(split, bytes(1));
    history.commit(fold, bytes(2));
    history.commit(squash, bytes(3));
    history.undo();
    const json = JSON.stringify(history);
    expect(JSON.parse(json)).toEqual({ version: 1, operations: [split, fold] });
    // Grid coordinates survive exactly.
    expect((JSON.parse(json).operations[1] as { face: number[] }).face).toEqual([0.75, 0.25]);
  });

  it('tells its listener about every change, and reset forgets everything', () => {
    const seen: [number, number][] = [];
    const history = new History(bytes(0), (h) => seen.push([h.undoCount, h.redoCount]));
    history.commit(split, bytes(1));
    history.undo();
    history.redo();
    history.reset(bytes(5));
    expect(seen).toEqual([
      [1, 0],
      [0, 1],
      [1, 0],
      [0, 0],
    ]);
    expect(history.current).toEqual(bytes(5));
    expect(history.undo()).toBeNull();
  });
});
