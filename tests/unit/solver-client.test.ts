import { describe, expect, it, vi } from 'vitest';
import {
  SolverClient,
  SolverCrashedError,
  SolverRequestError,
  SolverTerminatedError,
} from '../../web/solver/client';
import { FakeWorker } from './support/fake-worker';

describe('SolverClient', () => {
  it('gives each request its own id and resolves it with the matching response', async () => {
    const worker = new FakeWorker();
    const client = new SolverClient(worker);
    const first = client.request({ kind: 'hello' });
    const second = client.request({ kind: 'snapshot' });
    const [a, b] = worker.posted.map((p) => p.message);
    expect(a!.id).not.toBe(b!.id);
    expect(client.pendingCount).toBe(2);

    // Answer out of order: ids, not arrival order, pair them up.
    worker.emit({ kind: 'snapshot', id: b!.id, ok: true, snapshot: new Uint8Array([7]) });
    worker.emit({ kind: 'hello', id: a!.id, ok: true, wasmVertexCount: 4 });
    expect((await first).wasmVertexCount).toBe(4);
    expect(Array.from((await second).snapshot)).toEqual([7]);
    expect(client.pendingCount).toBe(0);
  });

  it('transfers the buffers of a request instead of copying them', () => {
    const worker = new FakeWorker();
    const client = new SolverClient(worker);
    const snapshot = new Uint8Array([1, 2, 3]);
    void client.request({ kind: 'load', snapshot });
    expect(worker.posted[0]!.transfer).toEqual([snapshot.buffer]);
    void client.request({ kind: 'hello' });
    expect(worker.posted[1]!.transfer).toEqual([]);
  });

  it('rejects a request the worker refused, naming the request', async () => {
    const worker = new FakeWorker();
    const client = new SolverClient(worker);
    const pending = client.request({ kind: 'beginHingeRotation', face: 0, edge: 9, layers: 'lifted', upward: true });
    worker.emit({ kind: 'error', id: worker.posted[0]!.message.id, ok: false, reason: 'not-an-axis', message: 'not a crease' });
    await expect(pending).rejects.toThrow(SolverRequestError);
    await expect(pending).rejects.toThrow('beginHingeRotation: not a crease');
    await expect(pending).rejects.toMatchObject({ reason: 'not-an-axis', solverMessage: 'not a crease' });
    expect(client.isAlive).toBe(true);
  });

  it('passes events on and keeps them apart from responses', () => {
    const worker = new FakeWorker();
    const onEvent = vi.fn();
    new SolverClient(worker, { onEvent });
    const status = { maxSpringError: 0, settled: true, iterations: 3 };
    worker.emit({ kind: 'settled', status, snapshot: null });
    expect(onEvent).toHaveBeenCalledWith({ kind: 'settled', status, snapshot: null });
  });

  it.each([
    ['a WASM panic', (w: FakeWorker) => w.emit({ kind: 'fatal', message: 'RuntimeError: unreachable' }), 'fatal'],
    ['an uncaught error', (w: FakeWorker) => w.fail('boom'), 'error'],
    ['an unreadable message', (w: FakeWorker) => w.onmessageerror?.({} as MessageEvent), 'messageerror'],
  ] as const)('on %s: terminates the worker, rejects what is pending, reports once', async (_, kill, reason) => {
    const worker = new FakeWorker();
    const onCrash = vi.fn();
    const client = new SolverClient(worker, { onCrash });
    const pending = client.request({ kind: 'snapshot' });
    kill(worker);
    kill(worker);
    await expect(pending).rejects.toBeInstanceOf(SolverCrashedError);
    expect(worker.terminated).toBe(true);
    expect(client.isAlive).toBe(false);
    expect(onCrash).toHaveBeenCalledTimes(1);
    expect(onCrash.mock.calls[0]![0].reason).toBe(reason);
    await expect(client.request({ kind: 'hello' })).rejects.toBeInstanceOf(SolverCrashedError);
  });

  it('terminate() stops the worker and rejects pending requests', async () => {
    const worker = new FakeWorker();
    const client = new SolverClient(worker);
    const pending = client.request({ kind: 'hello' });
    client.terminate();
    await expect(pending).rejects.toBeInstanceOf(SolverTerminatedError);
    expect(worker.terminated).toBe(true);
    await expect(client.request({ kind: 'hello' })).rejects.toBeInstanceOf(SolverTerminatedError);
  });

  it('ignores responses nobody waits for', () => {
    const worker = new FakeWorker();
    const events: unknown[] = [];
    const client = new SolverClient(worker, { onEvent: (event) => events.push(event) });
    worker.emit({ kind: 'hello', id: 999, ok: true, wasmVertexCount: 4 });
    expect(client.pendingCount).toBe(0);
    expect(events).toEqual([]);
    expect(client.isAlive).toBe(true);
  });
});
