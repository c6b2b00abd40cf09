import { describe, expect, it } from 'vitest';
import { transferablesOf } from '../../web/solver/protocol';
import { readFoldModel, readModelBuffers } from '../../web/solver/model-buffers';
import { loadSolver } from './support/real-wasm';

const Paper = loadSolver();

describe('transferablesOf', () => {
  it('lists every buffer of a model once, none of them WASM memory', () => {
    const paper = new Paper();
    const model = readModelBuffers(paper);
    const buffers = transferablesOf({ kind: 'model', model, status: { maxSpringError: 0, settled: true, iterations: 0 } });
    // One buffer per typed array of the model (10 today: the face orders are an export's, not posted), each once.
    const arrays = Object.values(model).filter((value) => ArrayBuffer.isView(value)).length;
    expect(arrays).toBe(10);
    expect('faceOrders' in model).toBe(false);
    expect(buffers).toHaveLength(arrays);
    expect(new Set(buffers).size).toBe(arrays);
    // The glue copies out of WASM memory: transferring these cannot detach the module's memory.
    for (const buffer of buffers) expect(buffer.byteLength).toBeLessThan(64 * 1024);
    const before = paper.positions();
    structuredClone(buffers, { transfer: buffers });
    expect(Array.from(paper.positions())).toEqual(Array.from(before));
    paper.free();
  });

  it('transfers a snapshot but nothing for plain requests', () => {
    const snapshot = new Uint8Array(8);
    expect(transferablesOf({ kind: 'load', id: 1, snapshot })).toEqual([snapshot.buffer]);
    expect(transferablesOf({ kind: 'load', id: 1, snapshot: null })).toEqual([]);
    expect(transferablesOf({ kind: 'setRotation', id: 2, angleRadians: 1 })).toEqual([]);
    expect(transferablesOf({ kind: 'fatal', message: 'x' })).toEqual([]);
  });

  it('transfers the snapshots and models of the files requests', () => {
    const paper = new Paper();
    const [a, b] = [paper.snapshot(), paper.snapshot()];
    expect(transferablesOf({ kind: 'modelsOf', id: 3, snapshots: [a, b] })).toEqual([a.buffer, b.buffer]);
    const models = [readFoldModel(paper), readFoldModel(paper)];
    expect(transferablesOf({ kind: 'modelsOf', id: 3, ok: true, models })).toHaveLength(22);
    const log = new Uint8Array([0]);
    expect(transferablesOf({ kind: 'replay', id: 5, log })).toEqual([log.buffer]);
    const fold = new Uint8Array([1, 1, 0, 0, 0, 0, 0]);
    expect(transferablesOf({ kind: 'beginFold', id: 6, operation: fold })).toEqual([fold.buffer]);
    expect(transferablesOf({ kind: 'beginFold', id: 6, ok: true, angleRadians: 1 })).toEqual([]);
    expect(transferablesOf({ kind: 'replay', id: 5, ok: true, initial: a, snapshots: [b], failed: null })).toEqual([a.buffer, b.buffer]);
    paper.free();
  });
});
