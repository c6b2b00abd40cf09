// The session keeps the last committed snapshot on the page's side and, when
// the worker dies, spawns a new one and loads that snapshot into it.

import { describe, expect, it, vi } from 'vitest';
import { PaperSession, replayStopGraceMs } from '../../web/paper-session';
import { ReplayCancelledError } from '../../web/sequence/sequences';
import { SolverClient, type SolverClientCallbacks } from '../../web/solver/client';
import type { ModelBuffers, SolverRequest } from '../../web/solver/protocol';
import { operationBytes, readLog } from '../../web/sequence/share-link';
import { FakeWorker } from './support/fake-worker';

function squareModel(): ModelBuffers {
  return {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]),
    creasePatternPositions: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]),
    triangles: new Uint32Array([0, 1, 2, 0, 0, 2, 3, 0]),
    edges: new Uint32Array([0, 1, 0, 1, 2, 0, 2, 3, 0, 3, 0, 0]),
    edgeSenses: new Int8Array(4),
    edgeFaces: new Uint32Array([0, 0xffff_ffff, 0, 0xffff_ffff, 0, 0xffff_ffff, 0, 0xffff_ffff]),
    foldAngles: new Float32Array(4),
    faceVertices: new Uint32Array([4, 0, 1, 2, 3]),
    faceNormals: new Float32Array([0, 0, 1]),
    faceLayers: new Int32Array(1),
    faceCount: 1,
    vertexCount: 4,
    edgeCount: 4,
    creaseCount: 0,
  };
}

/** A scripted solver: answers load and apply, then settles; its "state" is the snapshot bytes. */
function scriptedSolver(worker: FakeWorker, log: SolverRequest[]) {
  let state = new Uint8Array([0]);
  /** A replay under way that `cancelReplay` stops (one turnOver), or one stuck in a step that never ends (two). */
  let running: { id: number; stuck: boolean } | null = null;
  worker.respond = (request, w) => {
    log.push(request);
    queueMicrotask(() => {
      // As a real worker: the relaxation runs in later tasks, after the response is handled.
      const settle = () =>
        setTimeout(() =>
          w.emit({ kind: 'settled', status: { maxSpringError: 0, settled: true, iterations: 1 }, snapshot: state.slice() }),
        );
      switch (request.kind) {
        case 'load':
          state = request.snapshot ? request.snapshot.slice() : new Uint8Array([0]);
          w.emit({ kind: 'model', model: squareModel(), status: { maxSpringError: 0.1, settled: false, iterations: 0 } });
          w.emit({ kind: 'load', id: request.id, ok: true, snapshot: state.slice() });
          settle();
          break;
        case 'apply':
          state = new Uint8Array([...state, state.length]);
          w.emit({ kind: 'apply', id: request.id, ok: true, facesSplit: 1, snapshot: state.slice(), recorded: operationBytes(recorded) });
          settle();
          break;
        case 'crashForTesting':
          w.emit({ kind: 'fatal', message: 'RuntimeError: unreachable' });
          break;
        case 'replay': {
          // The log is "replayable" up to its first squash; step i's state is [0, 1, …, i + 1].
          const operations = readLog(request.log);
          const turns = operations.filter((op) => op.kind === 'turnOver').length;
          if (turns > 0) {
            running = { id: request.id, stuck: turns > 1 }; // a replay that runs until it is stopped
            break;
          }
          const bad = operations.findIndex((op) => op.kind === 'squash');
          const made = bad >= 0 ? operations.slice(0, bad) : operations;
          const snapshots = made.map((_, i) => Uint8Array.from({ length: i + 2 }, (_, k) => k));
          const failed = bad >= 0 ? { step: bad, reason: 'not-there', message: `Step ${bad + 1} cannot be made` } : null;
          w.emit({ kind: 'replay', id: request.id, ok: true, initial: new Uint8Array([0]), snapshots, failed });
          break;
        }
        case 'cancelReplay':
          w.emit({ kind: 'cancelReplay', id: request.id, ok: true, stopping: running !== null });
          if (running && !running.stuck) {
            w.emit({ kind: 'error', id: running.id, ok: false, reason: 'cancelled', message: 'the replay was stopped' });
            running = null;
          }
          break;
        case 'modelsOf':
          w.emit({
            kind: 'modelsOf',
            id: request.id,
            ok: true,
            models: request.snapshots.map(() => ({ ...squareModel(), faceOrders: new Int32Array(0) })),
            ...(request.faceOrders ? { faceOrders: new Int32Array(0) } : {}),
          });
          break;
        default:
          w.emit({ kind: 'error', id: request.id, ok: false, reason: 'error', message: 'not scripted' });
      }
    });
  };
}

function sessionWithFakes() {
  const workers: FakeWorker[] = [];
  const log: SolverRequest[] = [];
  const crashes: boolean[] = [];
  const session = new PaperSession(
    (callbacks: SolverClientCallbacks) => {
      const worker = new FakeWorker();
      scriptedSolver(worker, log);
      workers.push(worker);
      return new SolverClient(worker, callbacks);
    },
    { onCrash: (_, restored) => crashes.push(restored) },
  );
  return { session, workers, log, crashes };
}

const split = { kind: 'splitOrthographic', pointA: [0.5, 0, 1], pointB: [0.5, 1, 1], viewDirection: [0, 0, -1] } as const;
/** What the scripted solver records for any operation. */
const recorded = { kind: 'crease', segments: [0.5, 0, 0.5, 1] } as const;

describe('PaperSession', () => {
  it('is not ready between an operation and the settle that follows it', async () => {
    const { session } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    expect(session.status.settled).toBe(false);
    let ready = false;
    const waiting = session.ready().then(() => (ready = true));
    await Promise.resolve();
    expect(ready).toBe(false);
    await waiting;
    expect(session.status.settled).toBe(true);
  });

  it('a request still pending does not hold ready() back once settled', async () => {
    const { session, workers } = sessionWithFakes();
    await session.ready();
    workers[0]!.respond = null; // this worker stops answering requests
    void session.hello().catch(() => {});
    await expect(session.ready()).resolves.toBeUndefined();
  });

  it('loads a fresh sheet and is ready once the solver settles', async () => {
    const { session, log } = sessionWithFakes();
    await session.ready();
    expect(log[0]).toMatchObject({ kind: 'load', snapshot: null });
    expect(session.model?.faceCount).toBe(1);
    expect(session.status.settled).toBe(true);
  });

  it("a preview's frame draws the faces at the layers it says; a frame without says nothing of them", async () => {
    const { session, workers } = sessionWithFakes();
    await session.ready();
    const model = session.model!;
    const status = { maxSpringError: 0, settled: true, iterations: 0 };
    const pose = { positions: model.positions.slice(), faceNormals: model.faceNormals.slice(), status };
    workers[0]!.emit({ kind: 'positions', ...pose, faceLayers: Int32Array.of(7) });
    await Promise.resolve();
    expect(Array.from(session.model!.faceLayers)).toEqual([7]);
    workers[0]!.emit({ kind: 'positions', ...pose });
    await Promise.resolve();
    expect(Array.from(session.model!.faceLayers)).toEqual([7]);
    // Layers for another topology are not taken.
    workers[0]!.emit({ kind: 'positions', ...pose, faceLayers: Int32Array.of(1, 2) });
    await Promise.resolve();
    expect(Array.from(session.model!.faceLayers)).toEqual([7]);
  });

  it('logs applied operations and commits their snapshot', async () => {
    const { session } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    expect(session.operations).toEqual([recorded]);
    expect(Array.from(session.lastCommittedSnapshot!)).toEqual([0, 1]);
  });

  it('after a crash, respawns the worker and restores the last committed state', async () => {
    const { session, workers, log, crashes } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    const committed = Array.from(session.lastCommittedSnapshot!);

    await session.crashForTesting('panic');
    await session.ready();

    expect(workers).toHaveLength(2);
    expect(workers[0]!.terminated).toBe(true);
    const reload = log.filter((r) => r.kind === 'load').at(-1)!;
    expect(reload.kind === 'load' && Array.from(reload.snapshot!)).toEqual(committed);
    expect(crashes).toEqual([true]);
    expect(session.crashCount).toBe(1);
    expect(session.operations).toEqual([recorded]);
  });

  it('sends a copy of the committed snapshot, so a transfer cannot take it away', async () => {
    const { session, workers } = sessionWithFakes();
    await session.ready();
    await session.crashForTesting('panic');
    await session.ready();
    const loadPost = workers[1]!.posted.find((p) => p.message.kind === 'load')!;
    // Simulate the transfer: detach what was sent.
    structuredClone(loadPost.transfer[0], { transfer: [loadPost.transfer[0] as ArrayBuffer] });
    // The scripted solver's fresh sheet is the one byte [0]: the session still has it.
    expect(Array.from(session.lastCommittedSnapshot!)).toEqual([0]);
    expect(loadPost.message.kind === 'load' && loadPost.message.snapshot!.byteLength).toBe(0); // the copy sent is gone
  });

  it('undo loads the snapshot before the entry, redo the settled one after it; the log follows', async () => {
    const { session, log } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    await session.apply(split);
    await session.ready();
    expect(session.operations).toEqual([recorded, recorded]);

    expect(await session.undo()).toBe(true);
    await session.ready();
    expect(session.operations).toEqual([recorded]);
    const undoLoad = log.at(-1)!;
    expect(undoLoad.kind === 'load' && Array.from(undoLoad.snapshot!)).toEqual([0, 1]);
    expect(await session.undo()).toBe(true);
    expect(await session.undo()).toBe(false);
    await session.ready();
    expect(session.operations).toEqual([]);
    expect(Array.from(session.lastCommittedSnapshot!)).toEqual([0]);

    expect(await session.redo()).toBe(true);
    expect(await session.redo()).toBe(true);
    expect(await session.redo()).toBe(false);
    await session.ready();
    const redoLoad = log.at(-1)!;
    expect(redoLoad.kind === 'load' && Array.from(redoLoad.snapshot!)).toEqual([0, 1, 2]);
    expect(session.operations).toEqual([recorded, recorded]);
  });

  it('opens a sequence as one undo entry per operation, loading the last state', async () => {
    const { session, log } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    const ops = [recorded, { kind: 'fold', face: [0.75, 0.5], axis: [0.5, 0.5], angle: 18000 }] as const;
    await session.loadSequence(ops);
    await session.ready();
    expect(session.operations).toEqual(ops);
    expect(session.history!.undoCount).toBe(2);
    const load = log.at(-1)!;
    expect(load.kind === 'load' && Array.from(load.snapshot!)).toEqual([0, 1, 2]);
    expect(Array.from(session.lastCommittedSnapshot!)).toEqual([0, 1, 2]);
    // Undo walks back through the replayed states.
    await session.undo();
    const undoLoad = log.at(-1)!;
    expect(undoLoad.kind === 'load' && Array.from(undoLoad.snapshot!)).toEqual([0, 1]);
  });

  it('a sequence that cannot be replayed changes nothing', async () => {
    const { session, log } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    const committed = Array.from(session.lastCommittedSnapshot!);
    const requests = log.length;
    await expect(session.loadSequence([recorded, { kind: 'squash', direction: [0, 0, -1], point: [0, 0, 0], factor: 1000 }])).rejects.toThrow(
      /Step 2 cannot be made/,
    );
    await session.ready();
    expect(session.operations).toEqual([recorded]);
    expect(Array.from(session.lastCommittedSnapshot!)).toEqual(committed);
    expect(log.slice(requests).map((r) => r.kind)).toEqual(['replay']);
  });

  it('a replay under way is stopped by the worker between two steps: the same worker goes on, nothing changes', async () => {
    const { session, workers, log, crashes } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    const committed = Array.from(session.lastCommittedSnapshot!);
    expect(session.cancelReplay()).toBe(false);
    const loading = session.loadSequence([recorded, { kind: 'turnOver' }]);
    await vi.waitFor(() => expect(log.at(-1)!.kind).toBe('replay'));
    expect(session.cancelReplay()).toBe(true);
    await expect(loading).rejects.toBeInstanceOf(ReplayCancelledError);
    expect(log.at(-1)!.kind).toBe('cancelReplay');
    expect(workers.map((w) => w.terminated)).toEqual([false]);
    expect(Array.from(session.lastCommittedSnapshot!)).toEqual(committed);
    expect(session.operations).toEqual([recorded]);
    expect(session.cancelReplay()).toBe(false);
    await session.loadSequence([recorded, recorded]);
    expect(session.operations).toEqual([recorded, recorded]);
    expect([crashes, session.crashCount, workers.length]).toEqual([[], 0, 1]);
  });

  it(`a replay stuck in one step is stopped by replacing the worker after ${replayStopGraceMs} ms: it takes the last committed state, no crash is counted`, async () => {
    const { session, workers, log, crashes } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    const committed = Array.from(session.lastCommittedSnapshot!);
    const loading = session.loadSequence([recorded, { kind: 'turnOver' }, { kind: 'turnOver' }]);
    await vi.waitFor(() => expect(log.at(-1)!.kind).toBe('replay'));
    expect(session.cancelReplay()).toBe(true);
    await expect(loading).rejects.toBeInstanceOf(ReplayCancelledError);
    expect(workers.map((w) => w.terminated)).toEqual([true, false]);
    await session.ready();
    const load = log.at(-1)!;
    expect(load.kind === 'load' && Array.from(load.snapshot!)).toEqual(committed);
    expect(session.operations).toEqual([recorded]);
    expect([crashes, session.crashCount]).toEqual([[], 0]);
    expect(session.cancelReplay()).toBe(false);
    await session.loadSequence([recorded, recorded]);
    expect(session.operations).toEqual([recorded, recorded]);
  });

  it('reads the state now and after every entry in one request, with copies of the snapshots', async () => {
    const { session, workers } = sessionWithFakes();
    await session.ready();
    await session.apply(split);
    await session.ready();
    await session.apply(split);
    await session.ready();
    const { steps } = await session.foldModels();
    expect(steps.map((s) => s.operation)).toEqual([recorded, recorded]);
    const post = workers[0]!.posted.find((p) => p.message.kind === 'modelsOf')!;
    expect(post.message.kind === 'modelsOf' && [post.message.faceOrders, post.message.snapshots.map((s) => Array.from(s))]).toEqual([true, [[0, 1], [0, 1, 2]]]);
    expect(post.transfer).toHaveLength(2);
    structuredClone(post.transfer, { transfer: post.transfer as ArrayBuffer[] });
    expect(session.history!.entries.map((e) => Array.from(e.after))).toEqual([[0, 1], [0, 1, 2]]);
  });

  it('an operation that changed nothing is not logged', async () => {
    const { session, workers } = sessionWithFakes();
    await session.ready();
    const respond = workers[0]!.respond!;
    workers[0]!.respond = (request, w) => {
      if (request.kind !== 'apply') return respond(request, w);
      queueMicrotask(() => w.emit({ kind: 'apply', id: request.id, ok: true, facesSplit: 0, snapshot: new Uint8Array([0]), recorded: null }));
    };
    expect(await session.apply(split)).toEqual({ facesSplit: 0, recorded: null });
    expect(session.operations).toEqual([]);
    expect(session.history!.canUndo).toBe(false);
  });

  it('gives up after repeated crashes without settling, and says so', async () => {
    const workers: FakeWorker[] = [];
    const restoredFlags: boolean[] = [];
    const session = new PaperSession(
      (callbacks) => {
        const worker = new FakeWorker();
        // This solver dies on every load.
        worker.respond = (_, w) => queueMicrotask(() => w.emit({ kind: 'fatal', message: 'RuntimeError: unreachable' }));
        workers.push(worker);
        return new SolverClient(worker, callbacks);
      },
      { onCrash: (_, restored) => restoredFlags.push(restored) },
    );
    await expect(session.ready()).rejects.toThrow(/crashed 4 times/);
    expect(workers).toHaveLength(4);
    expect(restoredFlags.at(-1)).toBe(false);
  });

  it('a gesture whose commit waits ends its entry where the paper came to rest meanwhile', async () => {
    const { session } = sessionWithFakes();
    await session.ready();
    const gesture = await session.applyGesture(split);
    await session.ready(); // the paper settles while, say, a question is open
    session.commit(gesture.recorded!, new Uint8Array([99]));
    // No `settled` follows the commit: the entry and the restore point are the settled state.
    expect(session.status.settled).toBe(true);
    expect(session.history!.current).toEqual(gesture.snapshot);
    expect(session.lastCommittedSnapshot).toEqual(gesture.snapshot);
  });

  it('a gesture discarded goes back to the state before it, and a later settle is the history\'s again', async () => {
    const { session, log } = sessionWithFakes();
    await session.ready();
    const before = session.history!.current;
    await session.applyGesture(split);
    await session.discardGesture();
    expect(log.at(-1)).toMatchObject({ kind: 'load', snapshot: before });
    await session.ready();
    expect(session.operations).toEqual([]);
    await session.apply(split);
    await session.ready();
    expect(session.history!.current).toEqual(session.lastCommittedSnapshot);
  });
});
