// The solver worker: it owns the WASM `Paper` and everything that takes time.
//
// While the paper is unsettled it relaxes the springs in short slices (about
// one frame's worth of CPU each), posting positions after every slice and
// yielding to the event loop so requests get in between. Once settled it posts
// `settled` and schedules nothing: an idle worker costs no CPU. A replay runs
// in slices too (as many whole steps as fit in a slice), so that a long link
// can be stopped between any two of its steps by `cancelReplay`, which is
// answered at once, ahead of the queue.

import wasmUrl from '../solver-wasm/solver_bg.wasm?url';
import { readFoldModel, readModelBuffers } from './model-buffers';
import { LogReplay, loadSolver, Paper, PaperError, type Commit, type SettleReport } from './paper';
import {
  assertNever,
  replayCancelledReason,
  transferablesOf,
  type FoldModel,
  type PaperOperation,
  type RelaxStatus,
  type ResponsePayloads,
  type SolverRequest,
  type SolverRequestKind,
  type WorkerMessage,
} from './protocol';

/**
 * The worker's own timing. How the paper settles (the calls into the
 * solver, their tolerance, the budget after which a paper that will not
 * converge is left as it is) is the solver's (`settleStep`), the same calls
 * a replay makes, so what the page shows after a gesture is what a replay
 * of the log gives; slicing them in time does not change the result.
 */
const timing = {
  /** CPU time per slice before positions are posted and the event loop gets a turn (ms). */
  sliceBudgetMs: 12,
  /** How often a replay posts its progress (ms). */
  replayProgressMs: 50,
} as const;


/** The worker's global scope, typed here because the page's tsconfig uses the DOM library. */
interface WorkerScope {
  postMessage(message: WorkerMessage, transfer: Transferable[]): void;
  onmessage: ((event: MessageEvent<SolverRequest>) => void) | null;
}
const scope = self as unknown as WorkerScope;

let paper: Paper | null = null;
let relaxTimer: ReturnType<typeof setTimeout> | null = null;
let status: RelaxStatus = { maxSpringError: 0, settled: true, iterations: 0 };
let dead = false;
/** The replay under way, if any: `cancelReplay` marks it stopped, and it stops at its next slice. */
let replaying: { cancelled: boolean } | null = null;

const wasmReady = loadSolver(wasmUrl);

function post(message: WorkerMessage): void {
  scope.postMessage(message, transferablesOf(message));
}

function requirePaper(): Paper {
  if (!paper) throw new Error('no paper loaded: send `load` first');
  return paper;
}

function postModel(): void {
  const p = requirePaper();
  post({ kind: 'model', model: readModelBuffers(p), status: { ...status } });
}

// ------------------------------------------------------------------ relaxation

/** After a change: settle in slices (the solver counts its calls from the change). */
function startRelaxing(): void {
  status = { maxSpringError: paper?.maxSpringError() ?? 0, settled: false, iterations: 0 };
  if (relaxTimer === null) relaxTimer = setTimeout(relaxSlice, 0);
}

function statusOf(report: SettleReport): RelaxStatus {
  return { maxSpringError: report.maxError, settled: report.atRest, iterations: report.iterations, stuck: report.stuck };
}

/** The live paper's positions and the normals the solver gives for them. */
function postPositions(p: Paper): void {
  post({ kind: 'positions', positions: p.positions(), faceNormals: p.faceNormals(), status: { ...status } });
}

function postAtRest(p: Paper, report: SettleReport): void {
  status = statusOf(report);
  postPositions(p);
  // Mid-gesture states are not restore points: only a closed gesture is committed.
  post({ kind: 'settled', status: { ...status }, snapshot: p.gestureOpen ? null : p.snapshot() });
}

/**
 * Settles what is still relaxing, at once, before a gesture starts from it
 * (the solver would too; this posts the state it comes to rest in).
 */
function finishRelaxing(): void {
  if (relaxTimer === null || !paper) return;
  stopRelaxing();
  postAtRest(paper, paper.settleFinish());
}

function stopRelaxing(): void {
  if (relaxTimer !== null) clearTimeout(relaxTimer);
  relaxTimer = null;
}

function relaxSlice(): void {
  relaxTimer = null;
  if (dead || !paper) return;
  try {
    const start = performance.now();
    let report = paper.settleStep();
    while (!report.atRest && performance.now() - start < timing.sliceBudgetMs) report = paper.settleStep();
    if (report.atRest) {
      postAtRest(paper, report);
    } else {
      status = statusOf(report);
      postPositions(paper);
      relaxTimer = setTimeout(relaxSlice, 0);
    }
  } catch (error) {
    die(error);
  }
}

// ------------------------------------------------------------------ requests

/** Commits a gesture in the solver: recorded, the paper back to before it, the record applied. */
function commitOperation(p: Paper, operation: PaperOperation): Commit {
  switch (operation.kind) {
    case 'splitPerspective':
      return p.commitPerspective(operation.eye, operation.rayA, operation.rayB, operation.sense);
    case 'splitOrthographic':
      return p.commitOrthographic(operation.pointA, operation.pointB, operation.viewDirection, operation.sense);
    case 'rotate':
      return p.commitRotate(operation.face, operation.edge, operation.angleRadians);
    case 'squash':
      return p.commitSquash(operation.direction, operation.point, operation.factor);
    case 'turnOver':
      return p.commitTurnOver();
    case 'petalLines':
      return p.commitPetalLines(operation.face, operation.point);
    case 'squashLines':
      return p.commitSquashLines(operation.face, operation.edge, operation.point);
    case 'rabbitEarLines':
      return p.commitRabbitEarLines(operation.face, operation.point, operation.towards);
    case 'recorded':
      return p.commitOperation(operation.operation);
    default:
      return assertNever(operation);
  }
}

/** Replaces the live paper. */
function setPaper(next: Paper): Paper {
  stopRelaxing();
  paper?.free();
  paper = next;
  return next;
}

type Payload<K extends SolverRequestKind> = ResponsePayloads[K];

/** What a state looks like as an export writes it, read from a temporary Paper that is freed again. */
function modelOfSnapshot(snapshot: Uint8Array): FoldModel {
  const temporary = Paper.fromSnapshot(snapshot);
  try {
    return readFoldModel(temporary);
  } finally {
    temporary.free();
  }
}

function handle(request: Exclude<SolverRequest, { kind: 'cancelReplay' }>): Payload<SolverRequestKind> | Promise<Payload<'replay'>> {
  switch (request.kind) {
    case 'hello': {
      const probe = new Paper();
      const wasmVertexCount = probe.vertexCount();
      probe.free();
      return { wasmVertexCount } satisfies Payload<'hello'>;
    }
    case 'load': {
      const p = setPaper(request.snapshot ? Paper.fromSnapshot(request.snapshot) : new Paper());
      startRelaxing();
      postModel();
      return { snapshot: p.snapshot() } satisfies Payload<'load'>;
    }
    case 'snapshot':
      finishRelaxing();
      return { snapshot: requirePaper().snapshot() } satisfies Payload<'snapshot'>;
    case 'apply': {
      finishRelaxing();
      const p = requirePaper();
      const { facesSplit, recorded } = commitOperation(p, request.operation);
      // A fold line that cut nothing: nothing changed, nothing recorded.
      if (recorded === null) return { facesSplit: 0, snapshot: p.snapshot(), recorded: null } satisfies Payload<'apply'>;
      startRelaxing();
      postModel();
      return { facesSplit, snapshot: p.snapshot(), recorded } satisfies Payload<'apply'>;
    }
    case 'hinges':
      return requirePaper().hinges(request.face, request.point, request.own ?? false) satisfies Payload<'hinges'>;
    case 'movingFaces':
      return { faces: requirePaper().movingFaces(request.face, request.edge, request.layers, request.upward) } satisfies Payload<'movingFaces'>;
    case 'planCollapses':
      return { plans: requirePaper().planCollapses(request.face, request.point) } satisfies Payload<'planCollapses'>;
    case 'planFold':
      return { operation: requirePaper().planFold(request.face, request.edge, request.fold) } satisfies Payload<'planFold'>;
    case 'beginHingeRotation': {
      finishRelaxing();
      requirePaper().beginHingeRotation(request.face, request.edge, request.layers, request.upward);
      postModel();
      return {} satisfies Payload<'beginHingeRotation'>;
    }
    case 'setRotation':
      // Past a quarter turn the turning faces take the layers they land on: the page is sent them.
      if (requirePaper().setRotation(request.angleRadians)) postModel();
      startRelaxing();
      return { stopped: requirePaper().rotationStopped() } satisfies Payload<'setRotation'>;
    case 'endRotation': {
      const p = requirePaper();
      let recorded: Uint8Array;
      try {
        recorded = p.endRotation();
      } finally {
        // Refused ('blocked': no order of the layers allows the fold), the
        // engine has put the paper back as it was before the gesture: the
        // page is shown that too.
        startRelaxing();
        postModel();
      }
      return { snapshot: p.snapshot(), recorded } satisfies Payload<'endRotation'>;
    }
    case 'cancelRotation': {
      const p = requirePaper();
      if (p.cancelRotation()) {
        startRelaxing();
        postModel();
      }
      return {} satisfies Payload<'cancelRotation'>;
    }
    case 'previewSplit': {
      const op = request.operation;
      const p = requirePaper();
      const segments =
        op.kind === 'splitPerspective' ? p.previewPerspective(op.eye, op.rayA, op.rayB) : p.previewOrthographic(op.pointA, op.pointB, op.viewDirection);
      return { segments } satisfies Payload<'previewSplit'>;
    }
    case 'replay':
      return replay(request.log);
    case 'collapseFrame': {
      finishRelaxing();
      const p = requirePaper();
      const positions = p.collapseFrame(request.operation, request.t);
      // Past half of its way a planned fold is drawn at the layers it makes (its faces come down onto the stack).
      const faceLayers = (request.t > 0.5 ? p.previewLayers(request.operation) : null) ?? p.faceLayers();
      post({ kind: 'positions', positions, faceNormals: p.faceNormalsOf(positions), status: { ...status }, faceLayers });
      return {} satisfies Payload<'collapseFrame'>;
    }
    case 'beginFold': {
      finishRelaxing();
      const p = requirePaper();
      const angleRadians = p.beginFold(request.operation);
      postModel();
      return { angleRadians } satisfies Payload<'beginFold'>;
    }
    case 'modelsOf': {
      const models = request.snapshots.map(modelOfSnapshot);
      if (!request.faceOrders) return { models } satisfies Payload<'modelsOf'>;
      finishRelaxing();
      return { models, faceOrders: requirePaper().faceOrders() } satisfies Payload<'modelsOf'>;
    }
    case 'crashForTesting':
      if (request.how === 'uncaught') {
        setTimeout(() => {
          throw new Error('uncaught error in the solver worker (crashForTesting)');
        }, 0);
        return {} satisfies Payload<'crashForTesting'>;
      }
      // A real Rust panic: with panic = "abort" it traps (RuntimeError: unreachable).
      requirePaper().panicForTesting();
      return {} satisfies Payload<'crashForTesting'>;
    default:
      return assertNever(request);
  }
}

/**
 * A log replayed from a fresh sheet by the solver, one step at a time, with
 * the state after every step and progress events on the way. The live
 * paper is untouched: the page loads the step it wants to show. Whole steps
 * are made for a slice's worth of time, then the worker yields, so a
 * `cancelReplay` sent meanwhile stops it before its next step (rejected with
 * `replayCancelledReason`).
 */
async function replay(log: Uint8Array): Promise<Payload<'replay'>> {
  const replay = new LogReplay(log);
  const run = { cancelled: false };
  replaying = run;
  try {
    const initial = replay.snapshot();
    const snapshots: Uint8Array[] = [];
    let failed: Payload<'replay'>['failed'] = null;
    let lastProgress = performance.now();
    let sliceStart = performance.now();
    for (;;) {
      if (performance.now() - sliceStart > timing.sliceBudgetMs) {
        await nextTask();
        sliceStart = performance.now();
      }
      if (run.cancelled) throw new PaperError(replayCancelledReason, `the replay was stopped after ${snapshots.length} of ${replay.total} steps`);
      try {
        if (!replay.step()) break;
      } catch (error) {
        if (!(error instanceof PaperError) || error.step === null) throw error;
        failed = { step: error.step, reason: error.reason, message: error.message };
        break;
      }
      snapshots.push(replay.snapshot());
      if (performance.now() - lastProgress > timing.replayProgressMs) {
        post({ kind: 'replayProgress', done: replay.done, total: replay.total });
        lastProgress = performance.now();
      }
    }
    post({ kind: 'replayProgress', done: snapshots.length, total: replay.total });
    return { initial, snapshots, failed };
  } finally {
    replaying = null;
    replay.free();
  }
}

/** Resolves in a later task, after the messages that arrived meanwhile have been read. */
function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/** A panic leaves the WASM instance in an unknown state: report it and stop answering. */
function die(error: unknown): void {
  dead = true;
  stopRelaxing();
  const message = error instanceof Error ? `${error.name}: ${error.message}` : String(error);
  post({ kind: 'fatal', message });
}

function isWasmPanic(error: unknown): boolean {
  return error instanceof WebAssembly.RuntimeError;
}

// Requests are handled strictly in order, each after the WASM module is ready.
let queue: Promise<void> = Promise.resolve();

scope.onmessage = (event) => {
  const request = event.data;
  if (request.kind === 'cancelReplay') {
    // Ahead of the queue: the replay it stops is what the queue waits on.
    const stopping = replaying !== null && !replaying.cancelled;
    if (replaying) replaying.cancelled = true;
    post({ kind: 'cancelReplay', id: request.id, ok: true, stopping });
    return;
  }
  queue = queue.then(async () => {
    if (dead) return;
    try {
      await wasmReady;
      const payload = await handle(request);
      post({ ...payload, kind: request.kind, id: request.id, ok: true } as WorkerMessage);
    } catch (error) {
      if (isWasmPanic(error)) return die(error);
      const message = error instanceof Error ? error.message : String(error);
      const reason = error instanceof PaperError ? error.reason : 'error';
      post({ kind: 'error', id: request.id, ok: false, reason, message });
    }
  });
};
